#pragma once
// Conversions between Python and cmdp's types: poses, twists and their arrays (checked, with the
// CLI's messages), numpy views of a plan's arrays, dictionaries of items, regions, parts and JSON.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "cmdp/api/report.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/perturbation.hpp"
#include "cmdp/scene.hpp"

namespace cmdp_py {

namespace py = pybind11;
using namespace py::literals;

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

// ---- numbers in, numbers out ------------------------------------------------------------------

// `obj` as `n` finite numbers; ValueError naming `what` otherwise.
inline const double* numbers(const Doubles& a, py::ssize_t n, const std::string& what) {
  if (a.ndim() != 1 || a.shape(0) != n)
    throw cmdp::InputError("cmdp", 0, what + " must be " + std::to_string(n) + " numbers");
  for (py::ssize_t i = 0; i < n; ++i)
    if (!std::isfinite(a.data()[i])) throw cmdp::InputError("cmdp", 0, what + " must be finite numbers");
  return a.data();
}

inline Doubles as_doubles(py::handle obj, const std::string& what) {
  Doubles a;
  try {
    a = Doubles::ensure(obj);  // null when numpy cannot make numbers of it
  } catch (const py::error_already_set&) {
  }
  if (!a) throw cmdp::InputError("cmdp", 0, what + " must be numbers");
  return a;
}

inline std::string names_of(const cmdp::StateSpace& space, bool twist) {
  const int n = twist ? space.twist_dim() : space.dim();
  std::string out;
  for (int i = 0; i < n; ++i) out += std::string(i ? ", " : "") + (twist ? space.twist_name(i) : space.axis_name(i));
  return out;
}

// A pose's numbers as given (one per axis of the scene's space), unchecked.
inline cmdp::Pose read_pose(const cmdp::Scene& scene, py::handle obj, const char* what) {
  const cmdp::StateSpace& space = *scene.space;
  const Doubles a = as_doubles(obj, what);
  const double* d = numbers(a, space.dim(), std::string(what) + " (" + names_of(space, false) + ")");
  cmdp::Pose p;
  for (int i = 0; i < space.dim(); ++i) p[i] = d[i];
  return p;
}

// A pose in planner units (Scene, Simulator, Plan), checked against the scene's limits.
inline cmdp::Pose to_pose(const cmdp::Scene& scene, py::handle obj, const char* what = "pose") {
  const cmdp::Pose p = read_pose(scene, obj, what);
  cmdp::check_pose(scene, p, "cmdp", 0, what);
  return p;
}

// A pose in the scene's own units (what a robot measures: the Controller's), in planner units, checked.
inline cmdp::Pose to_planner_pose(const cmdp::Scene& scene, py::handle obj, const char* what = "pose") {
  const cmdp::Pose p = cmdp::pose_to_planner(scene, read_pose(scene, obj, what));
  cmdp::check_pose(scene, p, "cmdp", 0, what);
  return p;
}

inline cmdp::Twist to_twist(const cmdp::StateSpace& space, py::handle obj, const char* what = "command") {
  const Doubles a = as_doubles(obj, what);
  const double* d = numbers(a, space.twist_dim(), std::string(what) + " (" + names_of(space, true) + ")");
  cmdp::Twist t;
  for (int i = 0; i < space.twist_dim(); ++i) t[i] = d[i];
  return t;
}

inline py::array_t<double> from_coords(const double* q, int n) {
  py::array_t<double> out(n);
  for (int i = 0; i < n; ++i) out.mutable_data()[i] = q[i];
  return out;
}
inline py::array_t<double> from_pose(const cmdp::StateSpace& space, const cmdp::Pose& p) { return from_coords(p.q, space.dim()); }
inline py::array_t<double> from_twist(const cmdp::StateSpace& space, const cmdp::Twist& t) {
  return from_coords(t.v, space.twist_dim());
}

// An (N, width) array of finite numbers (a single row of `width` is broadcast when `broadcast`).
struct Rows {
  Doubles a;
  py::ssize_t n = 0;
  bool single = false;
  const double* row(py::ssize_t i) const { return a.data() + (single ? 0 : i * a.shape(1)); }
};
inline Rows rows_of(py::handle obj, int width, const std::string& what, py::ssize_t n_expected, bool broadcast) {
  Rows r{as_doubles(obj, what)};
  if (broadcast && r.a.ndim() == 1 && r.a.shape(0) == width) {
    r.single = true;
    r.n = n_expected;
  } else if (r.a.ndim() == 2 && r.a.shape(1) == width) {
    r.n = r.a.shape(0);
  } else {
    throw cmdp::InputError("cmdp", 0, what + " must be an array of shape (N, " + std::to_string(width) + ")" +
                                          (broadcast ? " or (" + std::to_string(width) + ",)" : ""));
  }
  if (n_expected >= 0 && r.n != n_expected)
    throw cmdp::InputError("cmdp", 0, what + " must have " + std::to_string(n_expected) + " rows, got " +
                                          std::to_string(r.n));
  const py::ssize_t count = r.single ? width : r.n * width;
  for (py::ssize_t i = 0; i < count; ++i)
    if (!std::isfinite(r.a.data()[i])) throw cmdp::InputError("cmdp", 0, what + " must be finite numbers");
  return r;
}

// An (N, dim) array of poses, each checked as to_pose checks one.
inline Rows pose_rows(const cmdp::Scene& scene, py::handle obj) {
  Rows r = rows_of(obj, scene.space->dim(), "poses", -1, false);
  for (py::ssize_t i = 0; i < r.n; ++i) {
    cmdp::Pose p;
    for (int k = 0; k < scene.space->dim(); ++k) p[k] = r.row(i)[k];
    cmdp::check_pose(scene, p, "cmdp", 0, "poses[" + std::to_string(i) + "]");
  }
  return r;
}

// A read-only array over memory `owner` keeps alive (no copy).
template <class T>
py::array view(const T* data, std::vector<py::ssize_t> shape, std::vector<py::ssize_t> strides, py::handle owner) {
  py::array a(py::dtype::of<T>(), std::move(shape), std::move(strides), data, owner);
  a.attr("setflags")("write"_a = false);
  return a;
}
template <class T>
py::array view(const std::vector<T>& v, py::handle owner) {
  return view(v.data(), {static_cast<py::ssize_t>(v.size())}, {static_cast<py::ssize_t>(sizeof(T))}, owner);
}

// {"shift_x": (-0.05, 0.05), "sigma": 0.3, "noise": "uniform"} -> {"shift_x=-0.05,0.05", ...}
inline std::vector<std::string> items_of(const py::object& dict, const char* what) {
  std::vector<std::string> items;
  if (dict.is_none()) return items;
  if (!py::isinstance<py::dict>(dict)) throw cmdp::InputError("cmdp", 0, std::string(what) + " must be a dict");
  auto text = [&](py::handle v, const std::string& key) -> std::string {
    if (py::isinstance<py::str>(v)) return v.cast<std::string>();
    if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)))
      throw cmdp::InputError("cmdp", 0, std::string(what) + "['" + key + "'] must be a number, a name or numbers");
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", v.cast<double>());
    return b;
  };
  for (const auto& [k, v] : dict.cast<py::dict>()) {
    const std::string key = py::str(k);
    std::string value;
    if (py::isinstance<py::str>(v) || !py::isinstance<py::sequence>(v)) {
      value = text(v, key);
    } else {
      for (py::handle e : v.cast<py::sequence>()) value += (value.empty() ? "" : ",") + text(e, key);
    }
    items.push_back(key + "=" + value);
  }
  return items;
}

// A `perturb=` dict as cmdp evaluate --perturb's items (errors name "perturb").
inline std::optional<cmdp::Perturbation> perturbation_of(const py::object& dict) {
  const std::vector<std::string> items = items_of(dict, "perturb");
  if (items.empty()) return std::nullopt;
  const cmdp::Perturbation p = cmdp::parse_perturbation(items, "perturb");
  if (p.empty()) return std::nullopt;
  return p;
}

// ---- scenes ------------------------------------------------------------------------------------

inline py::dict region_dict(const cmdp::StateSpace& space, const cmdp::Region& r) {
  py::array_t<double> lo(r.dim), hi(r.dim);
  for (int i = 0; i < r.dim; ++i) {
    lo.mutable_data()[i] = r.axis[i].lo;
    hi.mutable_data()[i] = r.axis[i].hi;
  }
  py::dict d("name"_a = r.name, "lo"_a = lo, "hi"_a = hi);
  py::list axes;
  for (int i = 0; i < space.dim(); ++i) axes.append(space.axis_name(i));
  d["axes"] = axes;
  return d;
}

// The scene's parts of one kind, empty where its space holds the other (Scene.body of an SE3 scene is []).
template <class P>
const P& parts_or_none(const cmdp::Scene& s) {
  static const P none;
  const P* p = std::get_if<P>(&s.parts);
  return p ? *p : none;
}
inline const cmdp::PlanarParts& planar(const cmdp::Scene& s) { return parts_or_none<cmdp::PlanarParts>(s); }
inline const cmdp::SolidParts& solid(const cmdp::Scene& s) { return parts_or_none<cmdp::SolidParts>(s); }

inline py::list polygons(const std::vector<cmdp::Polygon>& polys) {
  py::list out;
  for (const auto& poly : polys) {
    py::array_t<double> a({static_cast<py::ssize_t>(poly.size()), py::ssize_t{2}});
    for (std::size_t i = 0; i < poly.size(); ++i) {
      a.mutable_at(i, 0) = poly[i].x;
      a.mutable_at(i, 1) = poly[i].y;
    }
    out.append(a);
  }
  return out;
}

inline py::list solids(const std::vector<cmdp::Solid>& list) {
  py::list out;
  for (const auto& solid : list) {
    py::array_t<double> a({static_cast<py::ssize_t>(solid.size()), py::ssize_t{3}});
    for (std::size_t i = 0; i < solid.size(); ++i) {
      a.mutable_at(i, 0) = solid[i].x;
      a.mutable_at(i, 1) = solid[i].y;
      a.mutable_at(i, 2) = solid[i].z;
    }
    out.append(a);
  }
  return out;
}

inline py::object json_to_python(const cmdp::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

}  // namespace cmdp_py

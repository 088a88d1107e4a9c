#include "cmdp/eval/perturbation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "cmdp/error.hpp"
#include "cmdp/noise.hpp"

namespace cmdp {
namespace {

std::string number_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string list_text(const std::vector<double>& v) {
  std::string out;
  for (double x : v) out += (out.empty() ? "" : ",") + number_text(x);
  return out;
}

// Comma-separated finite numbers in [lo, hi].
std::vector<double> numbers(const std::string& source, const std::string& key, const std::string& text, double lo,
                            double hi, const char* expects = "comma-separated numbers") {
  std::vector<double> out;
  std::size_t at = 0;
  for (;;) {
    const std::size_t comma = text.find(',', at);
    const std::string item = text.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !std::isfinite(v))
      throw InputError(source, 0, key + " expects " + expects + ", got '" + text + "'");
    if (v < lo || v > hi)
      throw InputError(source, 0, key + " must be from " + number_text(lo) + " to " + number_text(hi) + ", got " + item);
    out.push_back(v);
    if (comma == std::string::npos) return out;
    at = comma + 1;
  }
}

double one_number(const std::string& source, const std::string& key, const std::string& text, double lo, double hi) {
  const std::vector<double> v = numbers(source, key, text, lo, hi, "a number");
  if (v.size() != 1) throw InputError(source, 0, key + " expects one number, got '" + text + "'");
  return v[0];
}

constexpr const char* kKeys =
    "friction, shift, rotate, body_scale, sigma, noise, nu, contact_sigma, bias, substeps, step_budget";

}  // namespace

bool Perturbation::empty() const { return items().empty(); }

std::vector<std::pair<std::string, std::string>> Perturbation::items() const {
  std::vector<std::pair<std::string, std::string>> out;
  if (friction) out.emplace_back("friction", number_text(*friction));
  if (shift.x != 0.0 || shift.y != 0.0) out.emplace_back("shift", list_text({shift.x, shift.y}));
  if (rotate != 0.0) out.emplace_back("rotate", number_text(rotate));
  if (body_scale != 1.0) out.emplace_back("body_scale", number_text(body_scale));
  if (sigma) out.emplace_back("sigma", list_text(*sigma));
  if (noise) out.emplace_back("noise", *noise);
  if (nu) out.emplace_back("nu", std::to_string(*nu));
  if (contact_sigma) out.emplace_back("contact_sigma", list_text(*contact_sigma));
  if (bias) out.emplace_back("bias", list_text(*bias));
  if (substeps) out.emplace_back("substeps", std::to_string(*substeps));
  if (step_budget) out.emplace_back("step_budget", std::to_string(*step_budget));
  return out;
}

Perturbation parse_perturbation(const std::vector<std::string>& items, const std::string& source) {
  Perturbation p;
  std::vector<std::string> seen;
  for (const std::string& item : items) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos)
      throw InputError(source, 0, std::string("expects KEY=VALUE (") + kKeys + "), got '" + item + "'");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    for (const std::string& k : seen)
      if (k == key) throw InputError(source, 0, key + " is given twice");
    seen.push_back(key);
    if (key == "friction") {
      p.friction = one_number(source, key, value, 0.0, 100.0);
    } else if (key == "shift") {
      const std::vector<double> v = numbers(source, key, value, -10.0, 10.0);
      if (v.size() != 2) throw InputError(source, 0, "shift expects two numbers DX,DY, got '" + value + "'");
      p.shift = {v[0], v[1]};
    } else if (key == "rotate") {
      p.rotate = one_number(source, key, value, -M_PI, M_PI);
    } else if (key == "body_scale") {
      p.body_scale = one_number(source, key, value, 0.5, 2.0);
    } else if (key == "sigma") {
      p.sigma = numbers(source, key, value, 0.0, 100.0);
    } else if (key == "noise") {
      if (!is_noise_model(value))
        throw InputError(source, 0, "noise must be one of " + noise_model_names() + ", got '" + value + "'");
      p.noise = value;
    } else if (key == "nu") {
      const double v = one_number(source, key, value, 3, 100);
      if (v != std::floor(v)) throw InputError(source, 0, "nu expects a whole number, got '" + value + "'");
      p.nu = static_cast<int>(v);
    } else if (key == "contact_sigma") {
      p.contact_sigma = numbers(source, key, value, 0.0, 100.0);
    } else if (key == "bias") {
      p.bias = numbers(source, key, value, 0.0, 100.0);
    } else if (key == "substeps") {
      const double v = one_number(source, key, value, 1, 10000);
      if (v != std::floor(v)) throw InputError(source, 0, "substeps expects a whole number, got '" + value + "'");
      p.substeps = static_cast<int>(v);
    } else if (key == "step_budget") {
      const double v = one_number(source, key, value, 1, 1000000);
      if (v != std::floor(v)) throw InputError(source, 0, "step_budget expects a whole number, got '" + value + "'");
      p.step_budget = static_cast<int>(v);
    } else {
      throw InputError(source, 0,
                       "unknown key '" + key +
                           "' (known: " + kKeys + ")");
    }
  }
  return p;
}

WorldSpread parse_world_spread(const std::vector<std::string>& items, const std::string& source) {
  WorldSpread spread;
  for (const std::string& item : items) {
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const auto& keys = world_spread_keys();
    if (eq == std::string::npos || std::find(keys.begin(), keys.end(), key) == keys.end())
      throw InputError(source, 0, "expects KEY=LO,HI with KEY one of " + world_spread_key_list() + ", got '" + item + "'");
    std::optional<Interval>& range = spread_range(spread, key);
    if (range) throw InputError(source, 0, key + " is given twice");
    const std::vector<double> v = numbers(source, key, item.substr(eq + 1), -1e300, 1e300, "two numbers LO,HI");
    if (v.size() != 2) throw InputError(source, 0, key + " expects two numbers LO,HI, got '" + item.substr(eq + 1) + "'");
    const Interval r{v[0], v[1]};
    if (const auto why = world_range_problem(key, r)) throw InputError(source, 0, key + " " + *why);
    range = r;
  }
  return spread;
}

Localization parse_localization(const std::vector<std::string>& items, const std::string& source) {
  Localization loc;
  std::vector<std::string> ranges;
  bool step_given = false;
  for (const std::string& item : items) {
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const auto& keys = localization_keys();
    if (eq == std::string::npos || std::find(keys.begin(), keys.end(), key) == keys.end())
      throw InputError(source, 0, "expects KEY=LO,HI with KEY one of shift_x, shift_y, rotate, or step=S, got '" + item + "'");
    if (key != "step") {
      ranges.push_back(item);
      continue;
    }
    if (step_given) throw InputError(source, 0, "step is given twice");
    step_given = true;
    loc.step = one_number(source, key, item.substr(eq + 1), 1e-9, 1000);
  }
  loc.fixture = parse_world_spread(ranges, source);
  if (loc.empty()) throw InputError(source, 0, "needs a range to search: shift_x, shift_y or rotate");
  return loc;
}

Scene perturbed(const Scene& nominal, const Perturbation& p) {
  const StateSpace::FixtureMotions can = nominal.space->fixture_motions();
  if (!can.shift && (p.shift.x != 0.0 || p.shift.y != 0.0 || p.rotate != 0.0))
    throw InputError("--perturb", 0, "the " + nominal.space->name() + " space of " + nominal.name +
                                         " cannot move its fixture (shift, rotate)");
  // A turn of the fixture about the vertical through the goal would have to turn the goal's
  // orientation box too, which in SE3's rotation-vector coordinates is no box.
  if (!can.turn && p.rotate != 0.0)
    throw InputError("--perturb", 0, "rotate: " + fixture_turn_refusal(*nominal.space) + "; give shift=DX,DY");
  Scene s = nominal;
  const std::string where = nominal.source + " (perturbed)";
  if (p.friction) s.physics.friction = *p.friction;
  if (p.substeps) s.physics.substeps = *p.substeps;
  if (p.step_budget) s.step_budget = *p.step_budget;
  const auto n = static_cast<std::size_t>(s.space->twist_dim());
  const auto per_component = [&](const std::vector<double>& v, const char* key) {
    if (v.size() == 1) return std::vector<double>(n, v[0]);
    if (v.size() == n) return v;
    throw InputError("--perturb", 0,
                     std::string(key) + " expects one number or " + std::to_string(n) + " (one per twist component)");
  };
  if (p.sigma) s.noise.sigma = per_component(*p.sigma, "sigma");
  if (p.noise) s.noise.model = *p.noise;
  if (p.nu) s.noise.nu = *p.nu;
  if (p.contact_sigma) s.noise.contact_sigma = per_component(*p.contact_sigma, "contact_sigma");
  if (p.bias) s.noise.bias = per_component(*p.bias, "bias");
  if (p.bias && s.noise.model != "biased_gaussian")
    throw InputError("--perturb", 0, "bias belongs to the biased_gaussian noise model, not " + s.noise.model);
  if (s.noise.model == "biased_gaussian" && s.noise.bias.size() != n)
    throw InputError("--perturb", 0, "noise=biased_gaussian needs bias=B");
  if (p.nu && s.noise.model != "student_t")
    throw InputError("--perturb", 0, "nu belongs to the student_t noise model, not " + s.noise.model);
  if (p.contact_sigma && s.noise.model != "contact_gaussian")
    throw InputError("--perturb", 0, "contact_sigma belongs to the contact_gaussian noise model, not " + s.noise.model);
  if (s.noise.model == "contact_gaussian" && s.noise.contact_sigma.size() != n)
    throw InputError("--perturb", 0, "noise=contact_gaussian needs contact_sigma=S");
  if (p.rotate != 0.0 || p.shift.x != 0.0 || p.shift.y != 0.0) {  // the fixture and the goals with it
    if (s.goals.empty()) throw InputError(where, 0, "the scene has no goal region to move with the fixture");
    s.space->move_fixture(s.parts, s.goals, s.goals[0].center(), p.shift.x, p.shift.y, p.rotate);
  }
  if (p.body_scale != 1.0)
    if (const auto problem = s.space->scale_body(s.parts, p.body_scale))
      throw InputError(where, 0, "body_scale " + number_text(p.body_scale) + " leaves a body polygon unusable: " + *problem);
  return s;
}

}  // namespace cmdp

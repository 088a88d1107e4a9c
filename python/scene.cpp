// cmdp.Scene: a scene file's contents for Python.
#include "cmdp/api/report.hpp"
#include "cmdp/scene.hpp"
#include "convert.hpp"

namespace cmdp_py {

void bind_scene(py::module_& m) {
  py::class_<cmdp::Scene, std::shared_ptr<cmdp::Scene>>(m, "Scene",
      "A scene: body, obstacles, workspace, goal and start regions, physics, noise and task.")
      .def(py::init([](const std::string& name_or_path) { return cmdp::load_scene(name_or_path); }), "name_or_path"_a,
           "A built-in scene by name, or a YAML scene file (ValueError with FILE:LINE for a bad one).")
      .def_static("from_yaml", [](const std::string& text, const std::string& source) { return cmdp::parse_scene(text, source); },
                  "text"_a, "source"_a = "<string>", "A scene from YAML text; `source` names it in error messages.")
      .def_readonly("name", &cmdp::Scene::name)
      .def_readonly("description", &cmdp::Scene::description)
      .def_readonly("source", &cmdp::Scene::source)
      .def_readonly("text", &cmdp::Scene::text)
      .def_property_readonly("space", [](const cmdp::Scene& s) { return s.space->name(); })
      .def_property_readonly("dim", [](const cmdp::Scene& s) { return s.space->dim(); })
      .def_property_readonly("axes", [](const cmdp::Scene& s) {
        std::vector<std::string> a;
        for (int i = 0; i < s.space->dim(); ++i) a.push_back(s.space->axis_name(i));
        return a;
      })
      .def_property_readonly("twist_axes", [](const cmdp::Scene& s) {
        std::vector<std::string> a;
        for (int i = 0; i < s.space->twist_dim(); ++i) a.push_back(s.space->twist_name(i));
        return a;
      })
      .def_property_readonly("body", [](const cmdp::Scene& s) { return polygons(planar(s).body); },
                             "The body's convex polygons in its frame (origin: the grasp pivot), (n, 2) arrays.")
      .def_property_readonly("obstacles", [](const cmdp::Scene& s) { return polygons(planar(s).obstacles); },
                             "The obstacles' convex polygons in the world frame, (n, 2) arrays.")
      .def_property_readonly("body_solids", [](const cmdp::Scene& s) { return solids(solid(s).body); },
                             "SE3: the body's convex solids (their points, (n, 3) arrays) in its frame.")
      .def_property_readonly("obstacle_solids", [](const cmdp::Scene& s) { return solids(solid(s).obstacles); },
                             "SE3: the obstacles' convex solids (their points, (n, 3) arrays).")
      .def_property_readonly("workspace", [](const cmdp::Scene& s) { return region_dict(*s.space, s.workspace); })
      .def_property_readonly("start", [](const cmdp::Scene& s) { return region_dict(*s.space, s.start); })
      .def_property_readonly("goals", [](const cmdp::Scene& s) {
        py::list out;
        for (const auto& g : s.goals) out.append(region_dict(*s.space, g));
        return out;
      })
      .def_property_readonly("units", [](const cmdp::Scene& s) { return json_to_python(cmdp::units_json(s)); },
                             "The scene's units: length, scale, speed and angular_speed of a unit command, dt_s. Scene, "
                             "Simulator and Plan arrays are in planner units (lengths over the scale); Controller takes "
                             "and gives the scene's units.")
      .def_property_readonly("friction", [](const cmdp::Scene& s) { return s.physics.friction; })
      .def_property_readonly("dt", [](const cmdp::Scene& s) { return s.physics.dt; })
      .def_property_readonly("substeps", [](const cmdp::Scene& s) { return s.physics.substeps; })
      .def_property_readonly("noise", [](const cmdp::Scene& s) { return json_to_python(cmdp::noise_json(s.noise)); })
      .def_property_readonly("robust", [](const cmdp::Scene& s) { return json_to_python(cmdp::to_json(s.robust)); })
      .def_property_readonly("localize", [](const cmdp::Scene& s) {
        if (s.localize.empty()) return json_to_python(nlohmann::json::object());
        return json_to_python(cmdp::to_json(s.localize, cmdp::localization_grid(s, s.localize, s.source).size()));
      }, "Where the executor looks for the fixture: {'shift_x': [lo, hi], ..., 'step': s, 'candidates': n}, or {}.")
      .def_readonly("gamma", &cmdp::Scene::gamma)
      .def_readonly("step_budget", &cmdp::Scene::step_budget)
      .def("goal_index", [](const cmdp::Scene& s, py::handle pose) { return s.goal_index(to_pose(s, pose)); },
           "pose"_a, "Index of the first goal region holding the pose, or -1.")
      .def("collides", [](const cmdp::Scene& s, py::handle pose) { return cmdp::collides(s, to_pose(s, pose)); },
           "pose"_a, "The true body shapes overlap an obstacle at the pose.")
      .def("__repr__", [](const cmdp::Scene& s) { return "<cmdp.Scene '" + s.name + "' from " + s.source + ">"; });
}

}  // namespace cmdp_py

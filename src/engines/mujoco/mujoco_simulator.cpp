// SE3 on MuJoCo 2.2.2 (issue 33): the scene compiled into an MJCF model -- the obstacles static
// geoms, the body one free body whose frame is the pivot -- and the quasi-static scheme of the
// Bullet engine: before every substep the free joint's velocity is set to the commanded twist (its
// linear part is the body frame's origin's, in the world; its angular part in the body's frame) and
// MuJoCo steps, its contact constraints removing what they forbid. Axis-aligned boxes become box
// geoms (MuJoCo's box-box collider gives several contact points), other solids meshes (their
// convex hull, one contact point per pair from MuJoCo's convex collider). Geometric questions
// (validity, clearance) are asked of the same hulls by GJK (the Bullet engine's checker): MuJoCo's
// contact surfaces are the true shapes, with no skin. Every call starts from mj_resetData, so a
// call depends on its arguments only.
#include "cmdp/engines/mujoco.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include "cmdp/engines/bullet.hpp"
#include "cmdp/error.hpp"
#include "cmdp/space/se3.hpp"
#include "engines/box_solid.hpp"
#include "engines/hull_geometry.hpp"
#include "engines/se3_engine_simulator.hpp"

namespace cmdp {
namespace {

using namespace se3;

// MuJoCo reports errors through a global hook that exits the process by default, and prints
// warnings on stdout (which cmdp_act's protocol owns): errors become exceptions, warnings stay in
// mjData::warning, read after every step.
void install_hooks() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = [](const char* msg) { throw std::runtime_error(std::string("MuJoCo: ") + msg); };
    mju_user_warning = [](const char*) {};
  });
}

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// A solid as a geom (its mesh, if it needs one, added to `assets`).
std::string geom(const Solid& s, const std::string& name, double mu, std::string* assets) {
  const std::string friction = " friction=\"" + num(mu) + " 0.005 0.0001\"";
  Vec3 c, h;
  if (as_box(s, &c, &h))
    return "<geom name=\"" + name + "\" type=\"box\" pos=\"" + num(c.x) + " " + num(c.y) + " " + num(c.z) +
           "\" size=\"" + num(h.x) + " " + num(h.y) + " " + num(h.z) + "\"" + friction + "/>";
  *assets += "<mesh name=\"" + name + "\" vertex=\"";
  for (const Vec3& v : s) *assets += num(v.x) + " " + num(v.y) + " " + num(v.z) + " ";
  *assets += "\"/>";
  return "<geom name=\"" + name + "\" type=\"mesh\" mesh=\"" + name + "\"" + friction + "/>";
}

std::string mjcf(const Scene& scene, const MujocoDef& def) {
  const double mu = scene.physics.friction;
  std::string assets, world, body;
  const auto& solids = scene.solids();
  for (std::size_t i = 0; i < solids.obstacles.size(); ++i)
    world += geom(solids.obstacles[i], "obstacle" + std::to_string(i), mu, &assets);
  for (std::size_t i = 0; i < solids.body.size(); ++i) body += geom(solids.body[i], "part" + std::to_string(i), mu, &assets);
  return "<mujoco model=\"cmdp\"><compiler angle=\"radian\"/>"
         "<option timestep=\"0.01\" gravity=\"0 0 0\" cone=\"elliptic\" solver=\"Newton\" integrator=\"Euler\" "
         "noslip_iterations=\"" + std::to_string(def.noslip_iterations) + "\">"
         "<flag multiccd=\"" + (def.multiccd ? "enable" : "disable") + "\"/></option>"
         "<size nconmax=\"100\" njmax=\"600\"/>"
         "<default><geom condim=\"3\" solimp=\"" + num(def.impedance) + " " + num(def.impedance) + " 0.001\"/></default>"
         "<asset>" + assets + "</asset><worldbody>" + world +
         "<body name=\"body\"><freejoint/>" + body + "</body></worldbody></mujoco>";
}

// The compiled model, shared by an engine's simulators (each steps a copy of its own).
struct MujocoModel {
  Scene scene;
  MujocoDef def;
  HullGeometry hulls;  // for clearance and validity
  std::shared_ptr<const mjModel> model;
  MujocoModel(const Scene& s, const MujocoDef& d) : scene(s), def(d), hulls(s) {}
};

std::shared_ptr<const MujocoModel> compile(const Scene& scene, const MujocoDef& def) {
  if (!std::holds_alternative<SolidParts>(scene.parts) || scene.space->dim() != 6)
    throw std::invalid_argument("the MuJoCo engine simulates SE3 scenes (solids)");
  if (scene.solids().body.empty()) throw std::invalid_argument("the MuJoCo engine needs the body's solids");
  if (!(def.max_substep_motion >= 1e-5 && def.max_substep_motion <= 0.01) ||
      !(def.solref_substeps >= 2.0 && def.solref_substeps <= 100.0) ||
      !(def.impedance >= 0.5 && def.impedance <= 0.9999) || !(def.noslip_iterations >= 0 && def.noslip_iterations <= 1000))
    throw std::invalid_argument(
        "MuJoCo: max_substep_motion in [1e-5, 0.01], solref_substeps in [2, 100], impedance in [0.5, 0.9999], "
        "noslip_iterations from 0 to 1000");
  install_hooks();
  auto m = std::make_shared<MujocoModel>(scene, def);
  const std::string xml = mjcf(scene, def);
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "scene.xml", static_cast<int>(xml.size()));
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "scene.xml")], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* model = mj_loadXML("scene.xml", &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (!model) throw std::invalid_argument(std::string("MuJoCo could not compile the scene: ") + error);
  m->model = std::shared_ptr<const mjModel>(model, [](const mjModel* p) { mj_deleteModel(const_cast<mjModel*>(p)); });
  return m;
}

// The free body's orientation, normalised (MuJoCo integrates qpos's quaternion without it).
Quat body_rotation(const mjData* d) {
  Quat q{d->qpos[3], d->qpos[4], d->qpos[5], d->qpos[6]};
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= norm;
  return q;
}

// q^-1 w q: a world vector in the frame rotated by q.
void to_local(const Quat& q, const double w[3], double out[3]) {
  const Quat v{0.0, w[0], w[1], w[2]};
  const Quat r = quat_multiply(quat_multiply(quat_conjugate(q), v), q);
  out[0] = r[1];
  out[1] = r[2];
  out[2] = r[3];
}

class MujocoSimulator final : public HullGeometrySimulator {
 public:
  explicit MujocoSimulator(std::shared_ptr<const MujocoModel> m)
      : HullGeometrySimulator(m->scene, "mujoco", m->def.analytic_free_space, m->hulls), m_(std::move(m)) {
    model_ = mj_copyModel(nullptr, m_->model.get());
    data_ = mj_makeData(model_);
  }
  ~MujocoSimulator() override {
    mj_deleteData(data_);
    mj_deleteModel(model_);
  }
  MujocoSimulator(const MujocoSimulator&) = delete;
  MujocoSimulator& operator=(const MujocoSimulator&) = delete;

 private:
  // MuJoCo takes the larger of a pair's coefficients: every geom gets it.
  void set_friction(double mu) override {
    for (int g = 0; g < model_->ngeom; ++g) model_->geom_friction[3 * g] = mu;
  }

  Pose engine_step(const Pose& pose, const Twist& v, double dt) override {
    if (!(dt > 0.0)) throw std::invalid_argument("mujoco engine: a step needs dt > 0 (its timestep)");
    const int n = std::max(m_->scene.physics.substeps,
                           static_cast<int>(std::ceil(sweep(v, dt) / m_->def.max_substep_motion - 1e-9)));
    const double h = dt / n;
    if (h != h_) {  // the substep sets the contact spring's time constant
      model_->opt.timestep = h;
      for (int g = 0; g < model_->ngeom; ++g) {
        model_->geom_solref[mjNREF * g] = m_->def.solref_substeps * h;
        model_->geom_solref[mjNREF * g + 1] = 1.0;
      }
      h_ = h;
    }
    mj_resetData(model_, data_);
    const Quat q0 = quat_from_rotvec(&pose.q[kRx]);
    for (int i = 0; i < 3; ++i) data_->qpos[i] = pose[i];
    for (int i = 0; i < 4; ++i) data_->qpos[3 + i] = q0[i];
    const double w[3] = {v[3], v[4], v[5]};
    try {
      for (int k = 0; k < n; ++k) {
        for (int i = 0; i < 3; ++i) data_->qvel[i] = v[i];
        to_local(body_rotation(data_), w, data_->qvel + 3);
        mj_step(model_, data_);
      }
    } catch (...) {
      mj_resetData(model_, data_);  // MuJoCo's stack may be left mid-call
      throw;
    }
    if (data_->warning[mjWARN_BADQACC].number > 0 || data_->warning[mjWARN_CONTACTFULL].number > 0 ||
        data_->warning[mjWARN_CNSTRFULL].number > 0)
      throw std::runtime_error("MuJoCo: a step went unstable or ran out of contacts (bad acceleration or full lists)");
    Pose out;
    for (int i = 0; i < 3; ++i) out[i] = data_->qpos[i];
    rotvec_from_quat(body_rotation(data_), &out.q[kRx]);
    return out;
  }

  std::shared_ptr<const MujocoModel> m_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  double h_ = 0.0;
};

}  // namespace

MujocoDef mujoco_def_for(const Scene& scene) {
  MujocoDef out;
  out.max_substep_motion = bullet_def_for(scene).max_substep_motion;  // one rule for the clearance
  return out;
}

std::unique_ptr<Engine> make_mujoco_engine(const Scene& scene, const MujocoDef& def) {
  // What a plan file records (make_mujoco_engine reads it back).
  const EngineInfo info{"mujoco",
                        {{"analytic_free_space", def.analytic_free_space ? 1.0 : 0.0},
                         {"max_substep_motion", def.max_substep_motion},
                         {"solref_substeps", def.solref_substeps},
                         {"impedance", def.impedance},
                         {"noslip_iterations", static_cast<double>(def.noslip_iterations)},
                         {"multiccd", def.multiccd ? 1.0 : 0.0}}};
  return std::make_unique<Se3Engine<MujocoSimulator, MujocoModel>>(compile(scene, def), info);
}

std::unique_ptr<Engine> make_mujoco_engine(const Scene& scene, const EngineInfo& info, const std::string& source) {
  if (info.name != "mujoco") throw InputError(source, 0, "the plan was built by engine '" + info.name + "', not mujoco");
  MujocoDef def;
  for (const auto& [name, value] : info.parameters) {
    if (name == "analytic_free_space" && (value == 0.0 || value == 1.0)) def.analytic_free_space = value == 1.0;
    else if (name == "max_substep_motion" && value >= 1e-5 && value <= 0.01) def.max_substep_motion = value;
    else if (name == "solref_substeps" && value >= 2.0 && value <= 100.0) def.solref_substeps = value;
    else if (name == "impedance" && value >= 0.5 && value <= 0.9999) def.impedance = value;
    else if (name == "noslip_iterations" && value >= 0 && value <= 1000 && value == std::floor(value))
      def.noslip_iterations = static_cast<int>(value);
    else if (name == "multiccd" && (value == 0.0 || value == 1.0)) def.multiccd = value == 1.0;
    else throw InputError(source, 0, "mujoco engine parameter '" + name + "' is unknown or out of range");
  }
  return make_mujoco_engine(scene, def);
}

}  // namespace cmdp

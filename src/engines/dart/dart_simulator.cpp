// SE3 on DART 6.12 (issue 33): the scene as two skeletons -- the obstacles the shapes of one fixed
// body, the body one body on a free joint whose frame is the pivot -- and the quasi-static scheme
// of the Bullet engine: before every substep the free joint's velocity is set to the commanded
// twist (the pivot's linear velocity and the angular velocity, both in the world) and DART steps,
// its contact constraints (boxed LCP, Dantzig) removing what they forbid. Every solid must be an
// axis-aligned box, for DART's own detector (ODE's box-box test: several points per pair): DART
// 6.12 has no convex-mesh shape, and FCL's contacts between triangle meshes (the other way to give
// it a prism) drift and sink in (docs/engines-3d.md). Geometric questions (validity, clearance)
// are asked of the same hulls by GJK (the Bullet engine's checker, its skins given back): DART's
// contact surfaces are the true shapes. Every call places the body afresh with no velocity, so a
// call depends on its arguments only.
#include "cmdp/engines/dart.hpp"

// Not <dart/dart.hpp>: Debian 12 ships a header of it (IkFast.hpp) whose include is missing.
#include <dart/collision/dart/DARTCollisionDetector.hpp>
#include <dart/constraint/ConstraintSolver.hpp>
#include <dart/constraint/ContactConstraint.hpp>
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/WeldJoint.hpp>
#include <dart/simulation/World.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "cmdp/engines/bullet.hpp"
#include "cmdp/error.hpp"
#include "cmdp/space/se3.hpp"
#include "engines/box_solid.hpp"
#include "engines/hull_geometry.hpp"
#include "engines/se3_engine_simulator.hpp"

namespace cmdp {
namespace {

using namespace se3;
namespace dd = dart::dynamics;

// DART's contacts correct a penetration by ERP of its depth per step, at most MaxERV: its defaults
// (0.01, 0.001 per second) leave a first contact's sinking in (up to a substep's motion) for
// hundreds of steps and cannot push a pose out (coercion). 0.2 of the depth per substep, at any
// speed: a penetration is gone within a step. Process-wide settings in DART, so fixed here.
void set_contact_correction() {
  static std::once_flag once;
  std::call_once(once, [] {
    dart::constraint::ContactConstraint::setErrorReductionParameter(0.2);
    dart::constraint::ContactConstraint::setMaxErrorReductionVelocity(1e3);
  });
}

// An axis-aligned box: its centre and half sizes.
struct Box {
  Vec3 centre, half;
};

// The compiled model, shared by an engine's simulators (each builds its own world from it).
struct DartModel {
  Scene scene;
  DartDef def;
  HullGeometry hulls;                   // for clearance and validity
  std::vector<Box> body, obstacles;     // the scene's solids
  Vec3 com, box;                        // the body's centre of mass (from the pivot) and bounding box's sides
  DartModel(const Scene& s, const DartDef& d) : scene(s), def(d), hulls(s) {}
};

std::shared_ptr<const DartModel> compile(const Scene& scene, const DartDef& def) {
  if (!std::holds_alternative<SolidParts>(scene.parts) || scene.space->dim() != 6)
    throw std::invalid_argument("the DART engine simulates SE3 scenes (solids)");
  if (scene.solids().body.empty()) throw std::invalid_argument("the DART engine needs the body's solids");
  if (!(def.max_substep_motion >= 1e-5 && def.max_substep_motion <= 0.01))
    throw std::invalid_argument("DART: max_substep_motion in [1e-5, 0.01]");
  const auto boxes = [&](const std::vector<Solid>& solids, const char* what) {
    std::vector<Box> out(solids.size());
    for (std::size_t i = 0; i < solids.size(); ++i)
      if (!as_box(solids[i], &out[i].centre, &out[i].half))
        throw InputError(scene.source, scene.engine_line,
                         "the DART engine simulates axis-aligned boxes only, and solid '" + std::string(what) + "[" +
                             std::to_string(i) + "]' of " + scene.name +
                             " is not one (DART 6.12 has no convex-mesh shape; FCL's triangle-mesh contacts drift and "
                             "sink in: docs/engines-3d.md)");
    return out;
  };
  std::vector<Box> body = boxes(scene.solids().body, "body"), obstacles = boxes(scene.solids().obstacles, "obstacles");
  set_contact_correction();
  auto m = std::make_shared<DartModel>(scene, def);
  m->body = std::move(body);
  m->obstacles = std::move(obstacles);
  // The centre of mass and inertia of the body's bounding box, of unit mass: the scheme sets the
  // velocity before every substep, so they only shape how a contact turns the body within one.
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (const Solid& s : scene.solids().body)
    for (const Vec3& v : s) {
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
    }
  m->com = {(lo.x + hi.x) / 2, (lo.y + hi.y) / 2, (lo.z + hi.z) / 2};
  m->box = {std::max(1e-6, hi.x - lo.x), std::max(1e-6, hi.y - lo.y), std::max(1e-6, hi.z - lo.z)};
  return m;
}

Eigen::Isometry3d placed(const Vec3& at) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(at.x, at.y, at.z);
  return t;
}

class DartSimulator final : public HullGeometrySimulator {
 public:
  explicit DartSimulator(std::shared_ptr<const DartModel> m)
      : HullGeometrySimulator(m->scene, "dart", m->def.analytic_free_space, m->hulls),
        m_(std::move(m)),
        world_(dart::simulation::World::create()) {
    world_->setGravity(Eigen::Vector3d::Zero());
    world_->getConstraintSolver()->setCollisionDetector(dart::collision::DARTCollisionDetector::create());
    dd::SkeletonPtr fixture = dd::Skeleton::create("fixture");
    dd::BodyNode* ground = fixture->createJointAndBodyNodePair<dd::WeldJoint>().second;
    for (const Box& b : m_->obstacles) add_shape(ground, b);
    fixture->setMobile(false);
    world_->addSkeleton(fixture);
    body_ = dd::Skeleton::create("body");
    auto pair = body_->createJointAndBodyNodePair<dd::FreeJoint>();
    joint_ = pair.first;
    node_ = pair.second;
    for (const Box& b : m_->body) add_shape(node_, b);
    dd::Inertia inertia;
    inertia.setMass(1.0);
    inertia.setLocalCOM(Eigen::Vector3d(m_->com.x, m_->com.y, m_->com.z));
    inertia.setMoment(dd::BoxShape::computeInertia(Eigen::Vector3d(m_->box.x, m_->box.y, m_->box.z), 1.0));
    node_->setInertia(inertia);
    world_->addSkeleton(body_);
    set_friction(m_->scene.physics.friction);
  }

 private:
  void add_shape(dd::BodyNode* node, const Box& b) {
    dd::ShapeNode* shape = node->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(
        std::make_shared<dd::BoxShape>(Eigen::Vector3d(2 * b.half.x, 2 * b.half.y, 2 * b.half.z)));
    shape->setRelativeTransform(placed(b.centre));
    shape->getDynamicsAspect()->setRestitutionCoeff(0.0);
    shapes_.push_back(shape);
  }

  // DART takes the smaller of a pair's coefficients: every shape gets it.
  void set_friction(double mu) override {
    for (dd::ShapeNode* s : shapes_) s->getDynamicsAspect()->setFrictionCoeff(mu);
  }

  Pose engine_step(const Pose& pose, const Twist& v, double dt) override {
    if (!(dt > 0.0)) throw std::invalid_argument("dart engine: a step needs dt > 0 (its timestep)");
    const int n = std::max(m_->scene.physics.substeps,
                           static_cast<int>(std::ceil(sweep(v, dt) / m_->def.max_substep_motion - 1e-9)));
    const double h = dt / n;
    if (h != world_->getTimeStep()) world_->setTimeStep(h);
    const Quat q0 = quat_from_rotvec(&pose.q[kRx]);
    Eigen::Isometry3d start = Eigen::Isometry3d::Identity();
    start.linear() = Eigen::Quaterniond(q0[0], q0[1], q0[2], q0[3]).toRotationMatrix();
    start.translation() = Eigen::Vector3d(pose[kX], pose[kY], pose[kZ]);
    joint_->setTransform(start);
    body_->resetVelocities();
    body_->resetAccelerations();
    const Eigen::Vector3d linear(v[0], v[1], v[2]), angular(v[3], v[4], v[5]);
    for (int k = 0; k < n; ++k) {
      joint_->setAngularVelocity(angular);
      joint_->setLinearVelocity(linear);
      world_->step();
    }
    const Eigen::Isometry3d& end = node_->getWorldTransform();
    const Eigen::Quaterniond r(end.linear());
    Pose out;
    for (int i = 0; i < 3; ++i) out[i] = end.translation()[i];
    rotvec_from_quat({r.w(), r.x(), r.y(), r.z()}, &out.q[kRx]);
    return out;
  }

  std::shared_ptr<const DartModel> m_;
  dart::simulation::WorldPtr world_;
  dd::SkeletonPtr body_;
  dd::FreeJoint* joint_ = nullptr;
  dd::BodyNode* node_ = nullptr;
  std::vector<dd::ShapeNode*> shapes_;
};

}  // namespace

DartDef dart_def_for(const Scene& scene) {
  DartDef out;
  out.max_substep_motion = bullet_def_for(scene).max_substep_motion;  // one rule for the clearance
  return out;
}

std::unique_ptr<Engine> make_dart_engine(const Scene& scene, const DartDef& def) {
  // What a plan file records (make_dart_engine reads it back).
  const EngineInfo info{"dart",
                        {{"analytic_free_space", def.analytic_free_space ? 1.0 : 0.0},
                         {"max_substep_motion", def.max_substep_motion}}};
  return std::make_unique<Se3Engine<DartSimulator, DartModel>>(compile(scene, def), info);
}

std::unique_ptr<Engine> make_dart_engine(const Scene& scene, const EngineInfo& info, const std::string& source) {
  if (info.name != "dart") throw InputError(source, 0, "the plan was built by engine '" + info.name + "', not dart");
  DartDef def;
  for (const auto& [name, value] : info.parameters) {
    if (name == "analytic_free_space" && (value == 0.0 || value == 1.0)) def.analytic_free_space = value == 1.0;
    else if (name == "max_substep_motion" && value >= 1e-5 && value <= 0.01) def.max_substep_motion = value;
    else throw InputError(source, 0, "dart engine parameter '" + name + "' is unknown or out of range");
  }
  return make_dart_engine(scene, def);
}

}  // namespace cmdp

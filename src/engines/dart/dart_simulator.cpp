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

#include "cmdp/engines/bullet.hpp"
#include "cmdp/error.hpp"
#include "cmdp/space/se3.hpp"
#include "engines/box_solid.hpp"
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

// The compiled model, shared by an engine's simulators (each builds its own world from it).
struct DartModel {
  Scene scene;
  DartDef def;
  std::shared_ptr<const Engine> geometry;  // Bullet's hulls, for clearance and validity
  double skins = 0.0;                      // what the geometry engine's clearance leaves out: its two skins
  Vec3 com, box;                           // the body's centre of mass (from the pivot) and bounding box's sides
};

std::shared_ptr<const DartModel> compile(const Scene& scene, const DartDef& def) {
  if (!std::holds_alternative<SolidParts>(scene.parts) || scene.space->dim() != 6)
    throw std::invalid_argument("the DART engine simulates SE3 scenes (solids)");
  if (scene.solids().body.empty()) throw std::invalid_argument("the DART engine needs the body's solids");
  if (!(def.max_substep_motion >= 1e-5 && def.max_substep_motion <= 0.01))
    throw std::invalid_argument("DART: max_substep_motion in [1e-5, 0.01]");
  for (const auto& [solids, what] : {std::pair{&scene.solids().body, "body"}, std::pair{&scene.solids().obstacles, "obstacles"}})
    for (std::size_t i = 0; i < solids->size(); ++i) {
      Vec3 c, h;
      if (!as_box((*solids)[i], &c, &h))
        throw InputError(scene.source, scene.engine_line,
                         "the DART engine simulates axis-aligned boxes only, and solid '" + std::string(what) + "[" +
                             std::to_string(i) + "]' of " + scene.name +
                             " is not one (DART 6.12 has no convex-mesh shape; FCL's triangle-mesh contacts drift and "
                             "sink in: docs/engines-3d.md)");
    }
  set_contact_correction();
  auto m = std::make_shared<DartModel>();
  m->scene = scene;
  m->def = def;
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
  BulletDef geometry;
  geometry.analytic_free_space = false;
  m->geometry = make_bullet_engine(scene, geometry);
  m->skins = 2.0 * geometry.margin;
  return m;
}

Eigen::Isometry3d placed(const Vec3& at) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(at.x, at.y, at.z);
  return t;
}

class DartSimulator final : public Se3EngineSimulator {
 public:
  explicit DartSimulator(std::shared_ptr<const DartModel> m)
      : Se3EngineSimulator(m->scene, "dart", m->def.analytic_free_space),
        m_(std::move(m)),
        geometry_(m_->geometry->make_simulator()),
        world_(dart::simulation::World::create()) {
    world_->setGravity(Eigen::Vector3d::Zero());
    world_->getConstraintSolver()->setCollisionDetector(dart::collision::DARTCollisionDetector::create());
    const auto& solids = m_->scene.solids();
    dd::SkeletonPtr fixture = dd::Skeleton::create("fixture");
    dd::BodyNode* ground = fixture->createJointAndBodyNodePair<dd::WeldJoint>().second;
    for (const Solid& s : solids.obstacles) add_shape(ground, s);
    fixture->setMobile(false);
    world_->addSkeleton(fixture);
    body_ = dd::Skeleton::create("body");
    auto pair = body_->createJointAndBodyNodePair<dd::FreeJoint>();
    joint_ = pair.first;
    node_ = pair.second;
    for (const Solid& s : solids.body) add_shape(node_, s);
    dd::Inertia inertia;
    inertia.setMass(1.0);
    inertia.setLocalCOM(Eigen::Vector3d(m_->com.x, m_->com.y, m_->com.z));
    inertia.setMoment(dd::BoxShape::computeInertia(Eigen::Vector3d(m_->box.x, m_->box.y, m_->box.z), 1.0));
    node_->setInertia(inertia);
    world_->addSkeleton(body_);
    set_friction(m_->scene.physics.friction);
  }

  // The fixture moves in the world's geometry too (the base class moves the body relative to it).
  void set_world(const World& world) override {
    Se3EngineSimulator::set_world(world);
    geometry_->set_world(world);
  }

  bool is_valid(const Pose& pose) const override { return geometry_->is_valid(pose); }
  // The true shapes' gap (DART keeps no skin): the geometry engine's, its skins given back.
  double clearance(const Pose& pose) const override { return geometry_->clearance(pose) + m_->skins; }

 private:
  void add_shape(dd::BodyNode* node, const Solid& s) {
    Vec3 c, h;
    as_box(s, &c, &h);  // compile() saw that every solid is one
    dd::ShapeNode* shape = node->createShapeNodeWith<dd::CollisionAspect, dd::DynamicsAspect>(
        std::make_shared<dd::BoxShape>(Eigen::Vector3d(2 * h.x, 2 * h.y, 2 * h.z)));
    shape->setRelativeTransform(placed(c));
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
  std::unique_ptr<Simulator> geometry_;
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

// DART 6.12 (Debian's libdart): a World with the default collision detector (FCL) or DART's own
// (boxes, spheres and ellipsoids only), the boxed LCP constraint solver (Dantzig), the body on a FreeJoint, static boxes on WeldJoints.
// Not <dart/dart.hpp>: Debian 12 ships a header of it (IkFast.hpp) whose include is missing.
#include <dart/dynamics/BodyNode.hpp>
#include <dart/dynamics/BoxShape.hpp>
#include <dart/dynamics/FreeJoint.hpp>
#include <dart/dynamics/ShapeNode.hpp>
#include <dart/dynamics/Skeleton.hpp>
#include <dart/dynamics/WeldJoint.hpp>
#include <dart/collision/dart/DARTCollisionDetector.hpp>
#include <dart/constraint/ConstraintSolver.hpp>
#include <dart/simulation/World.hpp>

#include "probe.hpp"

namespace engines3d {
namespace {

using namespace dart::dynamics;

class DartProbe final : public Probe {
 public:
  DartProbe(const World3& w, bool own_detector) : world_(dart::simulation::World::create()) {
    world_->setGravity(Eigen::Vector3d::Zero());
    if (own_detector)
      world_->getConstraintSolver()->setCollisionDetector(dart::collision::DARTCollisionDetector::create());
    int k = 0;
    for (const StaticBox& s : w.statics) {
      SkeletonPtr fixed = Skeleton::create("static" + std::to_string(k++));
      auto pair = fixed->createJointAndBodyNodePair<WeldJoint>();
      Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
      t.translation() = Eigen::Vector3d(s.centre[0], s.centre[1], s.centre[2]);
      pair.first->setTransformFromParentBodyNode(t);
      auto* shape = pair.second->createShapeNodeWith<CollisionAspect, DynamicsAspect>(
          std::make_shared<BoxShape>(Eigen::Vector3d(2 * s.half[0], 2 * s.half[1], 2 * s.half[2])));
      shape->getDynamicsAspect()->setFrictionCoeff(w.mu);
      shape->getDynamicsAspect()->setRestitutionCoeff(0.0);
      world_->addSkeleton(fixed);
    }
    body_ = Skeleton::create("body");
    auto pair = body_->createJointAndBodyNodePair<FreeJoint>();
    joint_ = pair.first;
    node_ = pair.second;
    auto box = std::make_shared<BoxShape>(Eigen::Vector3d(2 * w.body_half[0], 2 * w.body_half[1], 2 * w.body_half[2]));
    auto* shape = node_->createShapeNodeWith<CollisionAspect, DynamicsAspect>(box);
    shape->getDynamicsAspect()->setFrictionCoeff(w.mu);
    shape->getDynamicsAspect()->setRestitutionCoeff(0.0);
    Inertia inertia;
    inertia.setMass(1.0);
    inertia.setMoment(box->computeInertia(1.0));
    node_->setInertia(inertia);
    world_->addSkeleton(body_);
  }

  void place(const Vec3& p, const Quat& q) override {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
    t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
    joint_->setTransform(t);
    body_->resetVelocities();
  }
  void substep(const Vec3& v, const Vec3& w, double h) override {
    if (world_->getTimeStep() != h) world_->setTimeStep(h);
    joint_->setLinearVelocity(Eigen::Vector3d(v[0], v[1], v[2]));
    joint_->setAngularVelocity(Eigen::Vector3d(w[0], w[1], w[2]));
    world_->step();
  }
  void pose(Vec3& p, Quat& q) const override {
    const Eigen::Isometry3d& t = node_->getWorldTransform();
    p = {t.translation().x(), t.translation().y(), t.translation().z()};
    const Eigen::Quaterniond r(t.linear());
    q = {r.w(), r.x(), r.y(), r.z()};
  }

 private:
  dart::simulation::WorldPtr world_;
  SkeletonPtr body_;
  FreeJoint* joint_ = nullptr;
  BodyNode* node_ = nullptr;
};

}  // namespace

std::unique_ptr<Probe> make_dart_probe(const World3& world) { return std::make_unique<DartProbe>(world, false); }
std::unique_ptr<Probe> make_dart_own_probe(const World3& world) { return std::make_unique<DartProbe>(world, true); }

}  // namespace engines3d

// Bullet 3.24 (Debian's double-precision build, bullet-float64): btDiscreteDynamicsWorld with the
// sequential-impulse solver (its default 10 iterations, or 50), box shapes with a 0.001 margin (the default 0.04 would round every box).
#include <btBulletDynamicsCommon.h>

#include "probe.hpp"

namespace engines3d {
namespace {

class BulletProbe final : public Probe {
 public:
  // hulls: every box as a convex hull with polyhedral features, collided by the separating-axis
  // test with contact clipping (what cmdp's Bullet engine does); else Bullet's box shapes.
  BulletProbe(const World3& w, int iterations, bool hulls)
      : dispatcher_(&config_), world_(&dispatcher_, &broadphase_, &solver_, &config_), body_shape_(half(w.body_half)) {
    world_.setGravity(btVector3(0, 0, 0));
    world_.getSolverInfo().m_numIterations = iterations;
    world_.getDispatchInfo().m_enableSatConvex = hulls;
    for (const StaticBox& s : w.statics) {
      if (hulls) shapes_.push_back(hull(s.half));
      else shapes_.push_back(std::make_unique<btBoxShape>(half(s.half)));
      shapes_.back()->setMargin(kMargin);
      btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shapes_.back().get());
      info.m_startWorldTransform.setOrigin(btVector3(s.centre[0], s.centre[1], s.centre[2]));
      info.m_friction = 1.0;  // Bullet multiplies the two bodies' coefficients: the body's is mu
      statics_.push_back(std::make_unique<btRigidBody>(info));
      world_.addRigidBody(statics_.back().get());
    }
    body_shape_.setMargin(kMargin);
    if (hulls) {
      body_hull_ = hull(w.body_half);
      body_hull_->setMargin(kMargin);
    }
    btCollisionShape* body_shape = hulls ? static_cast<btCollisionShape*>(body_hull_.get()) : &body_shape_;
    btVector3 inertia;
    body_shape_.calculateLocalInertia(1.0, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(1.0, nullptr, body_shape, inertia);
    info.m_friction = w.mu;
    info.m_restitution = 0.0;
    body_ = std::make_unique<btRigidBody>(info);
    body_->setActivationState(DISABLE_DEACTIVATION);
    world_.addRigidBody(body_.get());
  }
  ~BulletProbe() override {
    world_.removeRigidBody(body_.get());
    for (auto& s : statics_) world_.removeRigidBody(s.get());
  }

  void place(const Vec3& p, const Quat& q) override {
    btTransform t(btQuaternion(q[1], q[2], q[3], q[0]), btVector3(p[0], p[1], p[2]));
    body_->setCenterOfMassTransform(t);
    body_->updateInertiaTensor();
    body_->setLinearVelocity(btVector3(0, 0, 0));
    body_->setAngularVelocity(btVector3(0, 0, 0));
    body_->clearForces();
    // Forget what earlier calls cached (contact manifolds, the solver's warm start and seed), so
    // that a call depends on its arguments only, as a Simulator's must.
    world_.removeRigidBody(body_.get());
    body_->setInterpolationWorldTransform(t);
    body_->setInterpolationLinearVelocity(btVector3(0, 0, 0));
    body_->setInterpolationAngularVelocity(btVector3(0, 0, 0));
    solver_.reset();
    world_.addRigidBody(body_.get());
  }
  void substep(const Vec3& v, const Vec3& w, double h) override {
    body_->setLinearVelocity(btVector3(v[0], v[1], v[2]));
    body_->setAngularVelocity(btVector3(w[0], w[1], w[2]));
    world_.stepSimulation(h, 0, h);  // one fixed step of h
  }
  void pose(Vec3& p, Quat& q) const override {
    const btTransform& t = body_->getWorldTransform();
    p = {t.getOrigin().x(), t.getOrigin().y(), t.getOrigin().z()};
    const btQuaternion r = t.getRotation();
    q = {r.w(), r.x(), r.y(), r.z()};
  }

 private:
  static constexpr double kMargin = 0.001;
  static btVector3 half(const Vec3& h) { return btVector3(h[0], h[1], h[2]); }
  static std::unique_ptr<btConvexHullShape> hull(const Vec3& h) {
    auto s = std::make_unique<btConvexHullShape>();
    for (int k = 0; k < 8; ++k) s->addPoint(btVector3(k & 1 ? h[0] : -h[0], k & 2 ? h[1] : -h[1], k & 4 ? h[2] : -h[2]), false);
    s->recalcLocalAabb();
    s->initializePolyhedralFeatures();
    return s;
  }
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  btBoxShape body_shape_;
  std::vector<std::unique_ptr<btPolyhedralConvexShape>> shapes_;
  std::unique_ptr<btConvexHullShape> body_hull_;
  std::vector<std::unique_ptr<btRigidBody>> statics_;
  std::unique_ptr<btRigidBody> body_;
};

}  // namespace

std::unique_ptr<Probe> make_bullet_probe(const World3& world) { return std::make_unique<BulletProbe>(world, 10, false); }
std::unique_ptr<Probe> make_bullet50_probe(const World3& world) { return std::make_unique<BulletProbe>(world, 50, false); }
std::unique_ptr<Probe> make_bullet_hull_probe(const World3& world) { return std::make_unique<BulletProbe>(world, 50, true); }

}  // namespace engines3d

// Bullet 3.24 (Debian's `bullet`: float scalars) behind the engine interface, for SE3 (docs/engines-3d.md): the
// quasi-static velocity-controlled scheme of the SE2 simulator in 3D. Before every substep the
// body's twist is set to the command (the grasp pivot's velocity and the angular velocity, carried
// to the centre of mass), Bullet steps, and contact removes what it forbids.
//
// Each simulator keeps one Bullet world and resets it before every call (the body's transform and
// world-frame inertia, the broadphase with its proxies' ids and pairs, the solver's seed): a call
// then depends on its arguments only, bit for bit as in a fresh world, whatever calls came before
// (tests/engines/bullet_simulator.cpp).
#include <btBulletDynamicsCommon.h>
#include <BulletCollision/CollisionShapes/btConvexPolyhedron.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "cmdp/engines/bullet.hpp"
#include "cmdp/error.hpp"
#include "cmdp/space/se3.hpp"
#include "engines/se3_engine_simulator.hpp"

namespace cmdp {
namespace {

using namespace se3;

// The compiled model, shared by an engine's simulators: the body's solids about its centre of mass,
// the offset of that centre from the pivot, the obstacles.
struct BulletModel {
  Scene scene;
  BulletDef def;
  Vec3 com;                       // centre of mass in the body frame (from the pivot)
  std::vector<Solid> body;        // body solids, about the centre of mass
  double radius = 0.0;            // farthest body point from the pivot
};

std::shared_ptr<const BulletModel> compile(const Scene& scene, const BulletDef& def) {
  if (!std::holds_alternative<SolidParts>(scene.parts) || scene.space->dim() != 6)
    throw std::invalid_argument("the Bullet engine simulates SE3 scenes (solids)");
  if (scene.solids().body.empty()) throw std::invalid_argument("the Bullet engine needs the body's solids");
  if (!(def.solver_iterations >= 1 && def.solver_iterations <= 1000) || !(def.margin > 0.0 && def.margin <= 0.01) ||
      !(def.max_substep_motion >= 1e-5 && def.max_substep_motion <= 0.01))
    throw std::invalid_argument("Bullet: solver_iterations from 1 to 1000, margin in (0, 0.01], max_substep_motion in [1e-5, 0.01]");
  auto m = std::make_shared<BulletModel>();
  m->scene = scene;
  m->def = def;
  // The centre of mass: each solid's point mean, weighted by its bounding box's volume (uniform
  // density, exact for boxes and regular prisms).
  double total = 0.0;
  for (const Solid& s : scene.solids().body) {
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300}, mean;
    for (const Vec3& v : s) {
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
      mean = {mean.x + v.x / s.size(), mean.y + v.y / s.size(), mean.z + v.z / s.size()};
    }
    const double vol = std::max(1e-12, (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z));
    m->com = {m->com.x + vol * mean.x, m->com.y + vol * mean.y, m->com.z + vol * mean.z};
    total += vol;
  }
  m->com = {m->com.x / total, m->com.y / total, m->com.z / total};
  for (const Solid& s : scene.solids().body) {
    Solid c;
    for (const Vec3& v : s) c.push_back({v.x - m->com.x, v.y - m->com.y, v.z - m->com.z});
    m->body.push_back(c);
  }
  m->radius = scene.body_radius();
  return m;
}

std::unique_ptr<btConvexHullShape> hull(const Solid& s, double margin) {
  auto h = std::make_unique<btConvexHullShape>();
  for (const Vec3& v : s) h->addPoint(btVector3(v.x, v.y, v.z), false);
  h->recalcLocalAabb();
  h->setMargin(margin);
  // Faces and edges for the separating-axis test and contact clipping: a face resting on a face
  // gets its whole contact patch in one call, not one GJK point per call.
  h->initializePolyhedralFeatures();
  return h;
}

btQuaternion bt_quat(const Pose& p) {
  const Quat q = quat_from_rotvec(&p.q[kRx]);
  return btQuaternion(q[1], q[2], q[3], q[0]);
}

class BulletSimulator final : public Se3EngineSimulator {
 public:
  explicit BulletSimulator(std::shared_ptr<const BulletModel> model)
      : Se3EngineSimulator(model->scene, "bullet", model->def.analytic_free_space),
        m_(std::move(model)),
        dispatcher_(&config_),
        world_(&dispatcher_, &broadphase_, &solver_, &config_) {
    world_.setGravity(btVector3(0, 0, 0));
    world_.getSolverInfo().m_numIterations = m_->def.solver_iterations;
    world_.getDispatchInfo().m_enableSatConvex = true;
    const double mu = m_->scene.physics.friction;
    for (const Solid& s : m_->scene.solids().obstacles) {
      obstacle_shapes_.push_back(hull(s, m_->def.margin));
      btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, obstacle_shapes_.back().get());
      info.m_friction = 1.0;  // Bullet multiplies the two coefficients: the body's is mu
      info.m_restitution = 0.0;
      obstacles_.push_back(std::make_unique<btRigidBody>(info));
      world_.addRigidBody(obstacles_.back().get());
      obstacle_planes_.push_back(supporting_planes(*obstacle_shapes_.back(), s, m_->def.margin));
    }
    for (const Solid& s : m_->body) {
      body_parts_.push_back(hull(s, m_->def.margin));
      compound_.addChildShape(btTransform::getIdentity(), body_parts_.back().get());
      body_spheres_.push_back(bounding_sphere(s, m_->def.margin));
    }
    btVector3 inertia;
    compound_.calculateLocalInertia(1.0, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(1.0, nullptr, &compound_, inertia);
    info.m_friction = mu;
    info.m_restitution = 0.0;
    info.m_linearDamping = info.m_angularDamping = 0.0;
    body_ = std::make_unique<btRigidBody>(info);
    body_->setActivationState(DISABLE_DEACTIVATION);
    world_.addRigidBody(body_.get());
  }
  ~BulletSimulator() override {
    world_.removeRigidBody(body_.get());
    for (auto& o : obstacles_) world_.removeRigidBody(o.get());
  }

  // True shapes overlap no obstacle: their distance (the margins' gap plus both margins) is positive.
  bool is_valid(const Pose& pose) const override { return clearance(pose) + 2.0 * m_->def.margin > 0.0; }

  // The signed gap between the margin-grown shapes (Bullet's contact surfaces): GJK's distance, and
  // EPA's penetration depth (negative) where they overlap; the minimum over every (body part,
  // obstacle) pair. A pair is asked in order of a lower bound on
  // its gap (the part's bounding sphere against the obstacle's supporting planes), and the pairs
  // whose bound is positive and above the least gap found are not asked: GJK's distance is that of
  // a point of the pair's Minkowski difference, never below the true gap, so none of them could be
  // the minimum and the answer is the one of asking every pair. (Bullet's scalars are floats here:
  // the bound must clear the least gap by kBoundSlack of the body's size, far above their rounding.)
  double clearance(const Pose& pose) const override {
    const btTransform com = com_transform(to_scene(pose));
    const std::size_t obstacles = obstacle_shapes_.size();
    pairs_.clear();
    for (std::size_t i = 0; i < body_parts_.size(); ++i) {
      const btVector3 c = com * body_spheres_[i].centre;
      for (std::size_t j = 0; j < obstacles; ++j) {
        double bound = -std::numeric_limits<double>::infinity();
        for (const Plane& p : obstacle_planes_[j]) bound = std::max(bound, p.n.dot(c) + p.d);
        bound -= body_spheres_[i].radius;
        if (std::isnan(bound)) bound = -std::numeric_limits<double>::infinity();  // asked, as before
        pairs_.push_back({bound, static_cast<std::uint32_t>(i * obstacles + j)});
      }
    }
    std::sort(pairs_.begin(), pairs_.end());
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [bound, k] : pairs_) {
      if (bound - slack_ > std::max(0.0, best)) break;
      btVoronoiSimplexSolver simplex;
      btGjkEpaPenetrationDepthSolver epa;
      btGjkPairDetector gjk(body_parts_[k / obstacles].get(), obstacle_shapes_[k % obstacles].get(), &simplex, &epa);
      btGjkPairDetector::ClosestPointInput in;
      in.m_transformA = com;
      in.m_transformB = btTransform::getIdentity();
      btPointCollector out;
      gjk.getClosestPoints(in, out, nullptr);
      const double d = out.m_hasResult ? out.m_distance : -2.0 * m_->def.margin;
      best = std::min(best, d);
    }
    return best;
  }

 private:
  // Bullet multiplies the body's coefficient by the obstacles' 1.0.
  void set_friction(double mu) override { body_->setFriction(mu); }

  btTransform com_transform(const Pose& pose) const {
    const btQuaternion q = bt_quat(pose);
    const btVector3 c = quatRotate(q, btVector3(m_->com.x, m_->com.y, m_->com.z));
    return btTransform(q, btVector3(pose[kX], pose[kY], pose[kZ]) + c);
  }

  Pose engine_step(const Pose& pose, const Twist& v, double dt) override {
    const btTransform start = com_transform(pose);
    // Forget every earlier call: the broadphase's tree, its proxies' ids (which order the contact
    // pairs the solver follows) and the pairs are rebuilt from nothing, in the same order each time.
    world_.removeRigidBody(body_.get());
    for (auto& o : obstacles_) world_.removeRigidBody(o.get());
    broadphase_.resetPool(&dispatcher_);
    body_->setCenterOfMassTransform(start);
    body_->updateInertiaTensor();
    body_->setLinearVelocity(btVector3(0, 0, 0));
    body_->setAngularVelocity(btVector3(0, 0, 0));
    body_->clearForces();
    solver_.reset();
    for (auto& o : obstacles_) world_.addRigidBody(o.get());
    world_.addRigidBody(body_.get());
    // At least the scene's substeps, and no substep moving any point by more than max_substep_motion.
    const int n = std::max(m_->scene.physics.substeps,
                           static_cast<int>(std::ceil(sweep(v, dt) / m_->def.max_substep_motion - 1e-9)));
    const double h = dt / n;
    const btVector3 vp(v[0], v[1], v[2]), w(v[3], v[4], v[5]);
    const btVector3 com_local(m_->com.x, m_->com.y, m_->com.z);
    for (int k = 0; k < n; ++k) {
      // The pivot's velocity carried to the centre of mass: v_com = v_pivot + w x (R c).
      const btVector3 c = quatRotate(body_->getWorldTransform().getRotation(), com_local);
      body_->setLinearVelocity(vp + w.cross(c));
      body_->setAngularVelocity(w);
      world_.stepSimulation(h, 0, h);
    }
    const btTransform& end = body_->getWorldTransform();
    const btQuaternion q = end.getRotation();
    const btVector3 pivot = end.getOrigin() - quatRotate(q, com_local);
    Pose out;
    out[kX] = pivot.x();
    out[kY] = pivot.y();
    out[kZ] = pivot.z();
    rotvec_from_quat({q.w(), q.x(), q.y(), q.z()}, &out.q[kRx]);
    return out;
  }

  // Half-spaces n.x + d <= 0 (unit n) holding an obstacle grown by its margin: its faces' and the
  // axes' supporting planes. Any unit n gives one; the faces give the tight ones.
  struct Plane {
    btVector3 n;
    double d;
  };
  static constexpr double kBoundSlack = 1e-4;
  static std::vector<Plane> supporting_planes(const btConvexHullShape& shape, const Solid& s, double margin) {
    std::vector<btVector3> normals;
    for (int k = 0; k < 3; ++k)
      for (double sign : {-1.0, 1.0}) {
        btVector3 n(0, 0, 0);
        n[k] = sign;
        normals.push_back(n);
      }
    if (const btConvexPolyhedron* poly = shape.getConvexPolyhedron())
      for (int f = 0; f < poly->m_faces.size(); ++f) {
        const btScalar* p = poly->m_faces[f].m_plane;
        const btVector3 n(p[0], p[1], p[2]);
        if (n.length() > 0.5) normals.push_back(n.normalized());
      }
    std::vector<Plane> out;
    for (const btVector3& n : normals) {
      double reach = -std::numeric_limits<double>::infinity();
      for (const Vec3& v : s) reach = std::max(reach, static_cast<double>(n.dot(btVector3(v.x, v.y, v.z))));
      out.push_back({n, -reach - margin});
    }
    return out;
  }
  // A body part's bounding sphere (grown by its margin) about its vertices' mean, in the body's
  // centre-of-mass frame.
  struct Sphere {
    btVector3 centre;
    double radius;
  };
  static Sphere bounding_sphere(const Solid& s, double margin) {
    btVector3 c(0, 0, 0);
    for (const Vec3& v : s) c += btVector3(v.x, v.y, v.z) / static_cast<double>(s.size());
    double r = 0.0;
    for (const Vec3& v : s) r = std::max(r, static_cast<double>((btVector3(v.x, v.y, v.z) - c).length()));
    return {c, r + margin};
  }

  std::shared_ptr<const BulletModel> m_;
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btSequentialImpulseConstraintSolver solver_;
  btDiscreteDynamicsWorld world_;
  std::vector<std::unique_ptr<btConvexHullShape>> obstacle_shapes_, body_parts_;
  std::vector<std::unique_ptr<btRigidBody>> obstacles_;
  std::vector<std::vector<Plane>> obstacle_planes_;
  std::vector<Sphere> body_spheres_;
  mutable std::vector<std::pair<double, std::uint32_t>> pairs_;  // clearance's scratch: (bound, pair)
  double slack_ = kBoundSlack * m_->radius;
  btCompoundShape compound_;
  std::unique_ptr<btRigidBody> body_;
};

}  // namespace

BulletDef bullet_def_for(const Scene& scene) {
  BulletDef out;
  const double gap = task_clearance(scene, [&](const Pose& p) {
    BulletDef def;
    def.analytic_free_space = false;
    return BulletSimulator(compile(scene, def)).clearance(p) + 2.0 * def.margin;  // the true shapes' gap
  });
  if (gap > 0 && gap < kTightClearance) {
    out.margin = gap / 20;
    out.max_substep_motion = gap / 2;
  }
  return out;
}

std::unique_ptr<Engine> make_bullet_engine(const Scene& scene, const BulletDef& def) {
  // What a plan file records (make_bullet_engine reads it back).
  const EngineInfo info{"bullet",
                        {{"analytic_free_space", def.analytic_free_space ? 1.0 : 0.0},
                         {"solver_iterations", static_cast<double>(def.solver_iterations)},
                         {"margin", def.margin},
                         {"max_substep_motion", def.max_substep_motion}}};
  return std::make_unique<Se3Engine<BulletSimulator, BulletModel>>(compile(scene, def), info);
}

std::unique_ptr<Engine> make_bullet_engine(const Scene& scene, const EngineInfo& info, const std::string& source) {
  if (info.name != "bullet") throw InputError(source, 0, "the plan was built by engine '" + info.name + "', not bullet");
  BulletDef def;
  for (const auto& [name, value] : info.parameters) {
    if (name == "analytic_free_space" && (value == 0.0 || value == 1.0)) def.analytic_free_space = value == 1.0;
    else if (name == "solver_iterations" && value >= 1 && value <= 1000 && value == std::floor(value))
      def.solver_iterations = static_cast<int>(value);
    else if (name == "margin" && value > 0.0 && value <= 0.01) def.margin = value;
    else if (name == "max_substep_motion" && value >= 1e-5 && value <= 0.01) def.max_substep_motion = value;
    else throw InputError(source, 0, "bullet engine parameter '" + name + "' is unknown or out of range");
  }
  return make_bullet_engine(scene, def);
}

}  // namespace cmdp

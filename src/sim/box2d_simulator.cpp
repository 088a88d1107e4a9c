#include "cmdp/sim/box2d_simulator.hpp"

#include <box2d/b2_body.h>
#include <box2d/b2_distance.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_world.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace cmdp {
namespace {

// No body point moves farther than this in one Box2D step, so a fresh contact is always caught
// inside the skin before the true polygons can overlap (skin sum = 2 x 0.01).
constexpr double kMaxSubstepMotion = 1.8 * b2_polygonRadius;
// Clearance that must remain beyond the sweep for the analytic free-space step (float rounding).
constexpr double kAnalyticMargin = 1e-4;

b2PolygonShape make_shape(const Polygon& p) {
  b2Vec2 pts[b2_maxPolygonVertices];
  for (size_t i = 0; i < p.size(); ++i) pts[i].Set(static_cast<float>(p[i].x), static_cast<float>(p[i].y));
  b2PolygonShape shape;
  shape.Set(pts, static_cast<int32>(p.size()));  // validated beforehand: convex, 3..8 vertices
  return shape;
}

}  // namespace

double polygon_skin() { return b2_polygonRadius; }

Box2DSimulator::Box2DSimulator(const Scene& scene, SimOptions options) : scene_(scene), options_(options) {
  double mass = 0.0;
  for (const auto& p : scene.body) {
    body_shapes_.push_back(make_shape(p));
    b2MassData md;
    body_shapes_.back().ComputeMass(&md, 1.0f);
    mass += md.mass;
    local_com_x_ += md.mass * md.center.x;
    local_com_y_ += md.mass * md.center.y;
  }
  local_com_x_ /= mass;
  local_com_y_ /= mass;
  for (const auto& p : scene.obstacles) obstacle_shapes_.push_back(make_shape(p));
  body_radius_ = scene.body_radius();
  placed_.resize(scene.body.size());
}

double Box2DSimulator::sweep(const Twist& v, double dt) const {
  return (std::hypot(v.vx, v.vy) + body_radius_ * std::abs(v.omega)) * dt;
}

double Box2DSimulator::signed_distance(const Pose& pose) const {
  for (size_t i = 0; i < placed_.size(); ++i) place_into(scene_.body[i], pose, placed_[i]);
  double best = std::numeric_limits<double>::infinity();
  const b2Transform xf_body(b2Vec2(static_cast<float>(pose.x), static_cast<float>(pose.y)),
                            b2Rot(static_cast<float>(pose.theta)));
  b2Transform xf_world;
  xf_world.SetIdentity();
  for (size_t i = 0; i < placed_.size(); ++i) {
    for (size_t j = 0; j < scene_.obstacles.size(); ++j) {
      const double sep = sat_separation(placed_[i], scene_.obstacles[j]);
      if (sep < 0.0) {
        best = std::min(best, sep);  // exact penetration depth
        continue;
      }
      if (sep >= best) continue;  // sep bounds the distance from below
      b2DistanceInput in;
      in.proxyA.Set(&body_shapes_[i], 0);
      in.proxyB.Set(&obstacle_shapes_[j], 0);
      in.transformA = xf_body;
      in.transformB = xf_world;
      in.useRadii = false;
      b2SimplexCache cache;
      cache.count = 0;
      b2DistanceOutput out;
      b2Distance(&out, &cache, &in);
      best = std::min(best, static_cast<double>(out.distance));
    }
  }
  return best;
}

bool Box2DSimulator::is_valid(const Pose& pose) const {
  for (size_t i = 0; i < placed_.size(); ++i) {
    place_into(scene_.body[i], pose, placed_[i]);
    for (const auto& obstacle : scene_.obstacles)
      if (sat_separation(placed_[i], obstacle) < 0.0) return false;
  }
  return true;
}

double Box2DSimulator::clearance(const Pose& pose) const { return signed_distance(pose) - 2.0 * b2_polygonRadius; }

bool Box2DSimulator::in_contact(const Pose& pose, double tolerance) const { return clearance(pose) <= tolerance; }

Pose Box2DSimulator::propagate(const Pose& pose, const Twist& command, const Twist& noise, double dt) {
  ++stats_.calls;
  const Twist v = command + noise;
  const Pose free{pose.x + v.vx * dt, pose.y + v.vy * dt, pose.theta + v.omega * dt};  // s' = s + (u + w) dt
  if (options_.analytic_free_space && free_motion_is_clear(pose, v, dt)) return free;
  ++stats_.engine_calls;
  return engine_step(pose, v, dt);
}

// Conservative advancement along the free motion: every body point moves at most L = sweep(v, dt)
// in the step, uniformly in time, so the clearance changes at most L / K between K + 1 equally
// spaced poses. If c_k + c_(k+1) > L / K on every interval, no point can reach an obstacle's skin
// in between, the engine would see no contact, and the analytic step is exact.
bool Box2DSimulator::free_motion_is_clear(const Pose& pose, const Twist& v, double dt) {
  if (std::memcmp(&pose, &memo_pose_, sizeof(Pose)) != 0) {
    memo_pose_ = pose;
    memo_clearance_ = clearance(pose);
  }
  const double L = sweep(v, dt);
  if (memo_clearance_ > L + kAnalyticMargin) return true;
  if (memo_clearance_ <= 0.0) return false;
  constexpr int kIntervals = 4;
  double previous = memo_clearance_;
  for (int k = 1; k <= kIntervals; ++k) {
    const double t = dt * k / kIntervals;
    const double c = clearance({pose.x + v.vx * t, pose.y + v.vy * t, pose.theta + v.omega * t});
    if (previous + c <= L / kIntervals + kAnalyticMargin) return false;
    previous = c;
  }
  return true;
}

CoerceResult Box2DSimulator::coerce(const Pose& pose, int max_iterations) {
  CoerceResult r{pose, is_valid(pose), 0};
  while (!r.ok && r.iterations < max_iterations) {
    ++stats_.calls;
    ++stats_.engine_calls;
    r.pose = engine_step(r.pose, Twist{}, scene_.physics.dt);
    ++r.iterations;
    r.ok = is_valid(r.pose);
  }
  return r;
}

// A fresh world per call: Box2D's broad-phase tree and contact list carry history (proxy ids,
// tree rotations, cached impulses), and results must depend on the arguments only.
Pose Box2DSimulator::engine_step(const Pose& pose, const Twist& v, double dt) {
  b2World world(b2Vec2(0.0f, 0.0f));
  world.SetAllowSleeping(false);
  world.SetContinuousPhysics(false);  // substeps are short enough (kMaxSubstepMotion): no tunnelling
  const float friction = static_cast<float>(scene_.physics.friction);

  b2BodyDef ground_def;
  b2Body* ground = world.CreateBody(&ground_def);
  for (const auto& shape : obstacle_shapes_) {
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.friction = friction;
    ground->CreateFixture(&fd);
  }
  b2BodyDef body_def;
  body_def.type = b2_dynamicBody;
  body_def.position.Set(static_cast<float>(pose.x), static_cast<float>(pose.y));
  body_def.angle = static_cast<float>(pose.theta);
  b2Body* body = world.CreateBody(&body_def);
  for (const auto& shape : body_shapes_) {
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.density = 1.0f;
    fd.friction = friction;
    body->CreateFixture(&fd);
  }

  const int min_steps = static_cast<int>(std::ceil(scene_.physics.substeps * dt / scene_.physics.dt - 1e-9));
  const int n = std::max({1, min_steps, static_cast<int>(std::ceil(sweep(v, dt) / kMaxSubstepMotion))});
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    // Velocity of the centre of mass that carries the pivot exactly along the commanded twist over
    // this substep (the chord, not the tangent, so free motion matches s + v dt).
    const b2Vec2 p = body->GetPosition();
    const double a = body->GetAngle() + v.omega * h;
    const double tx = p.x + v.vx * h + std::cos(a) * local_com_x_ - std::sin(a) * local_com_y_;
    const double ty = p.y + v.vy * h + std::sin(a) * local_com_x_ + std::cos(a) * local_com_y_;
    const b2Vec2 c = body->GetWorldCenter();
    body->SetLinearVelocity(b2Vec2(static_cast<float>((tx - c.x) / h), static_cast<float>((ty - c.y) / h)));
    body->SetAngularVelocity(static_cast<float>(v.omega));
    world.Step(static_cast<float>(h), options_.velocity_iterations, options_.position_iterations);
  }
  const b2Vec2 p = body->GetPosition();
  return {p.x, p.y, body->GetAngle()};
}

}  // namespace cmdp

#include "box2d_simulator.hpp"

#include <box2d/b2_body.h>
#include <box2d/b2_collision.h>
#include <box2d/b2_distance.h>
#include <box2d/b2_fixture.h>
#include <box2d/b2_timer.h>
#include <box2d/b2_world.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <type_traits>

#include "cmdp/error.hpp"
#include "cmdp/space/se2.hpp"

// Box2D's step profiling, switched off. b2World::Step times its phases into b2Profile with
// b2Timer, which on Linux calls gettimeofday: ten or more calls per Box2D step, about a fifth of a
// composite plan (perf record -g, docs/benchmarks.md). cmdp never reads b2World::GetProfile(), and
// no result depends on it, so these definitions take the place of libbox2d's: its calls to b2Timer
// go through the PLT, and the dynamic linker binds them to the first definition in the process --
// this one, since it is linked into the program (ELF symbol interposition). The profile then reads
// zeros; tests/engines/box2d_simulator.cpp checks that the interposition is in effect. Where it is not
// (a library loaded with RTLD_LOCAL, say), Box2D keeps its own timers: slower, the same results.
b2Timer::b2Timer() : m_start_sec(0), m_start_usec(0) {}
void b2Timer::Reset() {}
float b2Timer::GetMilliseconds() const { return 0.0f; }

namespace cmdp {

using se2::kTheta;  // SE2 coordinates of poses and twists (x, y, theta), (vx, vy, omega)
using se2::kX;
using se2::kY;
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

double box2d_polygon_skin() { return b2_polygonRadius; }

Box2DDef box2d_def_for(const Scene& scene) {
  Box2DDef out;
  const double gap = task_clearance(scene, [&](const Pose& p) { return Box2DSimulator(scene).signed_distance(p); });
  if (gap > 0 && gap < kTightClearance) out.length_factor = std::min(1000.0, 4 * kTightClearance / gap);
  return out;
}

Box2DEngine::Box2DEngine(const Scene& scene, const Box2DDef& def) : scene_(scene), def_(def) {
  if (!std::holds_alternative<PlanarParts>(scene.parts) || scene.space->dim() != 3)
    throw std::invalid_argument("the Box2D engine simulates SE2 scenes (polygons in the plane)");
  if (!(def.length_factor >= 1.0 && def.length_factor <= 1000.0))
    throw std::invalid_argument("the Box2D engine's length factor must be from 1 to 1000");
  const double k = def.length_factor;
  parts_ = std::get<PlanarParts>(scene.parts);
  for (auto* polygons : {&parts_.body, &parts_.obstacles})
    for (Polygon& polygon : *polygons)
      for (Vec2& v : polygon) v = {v.x * k, v.y * k};
  double mass = 0.0;
  for (const auto& p : parts().body) {
    body_shapes_.push_back(make_shape(p));
    b2MassData md;
    body_shapes_.back().ComputeMass(&md, 1.0f);
    mass += md.mass;
    local_com_x_ += md.mass * md.center.x;
    local_com_y_ += md.mass * md.center.y;
  }
  local_com_x_ /= mass;
  local_com_y_ /= mass;
  for (const auto& p : parts().obstacles) obstacle_shapes_.push_back(make_shape(p));
  body_radius_ = scene_.body_radius() * k;
}

std::unique_ptr<Simulator> Box2DEngine::make_simulator() const { return std::make_unique<Box2DSimulator>(*this); }
std::unique_ptr<GeometryChecker> Box2DEngine::make_checker() const { return std::make_unique<Box2DSimulator>(*this); }

namespace {
// Every Box2DDef field by name, once: what a plan file records and what is read back from it.
template <class Def, class Visitor>
void visit_def(Def& def, Visitor&& v) {
  v("analytic_free_space", def.analytic_free_space);
  v("velocity_iterations", def.velocity_iterations);
  v("position_iterations", def.position_iterations);
  v("length_factor", def.length_factor);
}
}  // namespace

EngineInfo Box2DEngine::info() const {
  EngineInfo info{"box2d", {}};
  visit_def(def_, [&](const char* name, const auto& value) {
    info.parameters.emplace_back(name, static_cast<double>(value));
  });
  return info;
}

std::unique_ptr<Engine> make_box2d_engine(const Scene& scene, const Box2DDef& def) {
  return std::make_unique<Box2DEngine>(scene, def);
}

std::unique_ptr<Engine> make_box2d_engine(const Scene& scene, const EngineInfo& info, const std::string& source) {
  if (info.name != "box2d") throw InputError(source, 0, "engine '" + info.name + "' is not one this cmdp has (box2d)");
  Box2DDef def;
  std::size_t found = 0;
  visit_def(def, [&](const char* name, auto& field) {
    using Field = std::decay_t<decltype(field)>;
    const std::string what = std::string("box2d engine parameter ") + name;
    const auto it = std::find_if(info.parameters.begin(), info.parameters.end(),
                                 [&](const auto& p) { return p.first == name; });
    if (it == info.parameters.end() && std::string(name) == "length_factor") return;  // older files: 1
    if (it == info.parameters.end()) throw InputError(source, 0, what + " is missing");
    const double v = it->second;
    const bool whole = std::is_same_v<Field, int>;
    const bool ok = std::is_same_v<Field, bool>
                        ? (v == 0.0 || v == 1.0)
                        : (std::isfinite(v) && (!whole || v == std::floor(v)) && v >= 1 && v <= 1000);
    if (!ok) throw InputError(source, 0, what + " = " + std::to_string(v) + " is out of range");
    field = static_cast<Field>(v);
    ++found;
  });
  if (found != info.parameters.size())
    throw InputError(source, 0, "the box2d engine has " + std::to_string(found) + " parameters, the file names " +
                                    std::to_string(info.parameters.size()) + " (an unknown one among them)");
  return make_box2d_engine(scene, def);
}

Box2DSimulator::Box2DSimulator(const Box2DEngine& engine)
    : engine_(engine),
      k_(engine_.def().length_factor),
      scene_(engine_.scene()),
      parts_(engine_.parts()),
      friction_(static_cast<float>(scene_.physics.friction)) {
  placed_.resize(parts_.body.size());
}

void Box2DSimulator::set_world(const World& world) {
  moved_ = world.fixture.has_value();
  const Pose f = world.fixture.value_or(Pose{});
  fixture_x_ = f[kX] * k_;
  fixture_y_ = f[kY] * k_;
  fixture_angle_ = f[kTheta];
  fixture_cos_ = std::cos(fixture_angle_);
  fixture_sin_ = std::sin(fixture_angle_);
  friction_ = static_cast<float>(world.friction >= 0.0 ? world.friction : scene_.physics.friction);
}

// The body relative to the fixture is what the shapes see: p in the world is R^T (p - f) in the
// scene's frame, its angle less the fixture's.
Pose Box2DSimulator::to_scene(const Pose& p) const {
  const double dx = p[kX] - fixture_x_, dy = p[kY] - fixture_y_;
  return {fixture_cos_ * dx + fixture_sin_ * dy, -fixture_sin_ * dx + fixture_cos_ * dy, p[kTheta] - fixture_angle_};
}

Pose Box2DSimulator::from_scene(const Pose& p) const {
  return {fixture_cos_ * p[kX] - fixture_sin_ * p[kY] + fixture_x_, fixture_sin_ * p[kX] + fixture_cos_ * p[kY] + fixture_y_,
          p[kTheta] + fixture_angle_};
}

double Box2DSimulator::sweep(const Twist& v, double dt) const {
  return sweep_in_metres(Twist{v[kX] * k_, v[kY] * k_, v[kTheta]}, dt) / k_;
}

double Box2DSimulator::sweep_in_metres(const Twist& v, double dt) const {
  return (std::hypot(v[kX], v[kY]) + engine_.body_radius() * std::abs(v[kTheta])) * dt;
}

double Box2DSimulator::signed_distance(const Pose& pose) const {
  return signed_distance(to_metres(pose), nullptr) / k_;
}

double Box2DSimulator::signed_distance(const Pose& pose, std::vector<double>* pair_separation) const {
  for (size_t i = 0; i < placed_.size(); ++i) place_into(parts_.body[i], pose, placed_[i]);
  if (pair_separation) pair_separation->resize(placed_.size() * parts_.obstacles.size());
  double best = std::numeric_limits<double>::infinity();
  const b2Transform xf_body(b2Vec2(static_cast<float>(pose[kX]), static_cast<float>(pose[kY])),
                            b2Rot(static_cast<float>(pose[kTheta])));
  b2Transform xf_world;
  xf_world.SetIdentity();
  for (size_t i = 0; i < placed_.size(); ++i) {
    for (size_t j = 0; j < parts_.obstacles.size(); ++j) {
      const double sep = sat_separation(placed_[i], parts_.obstacles[j]);
      if (pair_separation) (*pair_separation)[i * parts_.obstacles.size() + j] = sep;
      if (sep < 0.0) {
        best = std::min(best, sep);  // exact penetration depth
        continue;
      }
      if (sep >= best) continue;  // sep bounds the distance from below
      b2DistanceInput in;
      in.proxyA.Set(&engine_.body_shapes()[i], 0);
      in.proxyB.Set(&engine_.obstacle_shapes()[j], 0);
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
  const Pose p = to_metres(pose);
  return is_valid_in_scene(moved_ ? to_scene(p) : p);
}

bool Box2DSimulator::is_valid_in_scene(const Pose& pose) const {
  for (size_t i = 0; i < placed_.size(); ++i) {
    place_into(parts_.body[i], pose, placed_[i]);
    for (const auto& obstacle : parts_.obstacles)
      if (sat_separation(placed_[i], obstacle) < 0.0) return false;
  }
  return true;
}

double Box2DSimulator::clearance(const Pose& pose) const {
  const Pose p = to_metres(pose);
  return (signed_distance(moved_ ? to_scene(p) : p, nullptr) - 2.0 * b2_polygonRadius) / k_;
}


namespace {
// Box2D asserts (aborts) on values a float cannot hold: nothing of the kind may reach it. Scenes and
// poses given from outside are checked where they enter (check_pose); this is the engine's own
// guard, with room to spare (a float holds 3e38; 1e6 keeps products and sums far from it).
constexpr double kEngineLimit = 1e6;
void require_finite(const Pose& pose, const Twist& v, double dt) {
  bool ok = std::isfinite(dt) && std::abs(dt) <= kEngineLimit;
  for (int i = 0; i < 3; ++i)
    ok = ok && std::isfinite(pose[i]) && std::isfinite(v[i]) && std::abs(pose[i]) <= kEngineLimit &&
         std::abs(v[i] * dt) <= kEngineLimit;
  if (!ok) throw std::invalid_argument("box2d engine: a pose, twist or dt that is not finite or beyond +-1e6");
}
}  // namespace

Pose Box2DSimulator::propagate(const Pose& planner_pose, const Twist& command, const Twist& noise, double dt) {
  ++stats_.calls;
  const Twist u = command + noise;
  require_finite(planner_pose, u, dt);
  const Pose pose = to_metres(planner_pose);
  const Twist v{u[kX] * k_, u[kY] * k_, u[kTheta]};
  if (!moved_) return from_metres(propagate_in_scene(pose, v, dt));
  Twist turned = v;  // the pivot's velocity in the scene's frame
  turned[kX] = fixture_cos_ * v[kX] + fixture_sin_ * v[kY];
  turned[kY] = -fixture_sin_ * v[kX] + fixture_cos_ * v[kY];
  return from_metres(from_scene(propagate_in_scene(to_scene(pose), turned, dt)));
}

Pose Box2DSimulator::propagate_in_scene(const Pose& pose, const Twist& v, double dt) {
  const Pose free{pose[kX] + v[kX] * dt, pose[kY] + v[kY] * dt, pose[kTheta] + v[kTheta] * dt};  // s' = s + (u + w) dt
  if (engine_.def().analytic_free_space && (free_motion_is_clear(pose, v, dt) || contact_motion_is_free(pose, v, dt)))
    return free;
  ++stats_.engine_calls;
  return engine_step(pose, v, dt);
}

std::pair<double, double> Box2DSimulator::centre_of_mass(double x, double y, double angle) const {
  const double c = std::cos(angle), s = std::sin(angle);
  const double lx = engine_.local_com_x(), ly = engine_.local_com_y();
  return {x + c * lx - s * ly, y + s * lx + c * ly};
}

int Box2DSimulator::substeps(const Twist& v, double dt) const {
  const int min_steps = static_cast<int>(std::ceil(scene_.physics.substeps * dt / scene_.physics.dt - 1e-9));
  return std::max({1, min_steps, static_cast<int>(std::ceil(sweep_in_metres(v, dt) / kMaxSubstepMotion))});
}

// Box2D's position solver evaluates the separation of a manifold point (built at the start of a
// substep) at the substep's end transforms (b2PositionSolverManifold, without the radii).
static double end_separation(const b2Manifold& m, int q, const b2Transform& xfA, const b2Transform& xfB) {
  if (m.type == b2Manifold::e_faceA) {
    const b2Vec2 normal = b2Mul(xfA.q, m.localNormal);
    const b2Vec2 plane = b2Mul(xfA, m.localPoint);
    return b2Dot(b2Mul(xfB, m.points[q].localPoint) - plane, normal) - 2.0 * b2_polygonRadius;
  }
  const b2Vec2 normal = b2Mul(xfB.q, m.localNormal);
  const b2Vec2 plane = b2Mul(xfB, m.localPoint);
  return b2Dot(b2Mul(xfA, m.points[q].localPoint) - plane, normal) - 2.0 * b2_polygonRadius;
}

// In contact (skins overlapping), a step is still exactly free motion when Box2D would change
// nothing in any of its substeps. Velocity: at the start of each substep every manifold point
// separates or slides (normal relative velocity >= 0), so the normal impulse clamps to zero and
// with it the friction bound. Position: at the substep's end no point is deeper than linearSlop, so
// Baumgarte's correction is zero. Free motion makes the substep poses known in closed form, so the
// manifolds are the ones Box2D would build; both fixture orders are checked because the reference
// face, and so the points, may depend on it. Only obstacles the motion can reach are examined; the
// first violation ends the check (tests/engines/box2d_simulator.cpp compares with the engine).
bool Box2DSimulator::contact_motion_is_free(const Pose& pose, const Twist& v, double dt) {
  // The pose's separations were remembered with its clearance (free_motion_is_clear ran first).
  const double reach = sweep_in_metres(v, dt) + 2.0 * b2_polygonRadius + kAnalyticMargin;
  near_.clear();
  const std::size_t obstacles = engine_.obstacle_shapes().size();
  for (std::size_t j = 0; j < obstacles; ++j)
    for (std::size_t i = 0; i < engine_.body_shapes().size(); ++i)
      if (memo_separation_[i * obstacles + j] < reach) near_.push_back({i, j});
  const int n = substeps(v, dt);
  const double h = dt / n;
  b2Transform world;
  world.SetIdentity();
  const float radius = b2_polygonRadius;
  const auto transform = [&](double t) {
    return b2Transform(b2Vec2(static_cast<float>(pose[kX] + v[kX] * t), static_cast<float>(pose[kY] + v[kY] * t)),
                       b2Rot(static_cast<float>(pose[kTheta] + v[kTheta] * t)));
  };
  for (int k = 0; k < n; ++k) {
    const double t = k * h, a = pose[kTheta] + v[kTheta] * t;
    const double px = pose[kX] + v[kX] * t, py = pose[kY] + v[kY] * t;
    const b2Transform xf = transform(t), xf_end = transform(t + h);
    // The centre of mass and its velocity over this substep, as engine_step sets them.
    const auto [cx, cy] = centre_of_mass(px, py, a);
    const auto [ex, ey] = centre_of_mass(px + v[kX] * h, py + v[kY] * h, a + v[kTheta] * h);
    const double vx = (ex - cx) / h, vy = (ey - cy) / h;
    for (const auto& [i, j] : near_) {
      for (int order = 0; order < 2; ++order) {
        const bool body_first = order == 0;
        b2Manifold m;
        if (body_first) b2CollidePolygons(&m, &engine_.body_shapes()[i], xf, &engine_.obstacle_shapes()[j], world);
        else b2CollidePolygons(&m, &engine_.obstacle_shapes()[j], world, &engine_.body_shapes()[i], xf);
        if (m.pointCount == 0) continue;
        b2WorldManifold wm;
        if (body_first) wm.Initialize(&m, xf, radius, world, radius);
        else wm.Initialize(&m, world, radius, xf, radius);
        for (int q = 0; q < m.pointCount; ++q) {
          const double rx = wm.points[q].x - cx, ry = wm.points[q].y - cy;
          const double bx = vx - v[kTheta] * ry, by = vy + v[kTheta] * rx;  // body velocity at the point
          // Normal from A to B; B's velocity relative to A along it must not be negative.
          const double vn = (body_first ? -1.0 : 1.0) * (bx * wm.normal.x + by * wm.normal.y);
          if (vn < 0.0) return false;
          const double end = body_first ? end_separation(m, q, xf_end, world) : end_separation(m, q, world, xf_end);
          if (end < -b2_linearSlop) return false;
        }
      }
    }
  }
  return true;
}

// Conservative advancement along the free motion: every body point moves at most L = sweep(v, dt)
// in the step, uniformly in time, so the clearance changes at most L / K between K + 1 equally
// spaced poses. If c_k + c_(k+1) > L / K on every interval, no point can reach an obstacle's skin
// in between, the engine would see no contact, and the analytic step is exact.
bool Box2DSimulator::free_motion_is_clear(const Pose& pose, const Twist& v, double dt) {
  if (std::memcmp(&pose, &memo_pose_, sizeof(Pose)) != 0) {
    memo_pose_ = pose;
    memo_clearance_ = signed_distance(pose, &memo_separation_) - 2.0 * b2_polygonRadius;
  }
  const double L = sweep_in_metres(v, dt);
  if (memo_clearance_ > L + kAnalyticMargin) return true;
  if (memo_clearance_ <= 0.0) return false;
  constexpr int kIntervals = 4;
  double previous = memo_clearance_;
  for (int k = 1; k <= kIntervals; ++k) {
    const double t = dt * k / kIntervals;
    const double c =  // in the scene's frame, as everything here
        signed_distance({pose[kX] + v[kX] * t, pose[kY] + v[kY] * t, pose[kTheta] + v[kTheta] * t}, nullptr) -
        2.0 * b2_polygonRadius;
    if (previous + c <= L / kIntervals + kAnalyticMargin) return false;
    previous = c;
  }
  return true;
}

CoerceResult Box2DSimulator::coerce(const Pose& planner_pose, int max_iterations) {
  require_finite(planner_pose, Twist{}, scene_.physics.dt);
  const Pose pose = to_metres(planner_pose);
  CoerceResult r = coerce_in_scene(moved_ ? to_scene(pose) : pose, max_iterations);
  r.pose = from_metres(moved_ ? from_scene(r.pose) : r.pose);
  return r;
}

CoerceResult Box2DSimulator::coerce_in_scene(const Pose& pose, int max_iterations) {
  CoerceResult r{pose, is_valid_in_scene(pose), 0};
  while (!r.ok && r.iterations < max_iterations) {
    ++stats_.calls;
    ++stats_.engine_calls;
    r.pose = engine_step(r.pose, Twist{}, scene_.physics.dt);
    ++r.iterations;
    r.ok = is_valid_in_scene(r.pose);
  }
  return r;
}

// A fresh world per call: Box2D's broad-phase tree and contact list carry history (proxy ids,
// tree rotations, cached impulses), and results must depend on the arguments only.
Pose Box2DSimulator::engine_step(const Pose& pose, const Twist& v, double dt) {
  b2World world(b2Vec2(0.0f, 0.0f));
  world.SetAllowSleeping(false);
  world.SetContinuousPhysics(false);  // substeps are short enough (kMaxSubstepMotion): no tunnelling
  const float friction = friction_;

  b2BodyDef ground_def;
  b2Body* ground = world.CreateBody(&ground_def);
  for (const auto& shape : engine_.obstacle_shapes()) {
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.friction = friction;
    ground->CreateFixture(&fd);
  }
  b2BodyDef body_def;
  body_def.type = b2_dynamicBody;
  body_def.position.Set(static_cast<float>(pose[kX]), static_cast<float>(pose[kY]));
  body_def.angle = static_cast<float>(pose[kTheta]);
  b2Body* body = world.CreateBody(&body_def);
  for (const auto& shape : engine_.body_shapes()) {
    b2FixtureDef fd;
    fd.shape = &shape;
    fd.density = 1.0f;
    fd.friction = friction;
    body->CreateFixture(&fd);
  }

  const int n = substeps(v, dt);
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    // Velocity of the centre of mass that carries the pivot exactly along the commanded twist over
    // this substep (the chord, not the tangent, so free motion matches s + v dt).
    const b2Vec2 p = body->GetPosition();
    const double a = body->GetAngle() + v[kTheta] * h;
    const auto [tx, ty] = centre_of_mass(p.x + v[kX] * h, p.y + v[kY] * h, a);
    const b2Vec2 c = body->GetWorldCenter();
    body->SetLinearVelocity(b2Vec2(static_cast<float>((tx - c.x) / h), static_cast<float>((ty - c.y) / h)));
    body->SetAngularVelocity(static_cast<float>(v[kTheta]));
    world.Step(static_cast<float>(h), engine_.def().velocity_iterations, engine_.def().position_iterations);
  }
  const b2Vec2 p = body->GetPosition();
  return {p.x, p.y, body->GetAngle()};
}

}  // namespace cmdp

#include "cmdp/engine/world.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "cmdp/engine/simulator.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/error.hpp"

namespace cmdp {

void Simulator::set_world(const World& world) {
  if (!world.nominal()) throw std::invalid_argument("this engine cannot simulate a world other than its scene's");
}

const std::vector<std::string>& world_spread_keys() {
  static const std::vector<std::string> keys = {"shift_x", "shift_y", "rotate", "friction", "sigma"};
  return keys;
}

const std::string& world_spread_key_list() {
  static const std::string list = [] {
    std::string s;
    for (const std::string& k : world_spread_keys()) s += (s.empty() ? "" : ", ") + k;
    return s;
  }();
  return list;
}

std::optional<Interval>& spread_range(WorldSpread& spread, const std::string& key) {
  if (key == "shift_x") return spread.shift_x;
  if (key == "shift_y") return spread.shift_y;
  if (key == "rotate") return spread.rotate;
  if (key == "friction") return spread.friction;
  if (key == "sigma") return spread.sigma;
  throw std::invalid_argument("unknown world spread key '" + key + "'");
}

const std::optional<Interval>& spread_range(const WorldSpread& spread, const std::string& key) {
  return spread_range(const_cast<WorldSpread&>(spread), key);  // the same lookup; nothing is written
}

std::optional<std::string> world_range_problem(const std::string& key, const Interval& r) {
  double lo = -1000.0, hi = 1000.0;
  if (key == "rotate") lo = -M_PI, hi = M_PI;
  if (key == "friction") lo = 0.0, hi = 100.0;
  if (key == "sigma") lo = 0.0, hi = 100.0;
  char b[160];
  if (!(std::isfinite(r.lo) && std::isfinite(r.hi) && r.lo < r.hi)) {
    std::snprintf(b, sizeof b, "needs finite bounds lo < hi, got [%g, %g]", r.lo, r.hi);
    return std::string(b);
  }
  if (r.lo < lo || r.hi > hi || (key == "sigma" && r.lo <= 0.0)) {
    std::snprintf(b, sizeof b, "must lie within %s%g, %g], got [%g, %g]", key == "sigma" ? "(" : "[", lo, hi, r.lo,
                  r.hi);
    return std::string(b);
  }
  return std::nullopt;
}

std::vector<std::pair<std::string, Interval>> WorldSpread::ranges() const {
  std::vector<std::pair<std::string, Interval>> out;
  for (const std::string& key : world_spread_keys())
    if (const auto& r = spread_range(*this, key)) out.emplace_back(key, *r);
  return out;
}

std::string WorldSpread::text() const {
  std::string out;
  for (const auto& [key, r] : ranges()) {
    char b[96];
    std::snprintf(b, sizeof b, "%s%s=%.17g,%.17g", out.empty() ? "" : ";", key.c_str(), r.lo, r.hi);
    out += b;
  }
  return out;
}

World fixture_world(const Scene& scene, double dx, double dy, double angle) {
  World w;
  const Pose about = scene.goals.empty() ? Pose{} : scene.goals.front().center();
  w.fixture = scene.space->fixture_pose(about, dx, dy, angle);
  return w;
}

std::string fixture_turn_refusal(const StateSpace& space) {
  std::string name = space.name();
  for (char& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return name + " fixtures can be shifted (shift_x, shift_y), not turned (rotate)";
}

World draw_world(const Scene& scene, const WorldSpread& spread, CounterRng& rng) {
  World w;
  if (spread.empty()) return w;
  const auto draw = [&](const std::optional<Interval>& r) { return r ? rng.uniform(r->lo, r->hi) : 0.0; };
  const double dx = draw(spread.shift_x), dy = draw(spread.shift_y), angle = draw(spread.rotate);
  if (spread.rotate && !scene.space->fixture_motions().turn)
    throw std::invalid_argument("draw_world: " + fixture_turn_refusal(*scene.space));
  if (spread.shift_x || spread.shift_y || spread.rotate) w = fixture_world(scene, dx, dy, angle);
  if (spread.friction) w.friction = draw(spread.friction);
  if (spread.sigma) {
    double sigma = 0.0;  // the model's sigma: its largest component
    for (double v : scene.noise.sigma) sigma = std::max(sigma, v);
    w.noise_scale = draw(spread.sigma) / sigma;
  }
  return w;
}

Pose to_fixture_frame(const Scene& scene, const World& world, const Pose& pose) {
  return world.fixture ? scene.space->to_fixture_frame(*world.fixture, pose) : pose;
}

Twist from_fixture_frame(const Scene& scene, const World& world, const Twist& command) {
  return world.fixture ? scene.space->from_fixture_frame(*world.fixture, command) : command;
}

const std::vector<std::string>& localization_keys() {
  static const std::vector<std::string> keys = {"shift_x", "shift_y", "rotate", "step"};
  return keys;
}

std::string Localization::text() const {
  std::string out = fixture.text();
  if (step > 0.0) {
    char b[48];
    std::snprintf(b, sizeof b, "%sstep=%.17g", out.empty() ? "" : ";", step);
    out += b;
  }
  return out;
}

double Localization::grid_step() const {
  if (step > 0.0) return step;
  double widest = 0.0;
  for (const auto& [key, r] : fixture.ranges()) widest = std::max(widest, r.hi - r.lo);
  return widest / 20.0;
}

std::vector<FixtureCandidate> localization_grid(const Scene& scene, const Localization& loc, const std::string& source) {
  std::vector<FixtureCandidate> out;
  if (loc.empty()) return out;
  if (loc.fixture.friction || loc.fixture.sigma)
    throw InputError(source, 0, "localization finds the fixture (shift_x, shift_y, rotate), not friction or sigma");
  check_spread(scene, loc.fixture, source);
  const double step = loc.grid_step();
  // Each axis: its values from lo to hi in n equal spaces no wider than the step; a missing one: 0.
  const auto spaces = [&](const std::optional<Interval>& r) { return r ? std::ceil((r->hi - r->lo) / step - 1e-9) : 0.0; };
  const double nx = spaces(loc.fixture.shift_x), ny = spaces(loc.fixture.shift_y), na = spaces(loc.fixture.rotate);
  const double total = (nx + 1) * (ny + 1) * (na + 1);
  if (!(total <= double(kMaxFixtureCandidates))) {
    char b[200];
    std::snprintf(b, sizeof b, "the localization grid would hold %.0f candidate fixtures (at most %zu): give a larger step",
                  total, kMaxFixtureCandidates);
    throw InputError(source, 0, b);
  }
  const auto axis = [](const std::optional<Interval>& r, double n) {
    std::vector<double> v;
    if (!r) return std::vector<double>{0.0};
    for (int i = 0; i <= int(n); ++i) v.push_back(n > 0 ? r->lo + (r->hi - r->lo) * i / n : r->lo);
    return v;
  };
  const auto xs = axis(loc.fixture.shift_x, nx), ys = axis(loc.fixture.shift_y, ny), as = axis(loc.fixture.rotate, na);
  for (double dx : xs)
    for (double dy : ys)
      for (double a : as) out.push_back({dx, dy, a, fixture_world(scene, dx, dy, a)});
  return out;
}

void check_spread(const Scene& scene, const WorldSpread& spread, const std::string& source) {
  if (spread.rotate && !scene.space->fixture_motions().turn) throw InputError(source, 0, fixture_turn_refusal(*scene.space));
}

World draw_world_at(const Scene& scene, const WorldSpread& spread, Simulator& sim, const Pose& pose, CounterRng& rng) {
  if (spread.empty()) return {};
  for (int k = 0; k < kWorldDraws; ++k) {
    const World w = draw_world(scene, spread, rng);
    WorldScope in(sim, w);
    if (sim.is_valid(pose)) return w;
  }
  return {};
}

WorldScope::WorldScope(Simulator& sim, const World& world) : sim_(sim), set_(!world.nominal()) {
  if (set_) sim_.set_world(world);
}

WorldScope::~WorldScope() {
  if (set_) sim_.set_world(World{});
}

}  // namespace cmdp

#pragma once
// Robust planning's worlds (issue 19): the world a Monte Carlo outcome is simulated in, drawn from
// the spread a scene declares (`robust:`) or the command line gives. The state stays the body's
// pose as the planner believes it; what changes is where the fixture really is, its friction and
// the noise's size. Each outcome (one transition sample, one option flight, one refinement rollout)
// draws its world once, from its own counter, and keeps it throughout.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cmdp/pose.hpp"
#include "cmdp/rng.hpp"
#include "cmdp/space/region.hpp"

namespace cmdp {

struct Scene;
class GeometryChecker;
class Simulator;

struct World {
  // The fixture (every obstacle) placed by this rigid motion of the scene's frame, as a pose of the
  // space (SE2: a scene point q is really at R(theta) q + (x, y)). None: where the scene says.
  std::optional<Pose> fixture;
  double friction = -1.0;    // Coulomb coefficient; negative: the scene's
  double noise_scale = 1.0;  // every noise draw times this

  bool nominal() const { return !fixture && friction < 0.0 && noise_scale == 1.0; }
};

// Uniform ranges, each optional: the fixture's shift in x and y, its rotation (radians) about the
// first goal region's centre, the friction coefficient, and the noise's sigma (the model's largest
// per-component sigma, every component scaled alike).
struct WorldSpread {
  std::optional<Interval> shift_x, shift_y, rotate, friction, sigma;

  bool empty() const { return !shift_x && !shift_y && !rotate && !friction && !sigma; }
  // (key, range) for what is set, in the order above.
  std::vector<std::pair<std::string, Interval>> ranges() const;
  // "KEY=LO,HI;KEY=LO,HI" with every digit, what parse_world_spread reads split at ';'.
  std::string text() const;
};

// The keys a spread has, in order, and as text for messages ("shift_x, shift_y, ...").
const std::vector<std::string>& world_spread_keys();
const std::string& world_spread_key_list();
// The range of `key` (one of world_spread_keys()).
std::optional<Interval>& spread_range(WorldSpread& spread, const std::string& key);
const std::optional<Interval>& spread_range(const WorldSpread& spread, const std::string& key);
// What is wrong with `range` for `key` (the scene loader's and the command line's rule), if anything:
// lo < hi, shifts within +-1000, rotation within +-pi, friction from 0 to 100, sigma above 0 to 100.
std::optional<std::string> world_range_problem(const std::string& key, const Interval& range);

class StateSpace;
// What is said where a spread or grid turns the fixture of a space that cannot turn it (SE3: a turn
// about the vertical would have to turn the goal's orientation box, which in rotation-vector
// coordinates is no box): "SE3 fixtures can be shifted (shift_x, shift_y), not turned (rotate)".
std::string fixture_turn_refusal(const StateSpace& space);
// InputError(source, 0, ...) if `scene` cannot be planned over `spread` (a turn its space cannot make).
void check_spread(const Scene& scene, const WorldSpread& spread, const std::string& source);

// One world drawn from the spread (a uniform draw per range set, in the order above).
World draw_world(const Scene& scene, const WorldSpread& spread, CounterRng& rng);
// A world the outcome starting at `pose` can be in: drawn until `pose` is valid in it (the state
// rules those out), at most kWorldDraws times; then the scene's own. Nominal if the spread is empty.
constexpr int kWorldDraws = 64;
World draw_world_at(const Scene& scene, const WorldSpread& spread, Simulator& sim, const Pose& pose, CounterRng& rng);

// The fixture placed by a shift (dx, dy) and a turn `angle` about the first goal's centre (SE2; SE3:
// the shift only), as draw_world places it.
World fixture_world(const Scene& scene, double dx, double dy, double angle);
// A pose measured in the world expressed in the scene's frame when the fixture is where `world` puts
// it (the pose the plan, which believes the scene, should act on), and a command in the scene's
// frame as the world's (the inverse's twist part: SE2 turns its linear part).
Pose to_fixture_frame(const Scene& scene, const World& world, const Pose& pose);
Twist from_fixture_frame(const Scene& scene, const World& world, const Twist& command);

// Where the fixture may be, to be found by touch while the plan runs (issue 19, the localizing
// executor, policy/localizing_executor.hpp): candidate fixtures on a grid over the ranges (shift_x,
// shift_y, and for SE2 rotate), `step` apart (shift units; radians for rotate), 0: the widest
// range / 20, i.e. 21 candidates along it.
struct Localization {
  WorldSpread fixture;  // shift_x, shift_y, rotate only
  double step = 0.0;

  bool empty() const { return fixture.empty(); }
  // The grid's spacing: step, or the widest range / 20 without one.
  double grid_step() const;
  // "KEY=LO,HI;...;step=S" with every digit (step only if given), what parse_localization reads split at ';'.
  std::string text() const;
};
// The keys a localization block has: shift_x, shift_y, rotate, step.
const std::vector<std::string>& localization_keys();
// A bound on the grid, so that a step meant for another range cannot stall every executed step.
constexpr std::size_t kMaxFixtureCandidates = 1000;
struct FixtureCandidate {
  double dx = 0.0, dy = 0.0, angle = 0.0;  // the offset from the scene's fixture
  World world;                             // fixture_world of it
};
// The grid, row-major in (shift_x, shift_y, rotate), each axis from lo to hi inclusive in equal
// spaces no wider than the step. InputError(source, 0, ...) if it would exceed kMaxFixtureCandidates
// or the scene cannot move its fixture that way (SE3: rotate).
std::vector<FixtureCandidate> localization_grid(const Scene& scene, const Localization& localization,
                                                const std::string& source);

// Runs a simulator in a world for the scope's lifetime (outcomes are sequential per simulator).
class WorldScope {
 public:
  WorldScope(Simulator& sim, const World& world);
  ~WorldScope();
  WorldScope(const WorldScope&) = delete;
  WorldScope& operator=(const WorldScope&) = delete;

 private:
  Simulator& sim_;
  bool set_;
};

}  // namespace cmdp

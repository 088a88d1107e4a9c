#pragma once
// Executes a composite MDP (paper III-E): from free space, search the best feedback target (the
// highest gamma^tau-discounted value among the states reachable from the pose, Alg. 2), fly the
// feedback law to it, then take the policy action of the nearest state; a policy option flies to
// its target the same way. Whenever noise drops the pose back into free space, search again.
#include <cstdint>
#include <memory>
#include <vector>

#include "cmdp/mdp/feedback_option.hpp"
#include "cmdp/mdp/mdp.hpp"
#include "cmdp/mdp/reachable.hpp"
#include "cmdp/mdp/value_iteration.hpp"
#include "cmdp/nn/kdtree.hpp"
#include "cmdp/policy/controller.hpp"
#include "cmdp/scene.hpp"
#include "cmdp/engine/simulator.hpp"

namespace cmdp {

struct ExecutorOptions {
  FlightRule flight;          // when a flight ends; free space = clearance above flight.contact_depth
  ReachableOptions search;    // targets considered by a search
  bool free_flights_only = true;  // a search takes the best target whose straight flight stays in free space
};

class CompositeExecutor final : public Controller {
 public:
  // The executor knows the scene's geometry (as a robot's controller would) to tell free space:
  // `geometry` answers clearance queries (no simulation).
  CompositeExecutor(const Scene& scene, std::unique_ptr<GeometryChecker> geometry, const Mdp& mdp,
                    const Solution& solution, const KdTree& tree, const ExecutorOptions& options)
      : scene_(scene), mdp_(mdp), solution_(solution), tree_(tree), options_(options), geometry_(std::move(geometry)),
        body_radius_(scene.body_radius()) {}
  void reset() override;
  Twist act(const Pose& pose) override;
  std::uint64_t searches() const override { return searches_; }

  // The best feedback target from a free-space pose: argmax over reachable t of
  // gamma^(|pose - t| / dt) (R(t) + V(t)) among the targets the noise-free feedback law reaches
  // without touching an obstacle first (options.free_flights_only). Returns the state index.
  std::uint32_t search(const Pose& pose) const;
  // The straight flight from `from` stays in free space until it is close to `to`.
  bool flight_is_free(const Pose& from, const Pose& to) const;
  // From now on append the row of every policy decision (not of the steps of a flight) to `rows`
  // (nullptr: stop); kept across reset(), for a caller that reads it per rollout.
  void log_decisions(std::vector<std::int64_t>* rows) { log_ = rows; }

 private:
  void fly(std::uint32_t target, const Pose& origin);
  std::int64_t best_primitive_row(std::uint32_t state, std::int64_t excluded = -1) const;
  // The row of an earlier decision that taking `row` at state s would repeat in a loop, or -1.
  std::int64_t looping_row(const Pose& pose, std::uint32_t s, std::int64_t row) const;
  bool jammed(const Pose& pose, std::uint32_t s, std::int64_t row) const;
  static constexpr double kStuck = 1e-3;  // a flight step shorter than this did not move

  const Scene& scene_;
  const Mdp& mdp_;
  const Solution& solution_;
  const KdTree& tree_;
  ExecutorOptions options_;
  std::unique_ptr<GeometryChecker> geometry_;
  double body_radius_;
  bool flying_ = false;
  std::uint32_t target_ = 0;
  Pose origin_, last_pose_;
  struct Decision {
    Pose pose;
    std::int64_t row;
    std::uint32_t state;
  };
  static constexpr std::size_t kHistory = 8;
  static constexpr std::size_t kJam = 3;
  std::vector<Decision> history_;  // the last kHistory policy decisions (loop detection)
  int flight_steps_ = 0;
  std::uint64_t searches_ = 0;
  std::vector<std::int64_t>* log_ = nullptr;
};

}  // namespace cmdp

#pragma once
// One simulator per worker thread (Box2D worlds are never shared), and their summed counters.
#include <memory>
#include <vector>

#include "cmdp/sim/box2d_simulator.hpp"

namespace cmdp {

class SimPool {
 public:
  SimPool(const Scene& scene, const SimOptions& options, int workers) {
    for (int i = 0; i < workers; ++i) sims_.push_back(std::make_unique<Box2DSimulator>(scene, options));
  }
  Box2DSimulator& operator[](int worker) { return *sims_[worker]; }
  int size() const { return static_cast<int>(sims_.size()); }
  SimStats total() const {
    SimStats t;
    for (const auto& s : sims_) {
      t.calls += s->stats().calls;
      t.engine_calls += s->stats().engine_calls;
    }
    return t;
  }

 private:
  std::vector<std::unique_ptr<Box2DSimulator>> sims_;
};

}  // namespace cmdp

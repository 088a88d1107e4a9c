#pragma once
// One simulator per worker thread (engines' mutable state is never shared), and their summed counters.
#include <memory>
#include <vector>

#include "cmdp/engine/simulator.hpp"

namespace cmdp {

class SimPool {
 public:
  SimPool(const Engine& engine, int workers) {
    for (int i = 0; i < workers; ++i) sims_.push_back(engine.make_simulator());
  }
  Simulator& operator[](int worker) { return *sims_[worker]; }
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
  std::vector<std::unique_ptr<Simulator>> sims_;
};

}  // namespace cmdp

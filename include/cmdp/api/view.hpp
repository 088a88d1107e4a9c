#pragma once
// `cmdp view`: one self-contained HTML page (docs/viewer.md) showing plans in 3D in a browser --
// the fixture and body, the states coloured by value, the regions, the feedback options, and
// evaluation rollouts to scrub through -- with three.js bundled in at build time, so the page
// opens from disk offline. Several plans go side by side under one camera; their rollouts are the
// same seeded trials.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cmdp/artifact.hpp"

namespace cmdp {

// False when this cmdp was built without the viewer's script (three.js from npm at build time).
bool viewer_built();

struct ViewRequest {
  std::vector<std::string> files;  // the plans' names in labels and messages, one per plan
  int trials = 20;                 // evaluation trials rolled out per plan (0: none)
  std::optional<std::uint64_t> seed;  // none: each plan's own
  int threads = 0;                    // 0: all cores
  bool progress = false;
  std::vector<std::string> perturb;   // KEY=VALUE: the rollouts run in a changed world
  std::string engine;                 // the rollouts' engine by registry name; empty: the plan's
  std::string shown = "all";          // which rollouts the page keeps: all | failures | successes
  std::size_t max_options = 20000;    // feedback options drawn at most (evenly strided)
};

struct ViewSummary {
  struct PlanPart {
    std::size_t states = 0, options = 0, rollouts = 0;
    int trials = 0, successes = 0;
  };
  std::vector<PlanPart> plans;
  std::uintmax_t bytes = 0;  // the page's size
};

// Writes the page for `plans` (complete plan files, as read) to `output`, atomically. InputError for
// a bad request or a page that cannot be written, naming what.
ViewSummary write_view(const std::string& output, const std::vector<const PlanArtifact*>& plans,
                       const ViewRequest& request);

}  // namespace cmdp

#pragma once
// The paper's Fig. 6/7: sampled states projected on x-y, coloured by value (viridis, with a colour
// bar), over the scene's obstacles, goal and start regions, with one executed path and the body
// drawn along it. PNG or SVG by the file's extension; drawn with Cairo.
#include <string>
#include <vector>

#include "cmdp/mdp/mdp.hpp"
#include "cmdp/mdp/value_iteration.hpp"
#include "cmdp/scene.hpp"

namespace cmdp {

struct PlotOptions {
  int width = 900;
  int height = 700;
  std::string title;
};

// Throws InputError if the file cannot be written or has another extension than .png or .svg.
void plot_value(const std::string& file, const Scene& scene, const Mdp& mdp, const Solution& solution,
                const std::vector<Pose>& path, const PlotOptions& options);

// Viridis colour map, t in [0, 1] -> r, g, b in [0, 1].
void viridis(double t, double& r, double& g, double& b);

}  // namespace cmdp

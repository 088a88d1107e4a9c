#pragma once
// The commands on scenes: list the built-in ones, simulate a pose under a command.
#include <string>

namespace cmdp_app {

int cmd_scenes();

struct SimulateArgs {
  std::string scene, pose, command;
  int steps = 10;
  unsigned long long seed = 0;
  double sigma = 0.0;
  bool has_sigma = false;
  std::string engine;  // registry name; empty: the scene's
  bool json = false, engine_only = false;
};
int cmd_simulate(const SimulateArgs& args);

}  // namespace cmdp_app

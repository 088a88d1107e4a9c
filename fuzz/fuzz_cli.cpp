// libFuzzer target: arguments (the input split at NUL bytes) -> a resolved command or a usage
// error (CLI11's, or an InputError), never a crash. Nothing is executed, but --perturb items are
// parsed and applied to a built-in scene, as run and evaluate do first, --robust items parsed, and
// --localize items made into a built-in scene's candidate grid.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "cli.hpp"
#include "run_method.hpp"
#include "cmdp/error.hpp"
#include "cmdp/eval/perturbation.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args;
  std::string current;
  for (std::size_t i = 0; i < size && args.size() < 64; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(data[i]));
    }
  }
  if (!current.empty()) args.push_back(current);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  cmdp_app::Cli cli;
  try {
    cli.app.parse(reversed);
    cli.resolve();
    if (!cli.perturbation().empty())
      (void)cmdp::perturbed(cmdp::load_scene("peg_in_hole"), cmdp::parse_perturbation(cli.perturbation()));
    if (!cli.robust_items().empty()) (void)cmdp::parse_world_spread(cli.robust_items());
    if (!cli.localize_items().empty()) {  // as run, plan and evaluate apply them
      cmdp::Scene scene = cmdp::load_scene("peg_in_hole");
      cmdp_app::set_localization(scene, cli.localize_items());
    }
  } catch (const CLI::Error&) {
  } catch (const cmdp::InputError&) {
  }
  return 0;
}

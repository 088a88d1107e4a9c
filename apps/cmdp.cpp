// cmdp: the command-line tool. Wiring only: the commands and their flags are in cli.cpp, each
// command's work in plan_commands, plot_commands, scene_commands, run_method and experiments/.
#include <iostream>

#include "cli.hpp"
#include "cmdp/error.hpp"

int main(int argc, char** argv) {
  cmdp_app::Cli cli;
  try {
    cli.app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return cli.app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return cli.app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return cli.app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "cmdp: error: " << e.what() << "\n(run 'cmdp --help' for usage)\n";
    return 2;
  }
  try {
    cli.resolve();
    return cli.execute();
  } catch (const cmdp::InputError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cmdp: internal error: " << e.what() << "\n";
    return 1;
  }
}

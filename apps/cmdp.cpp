// cmdp: the command-line tool. Wiring only: the commands and their flags are in cli.cpp, each
// command's work in plan_commands, plot_commands, scene_commands, run_method and experiments/.
// Under an MPI launcher every rank runs the same command; cmdp plan shares its transition builds
// among them (cmdp/cluster/mpi_cluster.hpp, docs/cluster.md) and only rank 0 writes and prints.
#include <cstdio>
#include <iostream>

#include "cli.hpp"
#include "cmdp/error.hpp"
#ifdef CMDP_WITH_MPI
#include "cmdp/cluster/mpi_cluster.hpp"
#endif

namespace {

int run(int argc, char** argv, int rank, int ranks) {
  const bool root = rank == 0;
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
    if (root) std::cerr << "cmdp: error: " << e.what() << "\n(run 'cmdp --help' for usage)\n";
    return 2;
  }
  try {
    if (ranks > 1 && !cli.app.got_subcommand("plan"))
      throw cmdp::InputError("cmdp", 0,
                             "under mpirun with " + std::to_string(ranks) +
                                 " ranks only 'cmdp plan' runs (it spreads its transition build over them); "
                                 "run the other commands as one process");
    cli.resolve();
    return cli.execute();
  } catch (const cmdp::InputError& e) {
    if (root) std::cerr << e.what() << "\n";  // every rank meets the same input, and fails alike
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cmdp" << (root ? "" : " (rank " + std::to_string(rank) + ")") << ": internal error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int main(int argc, char** argv) {
#ifdef CMDP_WITH_MPI
  std::unique_ptr<cmdp::MpiCluster> cluster;
  try {
    cluster = cmdp::MpiCluster::join(&argc, &argv);
  } catch (const std::exception& e) {
    std::cerr << "cmdp: " << e.what() << "\n";
    return 1;
  }
  if (!cluster) return run(argc, argv, 0, 1);
  cmdp_app::set_cluster(cluster.get(), cluster->local_size());
  if (cluster->rank() != 0 && !std::freopen("/dev/null", "w", stdout)) return cluster->finish(1);
  return cluster->finish(run(argc, argv, cluster->rank(), cluster->size()));
#else
  return run(argc, argv, 0, 1);
#endif
}

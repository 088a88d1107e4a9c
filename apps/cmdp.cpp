// cmdp: the command-line tool. Wiring only: the commands and their flags are in cli.cpp (which
// parses and runs them: run_command_line), each command's work in plan_commands, plot_commands,
// scene_commands, run_method and experiments/.
// Under an MPI launcher every rank runs the same command; cmdp plan shares its transition builds
// among them (cmdp/cluster/mpi_cluster.hpp, docs/cluster.md) and only rank 0 writes and prints.
#include <cstdio>
#include <iostream>
#include <memory>

#include "command_line.hpp"
#ifdef CMDP_WITH_MPI
#include "cmdp/cluster/mpi_cluster.hpp"
#include "plan_commands.hpp"
#endif

int main(int argc, char** argv) {
#ifdef CMDP_WITH_MPI
  std::unique_ptr<cmdp::MpiCluster> cluster;
  try {
    cluster = cmdp::MpiCluster::join(&argc, &argv);
  } catch (const std::exception& e) {
    std::cerr << "cmdp: " << e.what() << "\n";
    return 1;
  }
  if (!cluster) return cmdp_app::run_command_line(argc, argv, 0, 1);
  cmdp_app::set_cluster(cluster.get(), cluster->local_size());
  if (cluster->rank() != 0 && !std::freopen("/dev/null", "w", stdout)) return cluster->finish(1);
  return cluster->finish(cmdp_app::run_command_line(argc, argv, cluster->rank(), cluster->size()));
#else
  return cmdp_app::run_command_line(argc, argv, 0, 1);
#endif
}

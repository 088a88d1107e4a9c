#pragma once
// The command line parsed and run (cli.cpp): what main() calls on each rank, without CLI11's
// header (rank 0 prints; every rank meets the same input). Returns the exit code: 0, 1 for an
// internal error, 2 for bad input.
namespace cmdp_app {

int run_command_line(int argc, char** argv, int rank, int ranks);

}  // namespace cmdp_app

#pragma once
// Dealing one job's items out over MPI (first come, first served from rank 0's ledger): rank 0
// computes with its threads while its main thread answers the other ranks; each worker asks,
// computes and sends back. Private to cmdp_mpi.
#include <cstdint>

#include "cluster/ledger.hpp"

namespace cmdp::cluster {

constexpr std::size_t kWorkerGrain = 8;  // states per piece per thread of the asking rank, at most
constexpr std::size_t kPiecesPerRank = 4;  // and small enough that a build makes this many per rank
constexpr std::size_t kLocalGrain = 2;   // states rank 0's own threads take at a time

// What rank 0 received from the other ranks.
struct Traffic {
  std::uint64_t pieces = 0, bytes = 0;
};

// Rank 0: computes the ledger's items with its threads while its main thread deals pieces to
// the other ranks and takes in their results, until every item is in; then tells every worker
// that none is left. Throws Stopped on a stop request or when a worker stopped.
void lead_deal(int ranks, Ledger& ledger, const Work& work, int threads, Traffic& traffic);
// A worker: asks rank 0 for pieces, computes each and sends its results, until none is left. It
// asks for the next piece before it computes the one it holds, so that the answer comes while it
// works, and sends without waiting for rank 0 to take them.
void follow_deal(const Work& work, int threads);

// State s's rows with simulator `worker`, and what they cost it.
PieceCost fill_one(const StateRowFiller& fill, SimPool& sims, std::size_t s, int worker, StateRows& rows);
// A transition build's states as a Work: state s's rows go into rows[s - first].
Work row_work(std::size_t first, std::size_t S, SimPool& sims, const RowBuildOptions& opt, const StateRowFiller& fill,
              std::vector<StateRows>& rows);

}  // namespace cmdp::cluster

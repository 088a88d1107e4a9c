#pragma once
// The ranks of an MPI job (Open MPI's mpirun, Slurm's srun) as a Cluster: every rank runs the same
// command, and each transition build's states, like each batch of sampling candidates and of
// rollouts, are dealt out to the ranks in pieces from a queue that rank 0 keeps (first come, first
// served); rank 0 computes too, with its worker threads, while its main thread answers the others.
// Rank 0 saves each chunk to its journal as soon as its last piece is in, then sends every result
// to all ranks, which go on with identical data (a state's stored outcomes only to the rank that
// reassigns them).
// MPI stays inside this target (cmdp_mpi): nothing else links it.
#include <memory>

#include "cmdp/cluster.hpp"

namespace cmdp {

class MpiCluster final : public Cluster {
 public:
  // Joins the job if an MPI launcher started this process (its environment says so: Open MPI's
  // OMPI_COMM_WORLD_SIZE, PMIx's PMIX_RANK, PMI's PMI_RANK); otherwise returns null and MPI is never
  // initialised, so a plain `cmdp` run pays nothing for it.
  static std::unique_ptr<MpiCluster> join(int* argc, char*** argv);
  ~MpiCluster() override;
  MpiCluster(const MpiCluster&) = delete;
  MpiCluster& operator=(const MpiCluster&) = delete;

  int rank() const override { return rank_; }
  int size() const override { return size_; }
  // Ranks on this node (Open MPI's OMPI_COMM_WORLD_LOCAL_SIZE; 1 if unknown): threads = 0 shares
  // the node's cores among them.
  int local_size() const { return local_size_; }
  RowBuildResult build_rows(std::size_t num_states, SimPool& sims, const RowBuildOptions& opt,
                            const StateRowFiller& fill) override;
  std::vector<std::vector<double>> share_items(std::size_t n, int threads, const ItemFn& fn) override;
  void share_rows(std::vector<StateRows>& rows, std::size_t n, int threads, const RowsFn& fn) override;
  SimStats sum(const SimStats& mine) override;
  std::string report() const override;
  // Ends this rank with exit code `rc` and returns it: 0 finalises MPI; anything else aborts the
  // job (MPI_Abort), since a rank that failed cannot take part in the collective steps ahead and
  // the others would wait for it.
  int finish(int rc);

 private:
  MpiCluster(int rank, int size, int local_size) : rank_(rank), size_(size), local_size_(local_size) {}
  RowBuildResult lead(std::size_t num_states, SimPool& sims, const RowBuildOptions& opt, const StateRowFiller& fill);
  RowBuildResult follow(std::size_t num_states, SimPool& sims, const RowBuildOptions& opt, const StateRowFiller& fill);
  int rank_, size_, local_size_;
  std::vector<std::vector<double>> deal_items(std::size_t n, int threads, const ItemFn& fn);
  // Fixed shares (state s on rank s % K): a reassignment's cost is even, and its stored outcomes
  // are on that rank (scatter_raw).
  void gather_rows(std::vector<StateRows>& rows, std::size_t n, int threads, const RowsFn& fn);
  // Throws what a stop request seen while waiting for other ranks means here: on rank 0, the
  // BuildInterrupted of the latest build (its saved chunks); elsewhere, after telling rank 0.
  [[noreturn]] void interrupted();
  bool started_ = false;
  std::size_t saved_ = 0, chunks_ = 0, stage_ = 0;
  struct Gathered;  // every rank's bytes
  Gathered gather_all(const std::vector<char>& mine);
  // After a build of rows[0] = state `first`'s: rank 0 sends each rank the stored outcomes of
  // the states it owns (s % K) and keeps only its own.
  void scatter_raw(std::vector<StateRows>& rows, std::size_t first);
  // Rank 0's counts: pieces dealt to the other ranks and the bytes of their rows, the bytes
  // broadcast after builds, builds, the stored outcomes sent to their owners, and the bytes of
  // share_items (in and out) and share_rows.
  std::uint64_t pieces_ = 0, piece_bytes_ = 0, broadcast_bytes_ = 0, builds_ = 0, raw_bytes_ = 0, gathered_bytes_ = 0;
  bool finished_ = false;
};

}  // namespace cmdp

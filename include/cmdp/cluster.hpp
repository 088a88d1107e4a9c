#pragma once
// The processes of one job (cluster/mpi_cluster.hpp: MPI's ranks). Each runs the same plan with the
// same arguments, so each reaches the same shared steps in the same order: the transition builds
// (build_rows with RowBuildOptions::cluster), the candidates of sampling and the policy rollouts of
// refinement (share_items), the reassignment of stored outcomes after refinement (share_rows).
// In both every process returns with what one process would compute; the work is split among
// them. Rank 0 owns the journal, the progress bars and the output.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "cmdp/mdp/row_builder.hpp"

namespace cmdp {

// Item i's result: numbers (counts stay exact below 2^53).
using ItemFn = std::function<void(std::size_t item, int worker, std::vector<double>& out)>;
// Rewrites rows[i] (from what it holds).
using RowsFn = std::function<void(std::size_t i, int worker, StateRows& rows)>;

class Cluster {
 public:
  virtual ~Cluster() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // build_rows with opt.cluster set and size() > 1 comes here.
  virtual RowBuildResult build_rows(std::size_t num_states, SimPool& sims, const RowBuildOptions& opt,
                                    const StateRowFiller& fill) = 0;
  // Items [0, n) with item i computed on rank i % size() by fn(i, worker, out) (workers
  // [0, threads)); returns every item's result on every rank, in item order.
  virtual std::vector<std::vector<double>> share_items(std::size_t n, int threads, const ItemFn& fn) = 0;
  // fn(i, worker, rows[i]) for every i, on rank i % size(); every rank returns with every result
  // (rows must hold the same on every rank before).
  virtual void share_rows(std::vector<StateRows>& rows, std::size_t n, int threads, const RowsFn& fn) = 0;
  // The sum over the processes (for counts that each made of its share).
  virtual SimStats sum(const SimStats& mine) = 0;
  // What flowed so far, for people (e.g. "2 ranks, 313 pieces, 18.2 MB of rows in, ...").
  virtual std::string report() const = 0;
};

// share_items and share_rows on `cluster`, or in this process alone (null, or one rank).
std::vector<std::vector<double>> share_items(Cluster* cluster, std::size_t n, int threads, const ItemFn& fn);

// An item's findings as share_items carries them: first the simulator calls it made (kCallValues
// values: since `before` on `sim`), then the caller's own values, such as poses (dim coordinates each).
constexpr std::size_t kCallValues = 2;
void put_calls(std::vector<double>& item, const Simulator& sim, const SimStats& before);
void add_calls(const std::vector<double>& item, SimStats& total);
void put_poses(std::vector<double>& item, const std::vector<Pose>& poses, int dim);
// The poses from value `from` to the item's end, appended to `to`.
void take_poses(const std::vector<double>& item, std::size_t from, int dim, std::vector<Pose>& to);
void share_rows(Cluster* cluster, std::vector<StateRows>& rows, std::size_t n, int threads, const RowsFn& fn);

}  // namespace cmdp

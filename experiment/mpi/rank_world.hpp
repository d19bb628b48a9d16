#pragma once
// The processes one launch of a task binary runs on. Started by an MPI
// launcher (mpirun, srun) in a build with MPI (SERENE_WITH_MPI), every rank
// runs the same binary with the same flags: rank 0 runs the algorithm and
// writes the files, the other ranks (workers) evaluate the slices of its
// batches it sends them. Otherwise the world is this process alone, and
// nothing here talks to anyone.
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "engine/evaluation.hpp"
#include "experiment/mpi/batch_split.hpp"

namespace serene {

class RankWorld {
 public:
  // This process alone, whatever the launch: how a campaign runs each run
  // whole on one rank.
  RankWorld() = default;
  // Joins the launcher's MPI world if there is one (and MPI is built in),
  // else this process alone.
  RankWorld(int& argc, char**& argv);
  ~RankWorld();
  RankWorld(const RankWorld&) = delete;
  RankWorld& operator=(const RankWorld&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  bool is_root() const { return rank_ == 0; }

  // The default of --threads: the cores this rank may use, its node's cores
  // shared among the ranks on that node.
  int threads_per_rank() const;

  // Root: an evaluator that spreads the batches `mode` picks over all ranks
  // and evaluates the others with `local`; null when alone.
  std::unique_ptr<BatchEvaluator> spread(BatchEvaluator& local, SpreadMode mode = SpreadMode::by_time) const;

  // Worker: evaluates rank 0's slices with `local` until rank 0 stops the
  // workers. Without an evaluator (its setup failed here), answers every
  // batch with `setup_error`, so rank 0 stops with that message.
  void serve(BatchEvaluator* local, const std::string& setup_error) const;

  // Root: ends every worker's serve loop. Call it exactly once, on every way
  // out, so no worker waits forever.
  void stop_workers() const;

  // Root: it has printed its one error line. Should the launcher then kill
  // it because another rank exited first with the same error, it adds none.
  void error_line_printed() const;

  // Collectives for a campaign, whose ranks each run whole runs. Every rank
  // must call them, in the same order.
  // Every rank gets rank 0's `text` (the others' argument is ignored).
  std::string broadcast_from_root(const std::string& text) const;
  // Rank 0 gets every rank's `text`, by rank; the other ranks get nothing.
  std::vector<std::string> gather_at_root(const std::string& text) const;

 private:
  int rank_ = 0;
  int size_ = 1;
  int ranks_on_node_ = 1;
  bool joined_ = false;  // this object initialised MPI and finalises it
};

}  // namespace serene

#pragma once
// The episode loop every task shares (docs/spec.md §1): the genome rows split
// into tiles across threads, each tile's individuals stepped in lockstep under
// the network controller, then scored. A task brings only its physics, a batch
// type with
//
//   std::size_t size() const;                        individuals in the batch
//   void reset();                                     every one at the start of an episode
//   void observe(std::size_t i, double* observation) const;
//   void step(std::size_t i, const double* actions);  one env step of individual i
//   bool settled(std::size_t i) const;                i's state will not change any more (at
//                                                     rest, or stopped): it is stepped no more
//
// and its scoring, a function of the batch once the episode is over. A batch
// that steps several individuals faster together also has
//
//   void step_together(const std::size_t* ids, std::size_t count, const double* actions);
//                                                     step(ids[k], actions + k * outputs), k < count
//
// which the loop then calls once a step for all the individuals still moving.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/evaluation.hpp"
#include "engine/network.hpp"
#include "engine/parallel.hpp"

namespace serene {

// Where the batch a tile runs on is kept from one evaluation to the next.
enum class BatchHome {
  per_tile,    // one per tile of the genome batch, whichever thread runs it
  per_thread,  // one per thread, for every tile it runs (state too big to keep per tile)
};

struct EpisodeSettings {
  std::string task;           // names the task in error messages
  int episode_steps = 0;      // at least 1
  int threads = 1;
  std::size_t tile_size = 1;  // individuals one thread steps together
  BatchHome home = BatchHome::per_tile;
  MathMode math = MathMode::exact;  // the controller's exp; the task's batches take it for their own
};

// Each throws std::invalid_argument, with the message the evaluators share.
void check_episode_steps(int episode_steps);
void check_genome_size(const std::string& task, const GenomeMatrix& genomes, std::size_t genome_size);
// Throws NonFiniteValue "<task>: non-finite <what> for genome <row>" unless
// every value is finite.
void check_finite(const std::string& task, const char* what, std::size_t row, const double* values,
                  std::size_t count);

template <class Batch, class = void>
constexpr bool kStepsTogether = false;
template <class Batch>
constexpr bool kStepsTogether<Batch, std::void_t<decltype(std::declval<Batch&>().step_together(
                                         std::declval<const std::size_t*>(), std::size_t{}, std::declval<const double*>()))>> =
    true;

template <class Batch>
class EpisodeRunner {
 public:
  // A batch of `count` individuals; called from the threads, at most once at
  // a time per home.
  using MakeBatch = std::function<std::unique_ptr<Batch>(std::size_t count)>;

  EpisodeRunner(const NetworkShape& network, EpisodeSettings settings, MakeBatch make_batch)
      : controller_(network, settings.math), settings_(std::move(settings)), make_batch_(std::move(make_batch)) {
    check_episode_steps(settings_.episode_steps);
  }

  // What an algorithm knows of the task: the genome size and a square descriptor box.
  ProblemInfo problem(double bd_lower, double bd_upper, int reward_areas) const {
    ProblemInfo problem;
    problem.genome_size = controller_.genome_size();
    problem.bd_lower = {bd_lower, bd_lower};
    problem.bd_upper = {bd_upper, bd_upper};
    problem.reward_areas = reward_areas;
    return problem;
  }

  // check_finite() under this runner's task name, for the scoring.
  void check_finite(const char* what, std::size_t row, const double* values, std::size_t count) const {
    serene::check_finite(settings_.task, what, row, values, count);
  }

  // One episode per genome row. out is resized to the rows (state_columns of
  // final state each), then score(batch, k, row) writes row `row` of out from
  // individual k of its tile's batch, and throws if that state is non-finite.
  template <class Score>
  void run(const GenomeMatrix& genomes, std::size_t state_columns, Evaluations& out, const Score& score) {
    check_genome_size(settings_.task, genomes, controller_.genome_size());
    out.bd_dims = 2;  // problem()'s square box
    out.resize(genomes.rows(), state_columns);
    const std::size_t tile_size = even_tile_size(genomes.rows(), settings_.tile_size, settings_.threads);
    const bool per_tile = settings_.home == BatchHome::per_tile;
    const std::size_t homes = per_tile ? (genomes.rows() + tile_size - 1) / tile_size
                                       : static_cast<std::size_t>(std::max(settings_.threads, 1));
    // Sized before the threads start; each thread then touches its own homes only.
    if (homes_.size() < homes) homes_.resize(homes);
    parallel_for_tiles(genomes.rows(), tile_size, settings_.threads, [&](std::size_t begin, std::size_t end) {
      std::unique_ptr<Batch>& home = homes_[per_tile ? begin / tile_size : static_cast<std::size_t>(tile_thread())];
      if (!home || home->size() != end - begin) home = make_batch_(end - begin);
      home->reset();
      lockstep(*home, genomes, begin);
      for (std::size_t k = 0; k < home->size(); ++k) score(static_cast<const Batch&>(*home), k, begin + k);
    });
  }

 private:
  // Every individual observed, the controller run on all their observations
  // at once, every one stepped. A settled individual leaves the lockstep,
  // controller included; those still moving keep their genomes and
  // observations packed in batch order, so that the controller sees one
  // contiguous batch.
  void lockstep(Batch& batch, const GenomeMatrix& genomes, std::size_t begin) const {
    const std::size_t count = batch.size(), genome_size = genomes.genome_size();
    const std::size_t inputs = controller_.shape().inputs, outputs = controller_.shape().outputs;
    std::vector<double> scratch(controller_.batch_scratch_size(count));
    std::vector<double> observations(count * inputs), actions(count * outputs);
    std::vector<std::size_t> moving(count);
    std::vector<double> moving_genomes(genomes.row(begin), genomes.row(begin) + count * genome_size);
    for (std::size_t i = 0; i < count; ++i) {
      moving[i] = i;
      batch.observe(i, &observations[i * inputs]);
    }
    for (int step = 0; step < settings_.episode_steps && !moving.empty(); ++step) {
      controller_.forward_batch(moving_genomes.data(), genome_size, moving.size(), observations.data(),
                                actions.data(), scratch.data());
      check_actions(actions.data(), moving, begin);
      if constexpr (kStepsTogether<Batch>) batch.step_together(moving.data(), moving.size(), actions.data());
      std::size_t kept = 0;
      for (std::size_t k = 0; k < moving.size(); ++k) {
        const std::size_t i = moving[k];
        if constexpr (!kStepsTogether<Batch>) batch.step(i, &actions[k * outputs]);
        if (batch.settled(i)) continue;
        batch.observe(i, &observations[kept * inputs]);
        if (kept != k) std::copy_n(&moving_genomes[k * genome_size], genome_size, &moving_genomes[kept * genome_size]);
        moving[kept++] = i;
      }
      moving.resize(kept);
    }
  }

  // Finite genes far out of the search range can overflow the network's sums
  // to NaN: the step stops here, before the physics turns one into an index.
  // One pass over the step's actions; the first non-finite individual names the error.
  void check_actions(const double* actions, const std::vector<std::size_t>& moving, std::size_t begin) const {
    const std::size_t outputs = controller_.shape().outputs, values = moving.size() * outputs;
    bool finite = true;
    for (std::size_t v = 0; v < values; ++v) finite &= std::isfinite(actions[v]);
    if (finite) return;
    for (std::size_t k = 0; k < moving.size(); ++k)
      check_finite("action", begin + moving[k], actions + k * outputs, outputs);
  }

  Controller controller_;
  EpisodeSettings settings_;
  MakeBatch make_batch_;
  // After make_batch_, so destroyed before it: a batch may use what it holds (a map, a model).
  std::vector<std::unique_ptr<Batch>> homes_;
};

}  // namespace serene

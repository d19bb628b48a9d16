#pragma once
// The seam between algorithms and tasks (docs/architecture.md): a batch of genomes in
// one row-major block goes in, a struct of arrays comes out. One call
// evaluates a whole batch; the task decides how to split it across threads.
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "engine/genome_matrix.hpp"
#include "engine/reward_areas.hpp"

namespace serene {

// What an algorithm may know of the problem it runs on: never which task.
// The behaviour descriptor has as many dimensions as the bounds have values
// (the four paper tasks: 2).
struct ProblemInfo {
  std::size_t genome_size = 0;
  std::vector<double> bd_lower{0.0, 0.0};
  std::vector<double> bd_upper{1.0, 1.0};
  int reward_areas = 0;

  std::size_t bd_dims() const { return bd_lower.size(); }
};

// Outcome of a batch, one entry per genome row.
struct Evaluations {
  std::size_t bd_dims = 2;     // set by the evaluator to its problem's bd_dims()
  std::vector<double> bd;      // N x bd_dims, row-major
  std::vector<double> reward;  // N
  std::vector<int> area;       // N, -1 for none
  // Task-specific final state (N x state_columns), e.g. the arm's stop step;
  // written by replay mode, ignored by the algorithms.
  std::vector<double> final_state;
  std::size_t state_columns = 0;

  std::size_t size() const { return reward.size(); }
  void resize(std::size_t n, std::size_t columns) {
    bd.resize(bd_dims * n);
    reward.resize(n);
    area.resize(n);
    state_columns = columns;
    final_state.resize(n * columns);
  }
  const double* bd_of(std::size_t i) const { return &bd[bd_dims * i]; }
  double* bd_of(std::size_t i) { return &bd[bd_dims * i]; }
  // Row i's descriptor and what its final point scored, for a 2-D task.
  void record(std::size_t i, double bd_x, double bd_y, const RewardOutcome& outcome) {
    bd_of(i)[0] = bd_x;
    bd_of(i)[1] = bd_y;
    reward[i] = outcome.reward;
    area[i] = outcome.area;
  }
  // Row i of final_state, state_columns values.
  double* state(std::size_t i) { return &final_state[i * state_columns]; }
};

// A simulation that produced a non-finite value: "<task>: non-finite <what>
// for genome <row>", the row in the evaluated batch. A caller evaluating a
// longer list batch by batch names the genome in the list with renumbered().
class NonFiniteValue : public std::runtime_error {
 public:
  NonFiniteValue(std::string task, std::string what, std::size_t row)
      : std::runtime_error(task + ": non-finite " + what + " for genome " + std::to_string(row)),
        task_(std::move(task)),
        what_(std::move(what)),
        row_(row) {}
  // The same error for a batch that starts at row `first` of the list.
  NonFiniteValue renumbered(std::size_t first) const { return NonFiniteValue(task_, what_, first + row_); }

 private:
  std::string task_;
  std::string what_;
  std::size_t row_;
};

class BatchEvaluator {
 public:
  virtual ~BatchEvaluator() = default;
  virtual const ProblemInfo& problem() const = 0;
  // Names of the final_state columns this evaluator fills.
  virtual std::vector<std::string> final_state_columns() const { return {}; }
  // Evaluates every row of genomes into out: out.bd_dims set to
  // problem().bd_dims(), then out resized to genomes.rows().
  // Throws NonFiniteValue if a simulation produces a non-finite value.
  virtual void evaluate(const GenomeMatrix& genomes, Evaluations& out) = 0;
};

}  // namespace serene

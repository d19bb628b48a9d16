#pragma once
// Wraps an evaluator and keeps every genome, BD and reward it saw, in
// evaluation order: the ground truth an archive can be checked against.
#include <map>
#include <vector>

#include "engine/bd_grid.hpp"
#include "engine/evaluation.hpp"

namespace serene::testing {

class RecordingTask : public BatchEvaluator {
 public:
  explicit RecordingTask(BatchEvaluator& inner) : inner_(inner) {}
  const ProblemInfo& problem() const override { return inner_.problem(); }
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override {
    inner_.evaluate(genomes, out);
    this->genomes.insert(this->genomes.end(), genomes.data(), genomes.data() + genomes.rows() * genomes.genome_size());
    bds.insert(bds.end(), out.bd.begin(), out.bd.end());
    rewards.insert(rewards.end(), out.reward.begin(), out.reward.end());
    batch_sizes.push_back(genomes.rows());
  }
  std::vector<double> genomes;  // genome_size per evaluation
  std::vector<double> bds;      // 2 per evaluation
  std::vector<double> rewards;  // 1 per evaluation
  std::vector<std::size_t> batch_sizes;

 private:
  BatchEvaluator& inner_;
};

// The evaluation that should hold each cell of a grid archive that keeps, per
// cell, the best reward seen, the latest one on ties (docs/spec.md §4: reward >= incumbent).
// Grid: anything with cell_of(const double* bd), a BdGrid or an ArchiveGrid.
template <class Grid>
std::map<std::size_t, long> expected_elites(const RecordingTask& task, const Grid& grid) {
  std::map<std::size_t, long> expected;  // cell -> evaluation of its elite
  for (std::size_t e = 0; e < task.rewards.size(); ++e) {
    const std::size_t cell = grid.cell_of(&task.bds[2 * e]);
    const auto known = expected.find(cell);
    if (known == expected.end() || task.rewards[e] >= task.rewards[known->second]) expected[cell] = long(e);
  }
  return expected;
}

// A task whose reward and BD come from the first genes alone, as given
// functions of them: BD (bd_x(g), bd_y(g)), reward(g).
template <class Bd, class Reward>
class FunctionTask : public BatchEvaluator {
 public:
  FunctionTask(std::size_t genome_size, Bd bd, Reward reward) : bd_(bd), reward_(reward) {
    problem_.genome_size = genome_size;
    problem_.reward_areas = 1;
  }
  const ProblemInfo& problem() const override { return problem_; }
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override {
    out.resize(genomes.rows(), 0);
    for (std::size_t i = 0; i < genomes.rows(); ++i) {
      const std::array<double, 2> bd = bd_(genomes.row(i));
      out.bd[2 * i] = bd[0];
      out.bd[2 * i + 1] = bd[1];
      out.reward[i] = reward_(genomes.row(i));
      out.area[i] = out.reward[i] > 0 ? 0 : -1;
    }
  }

 private:
  ProblemInfo problem_;
  Bd bd_;
  Reward reward_;
};

}  // namespace serene::testing

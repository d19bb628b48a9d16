// MAP-Elites' and CMA-ME's returned archive is the grid at every moment of a
// run, not only at its end: the metrics log reads it at each row for the
// paper's max-reward curves (docs/spec.md §5), and Python reads it between
// batches.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <memory>
#include <vector>

#include "algorithms/cma_me.hpp"
#include "algorithms/map_elites.hpp"
#include "support/recording_task.hpp"
#include "support/toy_task.hpp"

namespace serene {
namespace {

using serene::testing::RecordingTask;
using serene::testing::ToyTask;

// The evaluation of each cell's elite, in cell order, after every evaluation `recorded` holds.
std::vector<long> expected_elite_evaluations(const RecordingTask& recorded, const BdGrid& cells) {
  std::vector<long> evaluations;
  for (const auto& [cell, evaluation] : serene::testing::expected_elites(recorded, cells))
    evaluations.push_back(evaluation);
  return evaluations;
}

// Before each batch, checks that `archive()` holds exactly the elites of the
// evaluations so far, one per cell, in cell order.
class ChecksTheArchiveBeforeEachBatch : public BatchEvaluator {
 public:
  ChecksTheArchiveBeforeEachBatch(RecordingTask& recorded, const BdGrid& cells) : recorded_(recorded), cells_(cells) {}
  const ProblemInfo& problem() const override { return recorded_.problem(); }
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override {
    if (archive) {
      const std::vector<long> expected = expected_elite_evaluations(recorded_, cells_);
      const PolicySet& held = archive();
      EXPECT_EQ(held.evaluation, expected) << "before the batch at evaluation " << recorded_.rewards.size();
      checked_with_elites += !expected.empty();
    }
    recorded_.evaluate(genomes, out);
  }
  std::function<const PolicySet&()> archive;  // set once the algorithm exists
  int checked_with_elites = 0;

 private:
  RecordingTask& recorded_;
  const BdGrid& cells_;
};

template <class GridAlgorithm>
void expect_the_archive_is_the_grid_throughout(const std::function<std::unique_ptr<GridAlgorithm>()>& make,
                                               long evaluations) {
  ToyTask toy(4, {{0.6, 0.6, 0.4}});
  RecordingTask recorded(toy);
  const BdGrid cells(toy.problem());
  ChecksTheArchiveBeforeEachBatch task(recorded, cells);
  std::unique_ptr<GridAlgorithm> algorithm = make();
  task.archive = [&]() -> const PolicySet& { return *algorithm->archives()[0].policies; };
  EvaluationBudget budget(task, evaluations);
  algorithm->run(budget);
  EXPECT_GE(task.checked_with_elites, 5);
  // After the run: every evaluation's insertion is in it.
  EXPECT_EQ(algorithm->archives()[0].policies->evaluation, expected_elite_evaluations(recorded, cells));
}

TEST(EliteArchive, MapElitesReturnsTheGridAsItStandsBeforeEveryBatch) {
  expect_the_archive_is_the_grid_throughout<MapElites>(
      [] { return std::make_unique<MapElites>(settings_with_seed(5), MapElitesSettings{}, 4); }, 1500);
}

TEST(EliteArchive, CmaMeReturnsTheGridAsItStandsBeforeEveryBatch) {
  expect_the_archive_is_the_grid_throughout<CmaMe>(
      [] { return std::make_unique<CmaMe>(settings_with_seed(5), MapElitesSettings{}, CmaMeSettings{}, 4); },
      100 + 8 * 555);
}

}  // namespace
}  // namespace serene

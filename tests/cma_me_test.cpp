#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "algorithms/cma_me.hpp"
#include "algorithms/optimizing_emitter.hpp"
#include "algorithms/bindings/algorithm_binding.hpp"
#include "support/recording_task.hpp"
#include "support/toy_task.hpp"

namespace serene {
namespace {

using serene::testing::FunctionTask;
using serene::testing::RecordingTask;
using serene::testing::ToyTask;

using I = Insertion;
const std::vector<Insertion> kMixedInsertions = {I::rejected, I::new_cell, I::replaced_tie, I::improved,
                                                 I::rejected, I::new_cell, I::improved};
const std::vector<double> kMixedRewards = {0.9, 0.1, 0.8, 0.5, 0.2, 0.1, 0.7};

TEST(OptimizingRanking, FontaineAndReleasedRankByRewardAlone) {
  // 0 (0.9), 2 (0.8), 6 (0.7), 3 (0.5), 4 (0.2), then 1 and 5 (0.1) in sample
  // order: whether a sample entered the grid does not count.
  for (CmaMeRanking ranking : {CmaMeRanking::fontaine, CmaMeRanking::released})
    EXPECT_EQ(optimizing_ranking(ranking, kMixedInsertions.data(), kMixedRewards.data(), kMixedInsertions.size()),
              (std::vector<std::size_t>{0, 2, 6, 3, 4, 1, 5}));
}

TEST(OptimizingRanking, EnteredFirstRanksEnteredSamplesFirstThenByReward) {
  // Entered: 1 (0.1), 3 (0.5), 5 (0.1), 6 (0.7); then 0 (0.9), 2 (0.8, a tie
  // with its incumbent does not enter), 4 (0.2). Equal rewards keep sample order.
  EXPECT_EQ(optimizing_ranking(CmaMeRanking::entered_first, kMixedInsertions.data(), kMixedRewards.data(),
                               kMixedInsertions.size()),
            (std::vector<std::size_t>{6, 3, 1, 5, 0, 2, 4}));
}

// An emitter of 4 samples in 3 genes (mu = 2), started and asked once.
OptimizingEmitter asked_emitter(CmaMeRanking ranking, Random& random) {
  OptimizingEmitter emitter(3, 4, 0.5, ranking);
  const double start[3] = {0.1, 0.2, 0.3};
  emitter.start(start);
  std::vector<double> genomes(4 * 3);
  emitter.ask(random, genomes.data());
  return emitter;
}

const std::vector<Insertion> kNothingEntered = {I::rejected, I::replaced_tie, I::rejected, I::replaced_tie};
const std::vector<Insertion> kAllRejected = {I::rejected, I::rejected, I::rejected, I::rejected};
const std::vector<Insertion> kOneEntered = {I::rejected, I::new_cell, I::rejected, I::rejected};
const std::vector<Insertion> kOneOutranked = {I::rejected, I::outranked, I::rejected, I::rejected};

TEST(OptimizingEmitter, FontaineRestartsOnFlatFitnessNotOnAnEmptyInsertion) {
  Random random(1);
  const std::vector<double> varied = {0.3, 0.1, 0.4, 0.2};
  // Nothing entered the grid, yet CMA-ES learns and goes on.
  OptimizingEmitter emitter = asked_emitter(CmaMeRanking::fontaine, random);
  EXPECT_EQ(emitter.tell(kAllRejected.data(), varied.data()), "");
  EXPECT_EQ(emitter.cma_es().generations(), 1);
  // The two best rewards (mu = 2) are equal: flat fitness, whatever entered
  // and however the others differ; within 1e-12 counts as equal.
  for (const std::vector<double>& flat : {std::vector<double>{0, 0, 0, 0}, std::vector<double>{0.5, 0.1, 0.5, 0.2},
                                          std::vector<double>{0.5, 0.1, 0.5 + 5e-13, 0.2}}) {
    OptimizingEmitter fresh = asked_emitter(CmaMeRanking::fontaine, random);
    EXPECT_EQ(fresh.tell(kOneEntered.data(), flat.data()), "flat_fitness");
  }
  const std::vector<double> apart = {0.5, 0.1, 0.5 + 2e-12, 0.2};
  OptimizingEmitter fresh = asked_emitter(CmaMeRanking::fontaine, random);
  EXPECT_EQ(fresh.tell(kOneEntered.data(), apart.data()), "");
}

TEST(OptimizingEmitter, ReleasedCountsATieAsStored) {
  Random random(2);
  const std::vector<double> zeros = {0, 0, 0, 0};
  // Ties only: stored, so it goes on, and equal rewards are no stop here.
  OptimizingEmitter emitter = asked_emitter(CmaMeRanking::released, random);
  EXPECT_EQ(emitter.tell(kNothingEntered.data(), zeros.data()), "");
  // One that another of the batch outranked was stored one by one.
  std::vector<double> genomes(4 * 3);
  emitter.ask(random, genomes.data());
  EXPECT_EQ(emitter.tell(kOneOutranked.data(), zeros.data()), "");
  EXPECT_EQ(emitter.cma_es().generations(), 2);
  emitter.ask(random, genomes.data());
  EXPECT_EQ(emitter.tell(kAllRejected.data(), zeros.data()), "nothing_stored");
  EXPECT_EQ(emitter.cma_es().generations(), 2);
}

TEST(OptimizingEmitter, EnteredFirstRestartsWhenNothingEntersTheGrid) {
  Random random(1);
  OptimizingEmitter emitter = asked_emitter(CmaMeRanking::entered_first, random);
  const std::vector<double> rewards = {0, 0, 0, 0};
  EXPECT_EQ(emitter.tell(kNothingEntered.data(), rewards.data()), "nothing_entered");
  std::vector<double> genomes(4 * 3);
  emitter.ask(random, genomes.data());
  EXPECT_EQ(emitter.tell(kOneOutranked.data(), rewards.data()), "nothing_entered");
  emitter.ask(random, genomes.data());
  EXPECT_EQ(emitter.tell(kOneEntered.data(), rewards.data()), "");
  EXPECT_EQ(emitter.cma_es().generations(), 1);
}

TEST(CmaMe, OnAFlatTaskEachRankingRestartsByItsOwnRule) {
  // Every policy lands in one cell with reward 0: after the initial genomes
  // fill it, every sample ties with the incumbent.
  FunctionTask task(
      6, [](const double*) { return std::array<double, 2>{0.5, 0.5}; }, [](const double*) { return 0.0; });
  auto restarts = [&](CmaMeRanking ranking) {
    EvaluationBudget budget(task, 100 + 10 * 15 * 37);
    CmaMeSettings cma_me_settings;
    cma_me_settings.ranking = ranking;
    CmaMe cma_me(settings_with_seed(1), MapElitesSettings{}, cma_me_settings, 6);
    cma_me.run(budget);
    EXPECT_EQ(cma_me.generations(), 10);
    EXPECT_EQ(cma_me.grid().size(), 1u);
    return cma_me.restarts();
  };
  using Restarts = std::map<std::string, long>;
  // Every emitter, every generation: its rewards are flat, or none entered.
  EXPECT_EQ(restarts(CmaMeRanking::fontaine), (Restarts{{"flat_fitness", 10 * 15}}));
  EXPECT_EQ(restarts(CmaMeRanking::entered_first), (Restarts{{"nothing_entered", 10 * 15}}));
  // Every tie is stored: no emitter restarts.
  EXPECT_EQ(restarts(CmaMeRanking::released), Restarts{});
}

TEST(CmaMe, AnEmitterAlsoRestartsOnItsCmaEsStop) {
  // One emitter, one cell, reward rising with gene 0: the best sample of each
  // generation improves the cell, so the emitter goes on, and from a tiny
  // sigma0 on this slope CMA-ES grows sigma until its tol_x_up stop.
  CmaMeSettings cma_me_settings;
  cma_me_settings.emitters = 1;
  cma_me_settings.sigma0 = 1e-9;
  FunctionTask task(
      6, [](const double*) { return std::array<double, 2>{0.5, 0.5}; },
      [](const double* genome) { return 10 + genome[0]; });
  EvaluationBudget budget(task, 100 + 2000 * 37);
  CmaMe cma_me(settings_with_seed(2), MapElitesSettings{}, cma_me_settings, 6);
  cma_me.run(budget);
  ASSERT_TRUE(cma_me.restarts().count("tol_x_up")) << cma_me.restarts().size();
  EXPECT_FALSE(cma_me.restarts().count("nothing_entered"));
}

TEST(CmaMe, EvaluatesAllEmittersAsOneBatchAndSpendsExactlyTheBudget) {
  ToyTask toy;
  RecordingTask task(toy);
  EvaluationBudget budget(task, 100 + 3 * 555 + 17);
  CmaMe cma_me(settings_with_seed(3), MapElitesSettings{}, CmaMeSettings{}, 4);
  cma_me.run(budget);
  EXPECT_EQ(budget.used(), 100 + 3 * 555 + 17);
  EXPECT_EQ(task.batch_sizes, (std::vector<std::size_t>{100, 555, 555, 555, 17}));
  EXPECT_EQ(cma_me.generations(), 3);  // the cut generation is not told
}

TEST(CmaMe, TheGridKeepsTheBestOfEveryCellAndEmittersRestartLessThanAlways) {
  ToyTask toy(4, {{0.6, 0.6, 0.4}});
  RecordingTask task(toy);
  EvaluationBudget budget(task, 100 + 20 * 555);
  CmaMe cma_me(settings_with_seed(4), MapElitesSettings{}, CmaMeSettings{}, 4);
  cma_me.run(budget);
  const GridArchive& grid = cma_me.grid();
  const std::map<std::size_t, long> expected = serene::testing::expected_elites(task, grid.grid());
  ASSERT_EQ(grid.size(), expected.size());
  for (const auto& [cell, evaluation] : expected) EXPECT_EQ(grid.cells().evaluation[cell], evaluation);
  long restarts = 0;
  for (const auto& [reason, count] : cma_me.restarts()) restarts += count;
  EXPECT_LT(restarts, 20 * 15);
  ASSERT_EQ(cma_me.archives().size(), 1u);
  EXPECT_EQ(cma_me.archives()[0].name, "elite_archive");
  EXPECT_EQ(cma_me.archives()[0].policies->size(), grid.size());
  double largest_gene = 0;
  for (double gene : task.genomes) largest_gene = std::max(largest_gene, std::abs(gene));
  EXPECT_LE(largest_gene, 5.0);
}

TEST(CmaMe, OneSeedFixesTheRun) {
  auto elites_of = [](std::uint64_t seed) {
    ToyTask task;
    EvaluationBudget budget(task, 3000);
    CmaMe cma_me(settings_with_seed(seed), MapElitesSettings{}, CmaMeSettings{}, 4);
    cma_me.run(budget);
    const PolicySet& elites = *cma_me.archives()[0].policies;
    return std::vector<double>(elites.genomes.data(), elites.genomes.data() + elites.size() * 4);
  };
  EXPECT_EQ(elites_of(7), elites_of(7));
  EXPECT_NE(elites_of(7), elites_of(8));
}

TEST(CmaMe, IsRegisteredAndRefusesBadSettings) {
  EXPECT_NE(find_algorithm("cmame").make(settings_with_seed(1), PluginSettings{}, 4), nullptr);
  CmaMeSettings settings;
  settings.emitters = 0;
  EXPECT_THROW(CmaMe(settings_with_seed(1), MapElitesSettings{}, settings, 4), std::invalid_argument);
  settings = CmaMeSettings{};
  settings.population = 1;
  EXPECT_THROW(CmaMe(settings_with_seed(1), MapElitesSettings{}, settings, 4), std::invalid_argument);
  MapElitesSettings no_initial;
  no_initial.initial = 0;
  EXPECT_THROW(CmaMe(settings_with_seed(1), no_initial, CmaMeSettings{}, 4), std::invalid_argument);
}

}  // namespace
}  // namespace serene

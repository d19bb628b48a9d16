#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "algorithms/grid_archive.hpp"
#include "algorithms/map_elites.hpp"
#include "algorithms/bindings/algorithm_binding.hpp"
#include "support/recording_task.hpp"
#include "support/toy_task.hpp"

namespace serene {
namespace {

using serene::testing::RecordingTask;
using serene::testing::ToyTask;

// Policies with 2 genes (both = the row number) at the given BDs and rewards.
PolicySet policies(const std::vector<std::array<double, 2>>& bds, const std::vector<double>& rewards, long first = 0) {
  PolicySet set(2);
  for (std::size_t i = 0; i < bds.size(); ++i) {
    const double genes[2] = {double(first + i), double(first + i)};
    set.genomes.append_row(genes);
    set.outcomes.bd.insert(set.outcomes.bd.end(), bds[i].begin(), bds[i].end());
    set.outcomes.reward.push_back(rewards[i]);
    set.outcomes.area.push_back(rewards[i] > 0 ? 0 : -1);
    set.evaluation.push_back(first + static_cast<long>(i));
  }
  return set;
}

ProblemInfo unit_square() {
  ProblemInfo problem;
  problem.genome_size = 2;
  return problem;
}

TEST(GridArchive, OnlyTheBatchsBestOfACellCompetesWithTheIncumbent) {
  GridArchive grid(unit_square());
  // Cells: (0.01, 0.01) -> 0; (0.99, 0.99) -> 2499; (0.5, 0.01) -> 25 * 50.
  const std::size_t a = 0, b = 2499, c = 1250;
  std::vector<Insertion> done = grid.insert(policies({{0.01, 0.01}, {0.015, 0.01}, {0.012, 0.018}, {0.99, 0.99}},
                                                     {0.2, 0.5, 0.5, 0.0}));
  // Two of cell a tie on 0.5: the later one, as >= lets a newer policy win;
  // the other two would have filled the empty cell alone.
  EXPECT_EQ(done, (std::vector<Insertion>{Insertion::outranked, Insertion::outranked, Insertion::new_cell,
                                          Insertion::new_cell}));
  EXPECT_EQ(grid.size(), 2u);
  EXPECT_TRUE(grid.occupied(a));
  EXPECT_TRUE(grid.occupied(b));
  EXPECT_EQ(grid.cells().evaluation[a], 2);
  EXPECT_EQ(grid.cells().genomes.row(a)[0], 2.0);

  done = grid.insert(policies({{0.99, 0.99}, {0.01, 0.01}, {0.5, 0.01}, {0.01, 0.011}}, {0.1, 0.5, 0.0, 0.4}, 10));
  // b: 0.1 > 0 improves; a: 0.5 ties the incumbent and replaces it, its
  // batch rival 0.4 never competes (and would lose to the incumbent); c is new.
  EXPECT_EQ(done, (std::vector<Insertion>{Insertion::improved, Insertion::replaced_tie, Insertion::new_cell,
                                          Insertion::rejected}));
  EXPECT_EQ(grid.cells().evaluation[a], 11);
  EXPECT_EQ(grid.cells().evaluation[b], 10);
  EXPECT_EQ(grid.cells().outcomes.reward[c], 0.0);

  done = grid.insert(policies({{0.99, 0.99}}, {0.05}, 20));
  EXPECT_EQ(done, (std::vector<Insertion>{Insertion::rejected}));
  EXPECT_EQ(grid.cells().evaluation[b], 10);

  // elites(): occupied cells in cell order, with all their columns.
  const PolicySet elites = grid.elites();
  ASSERT_EQ(elites.size(), 3u);
  EXPECT_EQ(elites.evaluation, (std::vector<long>{11, 12, 10}));
  EXPECT_EQ(elites.outcomes.reward, (std::vector<double>{0.5, 0.0, 0.1}));
  EXPECT_EQ(elites.outcomes.bd[4], 0.99);
}

TEST(GridArchive, OutrankedPoliciesAreThoseThatWouldHaveEnteredAlone) {
  GridArchive grid(unit_square());
  grid.insert(policies({{0.01, 0.01}}, {0.5}));
  // One cell, incumbent 0.5: 0.6 takes it; 0.55 and the tie 0.5 beat or
  // equal the incumbent but not 0.6; 0.4 loses to the incumbent itself.
  const std::vector<Insertion> done =
      grid.insert(policies({{0.01, 0.01}, {0.01, 0.01}, {0.01, 0.01}, {0.01, 0.01}}, {0.55, 0.6, 0.4, 0.5}, 1));
  EXPECT_EQ(done, (std::vector<Insertion>{Insertion::outranked, Insertion::improved, Insertion::rejected,
                                          Insertion::outranked}));
}

TEST(GridArchive, BdsOutsideTheBoundsFallIntoTheEdgeCells) {
  GridArchive grid(unit_square());
  grid.insert(policies({{-3, 0.5}, {1.0, 7}}, {0, 0}));
  EXPECT_TRUE(grid.occupied(0 * 50 + 25));
  EXPECT_TRUE(grid.occupied(49 * 50 + 49));
}

TEST(GridArchive, DrawsEliteUniformly) {
  GridArchive grid(unit_square());
  Random random(1);
  EXPECT_THROW(grid.random_elite(random), std::logic_error);
  grid.insert(policies({{0.1, 0.1}, {0.3, 0.3}, {0.5, 0.5}, {0.7, 0.7}}, {0, 0, 0, 0}));
  std::map<double, int> draws;
  for (int d = 0; d < 40000; ++d) ++draws[grid.random_elite(random)[0]];
  ASSERT_EQ(draws.size(), 4u);
  for (const auto& [gene, count] : draws) EXPECT_NEAR(count, 10000, 400) << gene;
}

TEST(MapElites, SpendsExactlyTheBudgetInBatches) {
  for (long total : {50L, 100L, 101L, 1234L}) {
    ToyTask toy;
    RecordingTask task(toy);
    EvaluationBudget budget(task, total);
    MapElites me(settings_with_seed(1), MapElitesSettings{}, 4);
    me.run(budget);
    EXPECT_EQ(budget.used(), total);
    // 100 initial genomes, then batches of 100, the last one cut.
    std::vector<std::size_t> expected;
    for (long left = total; left > 0; left -= 100) expected.push_back(std::min(left, 100L));
    EXPECT_EQ(task.batch_sizes, expected);
  }
}

TEST(MapElites, EachCellHoldsTheLatestOfItsBestEvaluations) {
  // A wide reward area, so that rewards vary within cells.
  ToyTask toy(4, {{0.6, 0.6, 0.4}});
  RecordingTask task(toy);
  EvaluationBudget budget(task, 5000);
  MapElites me(settings_with_seed(2), MapElitesSettings{}, 4);
  me.run(budget);
  const GridArchive& grid = me.grid();
  const std::map<std::size_t, long> expected = serene::testing::expected_elites(task, grid.grid());
  ASSERT_EQ(grid.size(), expected.size());
  for (const auto& [cell, evaluation] : expected) {
    ASSERT_TRUE(grid.occupied(cell));
    EXPECT_EQ(grid.cells().evaluation[cell], evaluation);
  }
  // The returned archive is the grid's elites.
  ASSERT_EQ(me.archives().size(), 1u);
  EXPECT_EQ(me.archives()[0].name, "elite_archive");
  EXPECT_EQ(me.archives()[0].policies->size(), grid.size());
  double best = 0;
  for (double reward : task.rewards) best = std::max(best, reward);
  EXPECT_GT(best, 0.5);
  EXPECT_EQ(me.summary()[0].value, double(grid.size()));
}

TEST(MapElites, ChildrenAreSigmaMutationsOfElites) {
  // No reward and sigma 1e-9: a child lands in its parent's cell (unless the
  // parent lies within about 1e-9 of a cell border) and, tying it, replaces it. So the grid keeps the initial genomes' cells, and every
  // elite stays within a few sigma of an initial genome.
  AlgorithmSettings shared = settings_with_seed(3);
  shared.sigma = 1e-9;
  ToyTask toy(4, {{5, 5, 0.01}});
  RecordingTask task(toy);
  EvaluationBudget budget(task, 300);
  MapElites me(shared, MapElitesSettings{}, 4);
  me.run(budget);
  const GridArchive& grid = me.grid();
  std::set<std::size_t> seeded_cells;
  for (std::size_t e = 0; e < 100; ++e) seeded_cells.insert(grid.grid().cell_of(&task.bds[2 * e]));
  EXPECT_EQ(grid.size(), seeded_cells.size());
  const PolicySet& elites = *me.archives()[0].policies;
  std::size_t mutated = 0;
  for (std::size_t i = 0; i < elites.size(); ++i) {
    EXPECT_TRUE(seeded_cells.count(grid.grid().cell_of(elites.bd(i))));
    mutated += elites.evaluation[i] >= 100;
    double nearest = INFINITY;
    for (std::size_t e = 0; e < 100; ++e) {
      double gap = 0;
      for (std::size_t g = 0; g < 4; ++g) gap = std::max(gap, std::abs(elites.genomes.row(i)[g] - task.genomes[4 * e + g]));
      nearest = std::min(nearest, gap);
    }
    EXPECT_LT(nearest, 1e-7);
  }
  EXPECT_GT(mutated, elites.size() / 2);
}

TEST(MapElites, OneSeedFixesTheRun) {
  auto elites_of = [](std::uint64_t seed) {
    ToyTask task;
    EvaluationBudget budget(task, 3000);
    MapElites me(settings_with_seed(seed), MapElitesSettings{}, 4);
    me.run(budget);
    return me.archives()[0].policies->genomes.data()[0] + me.archives()[0].policies->outcomes.bd.back();
  };
  EXPECT_EQ(elites_of(5), elites_of(5));
  EXPECT_NE(elites_of(5), elites_of(6));
}

TEST(MapElites, IsRegisteredAndRefusesBadSettings) {
  EXPECT_NE(find_algorithm("me").make(settings_with_seed(1), PluginSettings{}, 4), nullptr);
  MapElitesSettings settings;
  settings.batch = 0;
  EXPECT_THROW(MapElites(settings_with_seed(1), settings, 4), std::invalid_argument);
}

}  // namespace
}  // namespace serene

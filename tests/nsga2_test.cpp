#include <gtest/gtest.h>

#include <cmath>

#include "algorithms/crowding.hpp"
#include "algorithms/novelty.hpp"
#include "algorithms/novelty_search.hpp"
#include "algorithms/nsga2.hpp"
#include "algorithms/pareto.hpp"
#include "algorithms/bindings/algorithm_binding.hpp"
#include "support/toy_task.hpp"

namespace serene {
namespace {

using Points = std::vector<std::array<double, 2>>;
using Indices = std::vector<std::size_t>;
using serene::testing::ToyTask;
constexpr double kInf = INFINITY;

TEST(NonDominatedSort, FindsTheFrontsOfAHandMadePopulation) {
  //  reward
  //   3 |  0     5
  //   2 |     1     6
  //   1 |        2     4
  //   0 |  7       3
  //      ---------------- novelty 0..4 (3 at 1.5)
  const Points points = {{0, 3}, {1, 2}, {2, 1}, {1.5, 0}, {4, 1}, {2, 3}, {3, 2}, {0, 0}};
  const std::vector<Indices> fronts = non_dominated_fronts(points);
  EXPECT_EQ(fronts, (std::vector<Indices>{{4, 5, 6}, {0, 1, 2}, {3}, {7}}));
  EXPECT_EQ(first_pareto_front(points), (Indices{4, 5, 6}));
}

TEST(NonDominatedSort, TiesOnOneObjectiveAndDuplicatesShareOrSplitFronts) {
  // Equal reward: more novelty dominates. Equal points share a front.
  const Points points = {{1, 0}, {2, 0}, {2, 0}, {1, 1}, {1, 1}, {0, 1}};
  EXPECT_EQ(non_dominated_fronts(points), (std::vector<Indices>{{1, 2, 3, 4}, {0, 5}}));
  EXPECT_TRUE(non_dominated_fronts({}).empty());
  EXPECT_TRUE(first_pareto_front({}).empty());
  EXPECT_FALSE(dominates({1, 1}, {1, 1}));
  EXPECT_TRUE(dominates({1, 1}, {1, 0}));
}

TEST(CrowdingDistance, IsPerElementAndNormalisedPerFront) {
  // Front members listed out of objective order: the result follows `front`.
  // Sorted by novelty: a(0, 10), b(1, 6), c(3, 2), d(4, 0); ranges 4 and 10.
  const Points points = {{3, 2}, {99, 99}, {0, 10}, {4, 0}, {1, 6}};
  const std::vector<double> distance = crowding_distances(points, {0, 2, 3, 4});
  ASSERT_EQ(distance.size(), 4u);
  EXPECT_DOUBLE_EQ(distance[0], (4.0 - 1.0) / 4 + (6.0 - 0.0) / 10);  // c
  EXPECT_EQ(distance[1], kInf);                                       // a, an end
  EXPECT_EQ(distance[2], kInf);                                       // d, an end
  EXPECT_DOUBLE_EQ(distance[3], (3.0 - 0.0) / 4 + (10.0 - 2.0) / 10);  // b
  // The same front scaled on one objective gives the same distances.
  Points scaled = points;
  for (auto& p : scaled) p[1] *= 1000;
  EXPECT_EQ(crowding_distances(scaled, {0, 2, 3, 4}), distance);
}

TEST(CrowdingDistance, EndsAreInfiniteEvenForSmallFronts) {
  EXPECT_EQ(crowding_distances({{1, 2}}, {0}), (std::vector<double>{kInf}));
  EXPECT_EQ(crowding_distances({{1, 2}, {2, 1}}, {0, 1}), (std::vector<double>{kInf, kInf}));
  EXPECT_TRUE(crowding_distances({}, {}).empty());
}

TEST(CrowdingDistance, DuplicatesGetEqualDistancesFromTheirDistinctNeighbours) {
  // b appears twice; its neighbours are a and c, whatever the copies' order.
  const Points points = {{0, 4}, {1, 3}, {1, 3}, {3, 1}, {4, 0}};
  const std::vector<double> distance = crowding_distances(points, {0, 1, 2, 3, 4});
  EXPECT_EQ(distance[0], kInf);
  EXPECT_DOUBLE_EQ(distance[1], (3.0 - 0.0) / 4 + (4.0 - 1.0) / 4);
  EXPECT_EQ(distance[2], distance[1]);
  EXPECT_DOUBLE_EQ(distance[3], (4.0 - 1.0) / 4 + (3.0 - 0.0) / 4);
  EXPECT_EQ(distance[4], kInf);
  // Copies of an end are ends too; a front of one point repeated is all ends.
  EXPECT_EQ(crowding_distances({{0, 4}, {0, 4}, {2, 2}, {4, 0}}, {0, 1, 2, 3}),
            (std::vector<double>{kInf, kInf, 4.0 / 4 + 4.0 / 4, kInf}));
  EXPECT_EQ(crowding_distances({{5, 5}, {5, 5}, {5, 5}}, {0, 1, 2}), (std::vector<double>(3, kInf)));
}

TEST(Nsga2Survivors, TakesWholeFrontsThenCutsTheLastByCrowding) {
  // Front 0: 0..4 on a line (ends 0 and 4, distances of 1, 2, 3 below);
  // front 1: 5 and 6.
  const Points points = {{0, 10}, {1, 9}, {3, 7}, {4, 6}, {10, 0}, {0, 5}, {1, 4}};
  // Interior distances: 1: (3-0)/10 + (10-7)/10 = 0.6; 2: (4-1)/10 + (9-6)/10 = 0.6; 3: (10-3)/10 + (7-0)/10 = 1.4.
  EXPECT_EQ(nsga2_survivors(points, 7), (Indices{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(nsga2_survivors(points, 6), (Indices{0, 1, 2, 3, 4, 5}));  // 5 and 6 are both ends: lower index
  EXPECT_EQ(nsga2_survivors(points, 4), (Indices{0, 4, 3, 1}));         // 1 and 2 tie at 0.6: lower index
  EXPECT_EQ(nsga2_survivors(points, 2), (Indices{0, 4}));
  EXPECT_EQ(nsga2_survivors(points, 0), (Indices{}));
}

TEST(Nsga2Survivors, WithoutRewardItIsTheMostNovelFirst) {
  // All rewards 0: every front is one novelty level, as NS orders them.
  const Points points = {{0.3, 0}, {0.5, 0}, {0.3, 0}, {0.9, 0}, {0.5, 0}};
  EXPECT_EQ(non_dominated_fronts(points), (std::vector<Indices>{{3}, {1, 4}, {0, 2}}));
  EXPECT_EQ(nsga2_survivors(points, 4), (Indices{3, 1, 4, 0}));
}

TEST(Nsga2, WithoutRewardItIsNoveltySearchBitForBit) {
  // The toy task's only area is out of reach for these runs: no reward.
  auto run = [](Algorithm& algorithm, const PolicySet& population) {
    ToyTask task(4, {{5, 5, 0.01}});
    EvaluationBudget budget(task, 2345);
    algorithm.run(budget);
    std::vector<double> everything = population.outcomes.bd;
    for (const NamedArchive& archive : algorithm.archives())
      everything.insert(everything.end(), archive.policies->genomes.data(),
                        archive.policies->genomes.data() + archive.policies->size() * 4);
    return everything;
  };
  NoveltySearch ns(settings_with_seed(3), 4);
  Nsga2 nsga2(settings_with_seed(3), 4);
  EXPECT_EQ(run(ns, ns.population()), run(nsga2, nsga2.population()));
}

TEST(Nsga2, SurvivorsAreTheNonDominatedSortOfParentsAndOffspring) {
  // A wide reward area: plenty of rewarded candidates to sort against novelty.
  ToyTask task(4, {{0.8, 0.8, 0.3}});
  EvaluationBudget budget(task, 100000);
  Nsga2 nsga2(settings_with_seed(4), 4);
  nsga2.initialize(budget);
  std::size_t rewarded_survivors = 0;
  for (int generation = 0; generation < 5; ++generation) {
    const PolicySet parents = nsga2.population();
    const PolicySet archive_before = nsga2.archive();
    nsga2.step(budget);
    const PolicySet& offspring = nsga2.offspring();
    // (novelty, reward) of parents + offspring, novelty by brute force
    // against parents + offspring + archive.
    std::vector<double> reference = parents.outcomes.bd;
    reference.insert(reference.end(), offspring.outcomes.bd.begin(), offspring.outcomes.bd.end());
    reference.insert(reference.end(), archive_before.outcomes.bd.begin(), archive_before.outcomes.bd.end());
    Points objectives;
    std::vector<long> evaluation;
    for (std::size_t j = 0; j < parents.size() + offspring.size(); ++j) {
      const bool parent = j < parents.size();
      const PolicySet& from = parent ? parents : offspring;
      const std::size_t i = parent ? j : j - parents.size();
      objectives.push_back({brute_force_novelty_of_member(reference.data(), reference.size() / 2, 2, j),
                            from.outcomes.reward[i]});
      evaluation.push_back(from.evaluation[i]);
    }
    const Indices expected = nsga2_survivors(objectives, 100);
    const PolicySet& survivors = nsga2.population();
    ASSERT_EQ(survivors.size(), expected.size());
    for (std::size_t s = 0; s < survivors.size(); ++s) {
      EXPECT_EQ(survivors.evaluation[s], evaluation[expected[s]]);
      EXPECT_EQ(nsga2.population_novelty()[s], objectives[expected[s]][0]);
      rewarded_survivors += survivors.outcomes.reward[s] > 0;
    }
  }
  EXPECT_GT(rewarded_survivors, 0u);
}

TEST(Nsga2, SpendsExactlyTheBudgetAndIsRegistered) {
  ToyTask task;
  EvaluationBudget budget(task, 1234);
  auto nsga2 = find_algorithm("nsga2").make(settings_with_seed(1), PluginSettings{}, 4);
  nsga2->run(budget);
  EXPECT_EQ(budget.used(), 1234);
  ASSERT_EQ(nsga2->archives().size(), 1u);
  EXPECT_EQ(nsga2->archives()[0].name, "novelty_archive");
}

}  // namespace
}  // namespace serene

#include <gtest/gtest.h>

#include <algorithm>

#include "algorithms/novelty.hpp"
#include "algorithms/novelty_search.hpp"
#include "algorithms/random_search.hpp"
#include "algorithms/bindings/algorithm_binding.hpp"
#include "support/metered_budget.hpp"
#include "support/toy_task.hpp"
#include "tasks/redarm/redarm_evaluator.hpp"

namespace serene {
namespace {

using serene::testing::MeteredBudget;

using serene::testing::ToyTask;

TEST(EvaluationBudget, CountsEvaluationsAndRefusesOverruns) {
  ToyTask task;
  MeteredBudget metered_budget(task, 250, 100);
  EvaluationBudget& budget = metered_budget.budget;
  PolicySet batch(4);
  batch.genomes.resize(200, 4);
  budget.evaluate(batch);
  EXPECT_EQ(budget.used(), 200);
  EXPECT_EQ(batch.evaluation.front(), 0);
  EXPECT_EQ(batch.evaluation.back(), 199);
  ASSERT_EQ(metered_budget.log.rows().size(), 2u);  // rows fall at 100 and 200, inside the batch
  EXPECT_EQ(metered_budget.log.rows()[0].evaluations, 100);
  EXPECT_EQ(metered_budget.log.rows()[1].evaluations, 200);
  batch.genomes.resize(51, 4);
  EXPECT_THROW(budget.evaluate(batch), std::logic_error);
  batch.genomes.resize(1, 4);
  batch.genomes.row(0)[2] = std::nan("");
  EXPECT_THROW(budget.evaluate(batch), std::runtime_error);
  EXPECT_EQ(budget.used(), 200);
}

TEST(NoveltySearch, SpendsExactlyTheBudget) {
  for (long total : {50L, 100L, 101L, 1234L}) {
    ToyTask task;
    MeteredBudget metered_budget(task, total, 1000);
    EvaluationBudget& budget = metered_budget.budget;
    NoveltySearch ns(settings_with_seed(1), 4);
    ns.run(budget);
    metered_budget.log.finish();
    EXPECT_EQ(budget.used(), total);
    EXPECT_EQ(metered_budget.log.rows().back().evaluations, total);
  }
}

TEST(NoveltySearch, ArchiveGetsNqOffspringPerGeneration) {
  ToyTask task;
  MeteredBudget metered_budget(task, 100 + 7 * 200, 1000);
  EvaluationBudget& budget = metered_budget.budget;
  NoveltySearch ns(settings_with_seed(2), 4);
  ns.run(budget);
  EXPECT_EQ(ns.archive().size(), 7u * 5);
  EXPECT_EQ(ns.population().size(), 100u);
  // Archived policies are offspring: evaluated after the initial population.
  for (long e : ns.archive().evaluation) EXPECT_GE(e, 100);
}

TEST(NoveltySearch, SurvivorsAreTheMostNovelOfParentsAndOffspring) {
  ToyTask task;
  MeteredBudget metered_budget(task, 100000, 1000);
  EvaluationBudget& budget = metered_budget.budget;
  NoveltySearch ns(settings_with_seed(3), 4);
  ns.initialize(budget);
  for (int generation = 0; generation < 5; ++generation) {
    const PolicySet parents = ns.population();
    const PolicySet archive_before = ns.archive();
    ns.step(budget);
    const PolicySet& offspring = ns.offspring();
    std::vector<double> reference = parents.outcomes.bd;
    reference.insert(reference.end(), offspring.outcomes.bd.begin(), offspring.outcomes.bd.end());
    reference.insert(reference.end(), archive_before.outcomes.bd.begin(), archive_before.outcomes.bd.end());
    const std::size_t candidates = parents.size() + offspring.size();
    std::vector<double> novelty(candidates);
    std::vector<long> evaluation(parents.evaluation);
    evaluation.insert(evaluation.end(), offspring.evaluation.begin(), offspring.evaluation.end());
    for (std::size_t j = 0; j < candidates; ++j)
      novelty[j] = brute_force_novelty_of_member(reference.data(), reference.size() / 2, 2, j);
    // The survivors' recorded novelty is the brute-force one, and no rejected
    // candidate is more novel than the least novel survivor.
    double weakest_survivor = 1e300;
    std::vector<bool> survived(candidates, false);
    for (std::size_t s = 0; s < ns.population().size(); ++s) {
      const auto j = std::find(evaluation.begin(), evaluation.end(), ns.population().evaluation[s]) -
                     evaluation.begin();
      ASSERT_LT(static_cast<std::size_t>(j), candidates);
      EXPECT_EQ(ns.population_novelty()[s], novelty[j]);
      survived[j] = true;
      weakest_survivor = std::min(weakest_survivor, novelty[j]);
    }
    for (std::size_t j = 0; j < candidates; ++j)
      if (!survived[j]) {
        EXPECT_LE(novelty[j], weakest_survivor);
      }
  }
}

TEST(NoveltySearch, OneSeedFixesTheRun) {
  auto archive_of = [](std::uint64_t seed) {
    ToyTask task;
    MeteredBudget metered_budget(task, 3000);
    EvaluationBudget& budget = metered_budget.budget;
    NoveltySearch ns(settings_with_seed(seed), 4);
    ns.run(budget);
    return ns.archive().outcomes.bd;
  };
  EXPECT_EQ(archive_of(9), archive_of(9));
  EXPECT_NE(archive_of(9), archive_of(10));
}

TEST(NoveltySearch, ExploresTheArmBetterThanRandomSearch) {
  // docs/spec.md §6: NS covers far more of the arm's reachable space than random
  // genomes (at 5000 evaluations about 0.47 against 0.34).
  auto mean_coverage = [](const std::string& name) {
    double sum = 0;
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      redarm::RedarmSettings settings;
      settings.threads = 2;
      redarm::RedarmEvaluator arm(settings);
      MeteredBudget metered_budget(arm, 5000);
      EvaluationBudget& budget = metered_budget.budget;
      find_algorithm(name).make(settings_with_seed(seed), PluginSettings{}, arm.problem().genome_size)->run(budget);
      metered_budget.log.finish();
      sum += metered_budget.log.rows().back().coverage;
    }
    return sum / 3;
  };
  EXPECT_GT(mean_coverage("ns"), 1.2 * mean_coverage("rnd"));
}

TEST(NoveltySearch, OneAndTwoThreadsGiveTheSameArmRun) {
  auto run = [](int threads) {
    redarm::RedarmSettings settings;
    settings.threads = threads;
    redarm::RedarmEvaluator arm(settings);
    MeteredBudget metered_budget(arm, 1500);
    EvaluationBudget& budget = metered_budget.budget;
    NoveltySearch ns(settings_with_seed(5), arm.problem().genome_size);
    ns.run(budget);
    metered_budget.log.finish();
    std::vector<double> everything(ns.archive().genomes.data(),
                                   ns.archive().genomes.data() + ns.archive().genomes.rows() * 228);
    everything.insert(everything.end(), ns.population().outcomes.bd.begin(), ns.population().outcomes.bd.end());
    for (const MetricsRow& row : metered_budget.log.rows()) everything.push_back(row.coverage);
    return everything;
  };
  EXPECT_EQ(run(1), run(2));
}

TEST(RandomSearch, FreshStandardNormalGenomesEveryGeneration) {
  ToyTask task(50);
  MeteredBudget metered_budget(task, 1000);
  EvaluationBudget& budget = metered_budget.budget;
  RandomSearch rnd(settings_with_seed(6), 50);
  rnd.run(budget);
  EXPECT_EQ(budget.used(), 1000);
  EXPECT_EQ(rnd.archive().size(), 10u * 5);
  double sum = 0, squares = 0;
  const auto& genes = rnd.archive().genomes;
  const std::size_t n = genes.rows() * genes.genome_size();
  for (std::size_t g = 0; g < n; ++g) {
    sum += genes.data()[g];
    squares += genes.data()[g] * genes.data()[g];
  }
  EXPECT_NEAR(sum / n, 0.0, 0.1);
  EXPECT_NEAR(squares / n, 1.0, 0.1);
}

TEST(Registry, KnowsNsAndRndAndNamesTheChoicesOtherwise) {
  EXPECT_NE(find_algorithm("ns").make(settings_with_seed(1), PluginSettings{}, 4), nullptr);
  EXPECT_NE(find_algorithm("rnd").make(settings_with_seed(1), PluginSettings{}, 4), nullptr);
  try {
    find_algorithm("nope").make(settings_with_seed(1), PluginSettings{}, 4);
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("ns, rnd"), std::string::npos);
  }
}

}  // namespace
}  // namespace serene

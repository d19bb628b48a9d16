// SERENE's meta-scheduler on the toy task and the arm: NS when no reward
// exists, the accounting of its phases, the budget, terminations and
// determinism.
#include <gtest/gtest.h>

#include <numeric>

#include "algorithms/novelty_search.hpp"
#include "algorithms/serene.hpp"
#include "support/metered_budget.hpp"
#include "support/toy_task.hpp"
#include "tasks/redarm/redarm_evaluator.hpp"

namespace serene {
namespace {

using serene::testing::MeteredBudget;

using serene::testing::ToyTask;

// A small reward area at the right edge of the toy's BD square, which NS
// reaches only after exploring for a while (seed 4: first reward at
// evaluation 4627, in the fifth chunk).
ToyTask edge_reward_task() { return ToyTask(4, {{0.93, 0.5, 0.03}}); }

std::vector<double> flat(const PolicySet& policies) {
  std::vector<double> values(policies.genomes.data(),
                             policies.genomes.data() + policies.genomes.rows() * policies.genome_size());
  values.insert(values.end(), policies.outcomes.bd.begin(), policies.outcomes.bd.end());
  values.insert(values.end(), policies.evaluation.begin(), policies.evaluation.end());
  return values;
}

TEST(SereneScheduler, WithoutRewardItIsNoveltySearchBitForBit) {
  ToyTask unreachable(4, {{2.0, 2.0, 0.05}});  // outside the BD square
  const long total = 12345;
  MeteredBudget metered_ns_budget(unreachable, total);
  EvaluationBudget& ns_budget = metered_ns_budget.budget;
  NoveltySearch ns(settings_with_seed(7), 4);
  ns.run(ns_budget);
  metered_ns_budget.log.finish();
  MeteredBudget metered_serene_budget(unreachable, total);
  EvaluationBudget& serene_budget = metered_serene_budget.budget;
  Serene serene(settings_with_seed(7), SereneSettings{}, 4);
  serene.run(serene_budget);
  metered_serene_budget.log.finish();

  EXPECT_EQ(flat(serene.novelty_search().archive()), flat(ns.archive()));
  EXPECT_EQ(flat(serene.novelty_search().population()), flat(ns.population()));
  EXPECT_EQ(serene.novelty_search().population_novelty(), ns.population_novelty());
  ASSERT_EQ(metered_serene_budget.log.rows().size(), metered_ns_budget.log.rows().size());
  for (std::size_t r = 0; r < metered_ns_budget.log.rows().size(); ++r) {
    EXPECT_EQ(metered_serene_budget.log.rows()[r].coverage, metered_ns_budget.log.rows()[r].coverage);
    EXPECT_EQ(metered_serene_budget.log.rows()[r].uniformity, metered_ns_budget.log.rows()[r].uniformity);
  }
  EXPECT_EQ(serene.reward_archive().size(), 0u);
  EXPECT_TRUE(serene.emitter_records().empty());
  for (const PhaseRecord& phase : serene.phases()) EXPECT_EQ(phase.phase, SerenePhase::exploration);
  EXPECT_EQ(metered_serene_budget.log.rows().back().evals_phase, (std::vector<long>{total, 0, 0}));
}

TEST(SereneScheduler, ExploitsOnlyAfterTheFirstRewardAndAccountsForEveryEvaluation) {
  ToyTask task = edge_reward_task();
  const long total = 20000, chunk = 1000;
  MeteredBudget metered_budget(task, total);
  EvaluationBudget& budget = metered_budget.budget;
  Serene serene(settings_with_seed(4), SereneSettings{}, 4);
  serene.run(budget);
  metered_budget.log.finish();
  ASSERT_GT(serene.reward_archive().size(), 0u);
  const long first_reward = serene.reward_archive().evaluation.front();
  ASSERT_GT(first_reward, 2 * chunk);  // several exploration chunks came first

  const std::vector<PhaseRecord>& phases = serene.phases();
  long next = 0;
  std::vector<long> per_phase(3, 0);
  for (std::size_t p = 0; p < phases.size(); ++p) {
    const PhaseRecord& phase = phases[p];
    EXPECT_EQ(phase.first_evaluation, next);  // contiguous
    next += phase.evaluations;
    per_phase[static_cast<std::size_t>(phase.phase)] += phase.evaluations;
    const bool last = p + 1 == phases.size();
    switch (phase.phase) {
      case SerenePhase::exploration:
        // Whole NS generations of 200 (the first one starts with the 100 initial genomes).
        if (!last) {
          EXPECT_GE(phase.evaluations, chunk);
        }
        EXPECT_LT(phase.evaluations, chunk + 200);
        break;
      case SerenePhase::bootstrap:
        EXPECT_GT(phase.first_evaluation, first_reward);
        ASSERT_GT(p, 0u);
        EXPECT_EQ(phases[p - 1].phase, SerenePhase::exploration);
        EXPECT_EQ(phase.evaluations % 66, 0);
        EXPECT_LT(phase.evaluations, chunk / 3 + 66);
        if (!last) {
          ASSERT_EQ(phases[p + 1].phase, SerenePhase::emitter);
          // One exploitation chunk, its last emitter step may end past it.
          EXPECT_LT(phase.evaluations + phases[p + 1].evaluations, chunk + 12);
        }
        break;
      case SerenePhase::emitter:
        ASSERT_GT(p, 0u);
        EXPECT_EQ(phases[p - 1].phase, SerenePhase::bootstrap);
        break;
    }
  }
  EXPECT_EQ(next, total);
  EXPECT_EQ(budget.used(), total);
  EXPECT_EQ(metered_budget.log.rows().back().evals_phase, per_phase);
  EXPECT_EQ(std::accumulate(per_phase.begin(), per_phase.end(), 0L), total);
  // The first exploitation follows the exploration chunk that met the first reward.
  const auto first_bootstrap = std::find_if(phases.begin(), phases.end(),
                                            [](const PhaseRecord& p) { return p.phase == SerenePhase::bootstrap; });
  ASSERT_NE(first_bootstrap, phases.end());
  const PhaseRecord& before = *(first_bootstrap - 1);
  EXPECT_LE(before.first_evaluation, first_reward);
  EXPECT_GT(before.first_evaluation + before.evaluations, first_reward);
  EXPECT_GT(per_phase[2], 0);
}

TEST(SereneScheduler, SpendsExactlyTheBudget) {
  for (std::size_t parallel : {std::size_t{1}, std::size_t{4}}) {
    for (long total : {150L, 1066L, 1400L, 4321L, 20000L}) {
      SCOPED_TRACE(std::to_string(parallel) + " emitters at a time, budget " + std::to_string(total));
      ToyTask task(4, {{0.95, 0.5, 0.03}});
      MeteredBudget metered_budget(task, total);
      EvaluationBudget& budget = metered_budget.budget;
      SereneSettings settings;
      settings.parallel_emitters = parallel;
      Serene serene(settings_with_seed(3), settings, 4);
      serene.run(budget);
      metered_budget.log.finish();
      EXPECT_EQ(budget.used(), total);
      EXPECT_EQ(metered_budget.log.rows().back().evaluations, total);
      long spent = 0;
      for (const PhaseRecord& phase : serene.phases()) spent += phase.evaluations;
      EXPECT_EQ(spent, total);
    }
  }
}

TEST(SereneScheduler, StagnatedEmittersHandTheirNoveltySampleToTheArchive) {
  ToyTask task = edge_reward_task();
  MeteredBudget metered_budget(task, 20000);
  EvaluationBudget& budget = metered_budget.budget;
  Serene serene(settings_with_seed(4), SereneSettings{}, 4);
  serene.run(budget);
  const std::size_t window = 120 + 20 * 4 / 6;
  long sampled = 0, terminated = 0;
  for (const EmitterRecord& emitter : serene.emitter_records()) {
    if (emitter.stage != EmitterStage::terminated) continue;
    ++terminated;
    EXPECT_GT(emitter.generations, static_cast<long>(window));
    sampled += std::min<long>(5, emitter.novelty_candidates);
  }
  ASSERT_GT(terminated, 0);
  // Archived policies evaluated in an emitter phase came from those samples.
  long from_emitters = 0;
  for (long evaluation : serene.novelty_search().archive().evaluation)
    for (const PhaseRecord& phase : serene.phases())
      from_emitters += phase.phase == SerenePhase::emitter && evaluation >= phase.first_evaluation &&
                       evaluation < phase.first_evaluation + phase.evaluations;
  EXPECT_EQ(from_emitters, sampled);
}

TEST(SereneScheduler, OneSeedFixesTheRunAndTheExclusionRuleMatters) {
  auto run = [](std::uint64_t seed, NoveltyExclusion exclusion) {
    ToyTask task(4, {{0.95, 0.5, 0.03}});
    MeteredBudget metered_budget(task, 15000);
    EvaluationBudget& budget = metered_budget.budget;
    SereneSettings settings;
    settings.novelty_exclusion = exclusion;
    Serene serene(settings_with_seed(seed), settings, 4);
    serene.run(budget);
    std::vector<double> result = flat(serene.reward_archive());
    for (const EmitterRecord& e : serene.emitter_records()) result.push_back(e.novelty_candidates);
    return result;
  };
  EXPECT_EQ(run(3, NoveltyExclusion::identity), run(3, NoveltyExclusion::identity));
  EXPECT_NE(run(3, NoveltyExclusion::identity), run(4, NoveltyExclusion::identity));
  EXPECT_NE(run(3, NoveltyExclusion::identity), run(3, NoveltyExclusion::nearest));
}

TEST(SereneScheduler, OneAndTwoThreadsGiveTheSameArmRun) {
  auto run = [](int threads, std::size_t parallel_emitters) {
    redarm::RedarmSettings settings;
    settings.threads = threads;
    redarm::RedarmEvaluator arm(settings);
    MeteredBudget metered_budget(arm, 3000);
    EvaluationBudget& budget = metered_budget.budget;  // seed 1 meets its first reward at evaluation 1903
    SereneSettings serene_settings;
    serene_settings.parallel_emitters = parallel_emitters;
    Serene serene(settings_with_seed(1), serene_settings, arm.problem().genome_size);
    serene.run(budget);
    metered_budget.log.finish();
    std::vector<double> everything = flat(serene.reward_archive());
    const std::vector<double> archive = flat(serene.novelty_search().archive());
    everything.insert(everything.end(), archive.begin(), archive.end());
    for (const MetricsRow& row : metered_budget.log.rows()) everything.push_back(row.coverage);
    return std::make_pair(everything, serene.tables().front().rows);
  };
  for (std::size_t parallel_emitters : {std::size_t{1}, std::size_t{4}}) {
    SCOPED_TRACE(parallel_emitters);
    const auto one = run(1, parallel_emitters), two = run(2, parallel_emitters);
    EXPECT_EQ(one.first, two.first);
    EXPECT_EQ(one.second, two.second);
    EXPECT_FALSE(one.second.empty());  // emitters ran
  }
}

}  // namespace
}  // namespace serene

// SERENE's rules where the paper and the released code read differently, or
// where ours did: each one on a hand-computed case (docs/spec.md §4).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>

#include "algorithms/emitter.hpp"
#include "algorithms/novelty_search.hpp"
#include "algorithms/serene.hpp"
#include "support/emitter_generation.hpp"
#include "support/toy_task.hpp"

namespace serene {
namespace {

constexpr std::size_t kGenes = 2;

// Evaluation i of the task (counted from 0) gets reward reward_of(i), every
// BD is (0.5, 0.5): rewards scripted in evaluation order.
class ScriptedTask : public BatchEvaluator {
 public:
  explicit ScriptedTask(std::function<double(long)> reward_of) : reward_of_(std::move(reward_of)) {
    problem_.genome_size = kGenes;
    problem_.reward_areas = 1;
  }
  const ProblemInfo& problem() const override { return problem_; }
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override {
    out.resize(genomes.rows(), 0);
    for (std::size_t i = 0; i < genomes.rows(); ++i) {
      out.bd[2 * i] = out.bd[2 * i + 1] = 0.5;
      out.reward[i] = reward_of_(next_++);
      out.area[i] = 0;
    }
  }

 private:
  ProblemInfo problem_;
  std::function<double(long)> reward_of_;
  long next_ = 0;
};

// Evaluation 0: the ancestor.
PolicySet evaluated_ancestor(EvaluationBudget& budget) {
  PolicySet ancestor(kGenes);
  ancestor.genomes.resize(1, kGenes);
  std::fill(ancestor.genomes.row(0), ancestor.genomes.row(0) + kGenes, 0.0);
  budget.evaluate(ancestor);
  return ancestor;
}

EmitterSettings settings_with(int bootstrap_generations, ImprovementBaseline baseline = ImprovementBaseline::phase) {
  EmitterSettings settings;  // M_E = 6, m = 2
  settings.bootstrap_generations = bootstrap_generations;
  settings.stagnation_window = 40;
  settings.improvement_baseline = baseline;
  return settings;
}

const auto kNeverNovel = [](const double*) { return 0.0; };

// An emitter whose ancestor is evaluation 0 of a scripted task, bootstrapped.
struct BootstrappedEmitter {
  BootstrappedEmitter(std::function<double(long)> reward_of, const EmitterSettings& settings, long evaluations)
      : task(std::move(reward_of)),
        budget(task, evaluations),
        emitter(0, evaluated_ancestor(budget), 0, 0.1, settings) {
    emitter.bootstrap(random, budget, reward_archive);
  }
  void steps(int count) {
    for (int s = 0; s < count; ++s) testing::run_emitter_generation(emitter, random, budget, reward_archive, kNeverNovel);
  }

  ScriptedTask task;
  EvaluationBudget budget;
  Emitter emitter;
  Random random{1};
  PolicySet reward_archive{kGenes};
};

TEST(EmitterBootstrap, PoliciesBeatingTheBestSoFarJoinTheRewardArchive) {
  // lambda = 2: the initial population (evaluations 1-6), then 12 children
  // (7-18). The ancestor's 0.5 is the best so far for the first; the
  // initial population's 0.7 for the children. Ties do not beat it.
  const std::vector<double> rewards = {0.5,                                       // ancestor
                                       0.4, 0.6, 0.7, 0.3, 0.5, 0.55,             // initial population
                                       0.65, 0.8, 0.7, 0.9, 0.1, 0.1, 0.1, 0.1,   // children
                                       0.1, 0.1, 0.1, 0.1};
  BootstrappedEmitter run([&](long i) { return rewards.at(i); }, settings_with(2), 19);
  EXPECT_EQ(run.reward_archive.evaluation, (std::vector<long>{2, 3, 6, 8, 10}));
  EXPECT_EQ(run.emitter.best_reward(), 0.9);
}

TEST(EmitterStagnation, ReadsThePopulationsRewardsNotTheBestChild) {
  // The first initial member (evaluation 1) scores 100, every other
  // evaluation i scores 0.01 i: children keep rising, each generation's best
  // child higher than the last, but none reaches 100. The population keeps
  // the 100 for good, so from the first generation the window holds, the max
  // of its first 20 generations ties with that of its last 20: stagnated. The
  // best children (rising) would have gone on.
  BootstrappedEmitter run([](long i) { return i == 1 ? 100.0 : 0.01 * static_cast<double>(i); }, settings_with(6),
                          10000);
  Emitter& emitter = run.emitter;
  ASSERT_EQ(emitter.stage(), EmitterStage::buffered);
  emitter.pick(0.0);
  // 6 bootstrap generations + 34 steps = 40 = B: not judged yet.
  run.steps(34);
  EXPECT_FALSE(emitter.stagnated());
  auto best_of = [](const PolicySet& policies) {
    return *std::max_element(policies.outcomes.reward.begin(), policies.outcomes.reward.end());
  };
  const double best_child_before = best_of(emitter.offspring());
  run.steps(1);
  EXPECT_GT(best_of(emitter.offspring()), best_child_before);
  EXPECT_EQ(best_of(emitter.population()), 100.0);
  EXPECT_TRUE(emitter.stagnated());
}

// Evaluation i scores 1 + i: every child beats every member, so generation
// g's population is its last 6 evaluations, of mean reward 12 g + 4.5 (the
// initial population, evaluations 1-6: 4.5 too).
double rising(long i) { return 1.0 + static_cast<double>(i); }

double improvement_after(ImprovementBaseline baseline, int first_steps, int second_steps) {
  BootstrappedEmitter run(rising, settings_with(6, baseline), 10000);
  // Generations 0-5: (mean of 3-5) - (mean of 0-2) = 12 * 3.
  EXPECT_DOUBLE_EQ(run.emitter.record().bootstrap_improvement, 36.0);
  for (int steps : {first_steps, second_steps}) {
    if (steps == 0) break;
    run.emitter.begin_phase();
    run.emitter.pick(0.0);
    run.steps(steps);
    run.emitter.pause();
  }
  return run.emitter.improvement();
}

TEST(EmitterImprovement, PhaseBaselineIsTheGenerationThePhaseBeganWith) {
  // The phase begins at generation 5, 6 steps run (6-11): 7 generations,
  // lambda/2 = 3 on each side, (mean of 9-11) - (mean of 5-7) = 12 * 4.
  EXPECT_DOUBLE_EQ(improvement_after(ImprovementBaseline::phase, 6, 0), 48.0);
  // A second phase from generation 11, 2 steps: 1 on each side, 13 - 11.
  EXPECT_DOUBLE_EQ(improvement_after(ImprovementBaseline::phase, 6, 2), 24.0);
}

TEST(EmitterImprovement, BirthBaselineIsTheEmittersFirstGenerations) {
  // (mean of 9-11) - (mean of 0-2) = 12 * 9, then (mean of 11-13) - (mean of 0-2).
  EXPECT_DOUBLE_EQ(improvement_after(ImprovementBaseline::birth, 6, 0), 108.0);
  EXPECT_DOUBLE_EQ(improvement_after(ImprovementBaseline::birth, 6, 2), 132.0);
}

// Evaluations of the first bootstrap phase of a SERENE run where every
// policy is rewarded, so candidates never run short.
long first_bootstrap_evaluations(long chunk, int emitter_population, int generations, BootstrapRule rule) {
  testing::ToyTask task(4, {{0.5, 0.5, 1.0}});
  EvaluationBudget budget(task, 6000);
  SereneSettings settings;
  settings.chunk = chunk;
  settings.emitter_population = emitter_population;
  settings.bootstrap_generations = generations;
  settings.bootstrap_rule = rule;
  Serene serene(settings_with_seed(5), settings, 4);
  serene.run(budget);
  for (const PhaseRecord& phase : serene.phases())
    if (phase.phase == SerenePhase::bootstrap) return phase.evaluations;
  return -1;
}

TEST(SereneBootstrapRule, PaperRunsBootstrapsWithinTheFirstThirdOfTheChunk) {
  // A bootstrap starts while less than K/3 has been spent on bootstraps.
  // K = 1000, 66 each: 0, 66, ..., 330 < 333: 6 of them.
  EXPECT_EQ(first_bootstrap_evaluations(1000, 6, 6, BootstrapRule::paper), 6 * 66);
  // K = 300, 66 each: 0, 66 < 100: 2.
  EXPECT_EQ(first_bootstrap_evaluations(300, 6, 6, BootstrapRule::paper), 2 * 66);
  // K = 100, M_E = 4 and lambda = 3: 4 + 2 * 2 * 4 = 20 each; 0, 20 < 33: 2.
  EXPECT_EQ(first_bootstrap_evaluations(100, 4, 3, BootstrapRule::paper), 2 * 20);
}

TEST(SereneBootstrapRule, ReleasedRunsBootstrapsWhileMoreThanAThirdIsLeft) {
  // A bootstrap starts while more than K/3 of the chunk is left.
  // K = 1000: 1000 - 660 = 340 > 333 still starts one, 1000 - 726 does not: 11.
  EXPECT_EQ(first_bootstrap_evaluations(1000, 6, 6, BootstrapRule::released), 11 * 66);
  // K = 300: left 300, 234, 168, 102 > 100: 4.
  EXPECT_EQ(first_bootstrap_evaluations(300, 6, 6, BootstrapRule::released), 4 * 66);
  // K = 100, 20 each: left 100, 80, 60, 40 > 33: 4.
  EXPECT_EQ(first_bootstrap_evaluations(100, 4, 3, BootstrapRule::released), 4 * 20);
}

// A small reward area at the right edge of the toy's BD square (seed 4:
// first reward at evaluation 4627, in the fifth exploration chunk).
testing::ToyTask edge_reward_task() { return testing::ToyTask(4, {{0.93, 0.5, 0.03}}); }

double distance(const double* a, const double* b) {
  double sum = 0.0;
  for (std::size_t g = 0; g < 4; ++g) sum += (a[g] - b[g]) * (a[g] - b[g]);
  return std::sqrt(sum);
}

TEST(SereneEmitterSigma, AtDiscoveryIsMeasuredAgainstTheGenerationThatFoundTheAncestor) {
  // Until its first reward SERENE is NS draw for draw: NS alone, step by
  // step, shows the generation that found it, its parents and offspring.
  testing::ToyTask task = edge_reward_task();
  EvaluationBudget ns_budget(task, 100000);
  NoveltySearch ns(settings_with_seed(4), 4);
  ns.initialize(ns_budget);
  auto rewarded = [](const PolicySet& policies) {
    return std::any_of(policies.outcomes.reward.begin(), policies.outcomes.reward.end(),
                       [](double r) { return r > 0; });
  };
  ASSERT_FALSE(rewarded(ns.population()));
  while (!rewarded(ns.offspring())) ns.step(ns_budget);
  // sigma_i of each rewarded offspring: min distance to the others of
  // parents + offspring, over 3.
  std::map<long, double> expected;
  const PolicySet& offspring = ns.offspring();
  for (std::size_t i = 0; i < offspring.size(); ++i) {
    if (!(offspring.outcomes.reward[i] > 0)) continue;
    double nearest = std::numeric_limits<double>::infinity();
    for (const PolicySet* policies : {&ns.parents(), &ns.offspring()})
      for (std::size_t j = 0; j < policies->size(); ++j)
        if (policies->evaluation[j] != offspring.evaluation[i])
          nearest = std::min(nearest, distance(offspring.genomes.row(i), policies->genomes.row(j)));
    expected[offspring.evaluation[i]] = nearest / 3;
  }
  ASSERT_FALSE(expected.empty());

  auto sigmas = [](EmitterSigmaAt at) {
    testing::ToyTask task = edge_reward_task();
    EvaluationBudget budget(task, 8000);
    SereneSettings settings;
    settings.emitter_sigma_at = at;
    Serene serene(settings_with_seed(4), settings, 4);
    serene.run(budget);
    std::map<long, double> by_ancestor;  // of the first exploitation phase's emitters
    for (const EmitterRecord& e : serene.emitter_records())
      if (e.id < 6) by_ancestor[e.ancestor_evaluation] = e.sigma;
    return by_ancestor;
  };
  const std::map<long, double> at_discovery = sigmas(EmitterSigmaAt::discovery);
  const std::map<long, double> at_bootstrap = sigmas(EmitterSigmaAt::bootstrap);
  int checked = 0;
  for (const auto& [evaluation, sigma] : expected) {
    if (!at_discovery.count(evaluation)) continue;
    ++checked;
    EXPECT_DOUBLE_EQ(at_discovery.at(evaluation), sigma) << evaluation;
    // NS moved on before the bootstrap: its population then is another.
    EXPECT_NE(at_bootstrap.at(evaluation), sigma) << evaluation;
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace serene

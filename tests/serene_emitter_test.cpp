// One emitter's life cycle on the toy task: bootstrap, promotion or discard,
// the elitist step and what it hands to the archives.
#include <gtest/gtest.h>

#include <algorithm>

#include "algorithms/emitter.hpp"
#include "support/emitter_generation.hpp"
#include "support/toy_task.hpp"

namespace serene {
namespace {

using serene::testing::run_emitter_generation;
using serene::testing::ToyTask;

constexpr std::size_t kGenes = 4;

// Reward 1 - 2 d over the whole middle of the BD square: smooth, so an emitter improves.
ToyTask wide_reward_task() { return ToyTask(kGenes, {{0.5, 0.5, 0.5}}); }

// One evaluated policy with every gene `gene`.
PolicySet ancestor_at(double gene, EvaluationBudget& budget) {
  PolicySet ancestor(kGenes);
  ancestor.genomes.resize(1, kGenes);
  std::fill(ancestor.genomes.row(0), ancestor.genomes.row(0) + kGenes, gene);
  budget.evaluate(ancestor);
  return ancestor;
}

EmitterSettings small_settings() {
  EmitterSettings settings;
  settings.stagnation_window = 40;
  return settings;
}

TEST(Emitter, BootstrapRunsLambdaGenerationsOf66EvaluationsAndPromotes) {
  ToyTask task = wide_reward_task();
  EvaluationBudget budget(task, 10000);
  const PolicySet ancestor = ancestor_at(0.8, budget);  // reward about 0.06
  ASSERT_GT(ancestor.outcomes.reward[0], 0.0);
  Emitter emitter(3, ancestor, 0, 0.3, small_settings());
  EXPECT_EQ(bootstrap_evaluations(small_settings()), 66);
  Random random(1);
  PolicySet reward_archive(kGenes);
  emitter.bootstrap(random, budget, reward_archive);
  EXPECT_EQ(budget.used(), 1 + 66);
  EXPECT_EQ(emitter.record().evaluations, 66);
  EXPECT_EQ(emitter.record().generations, 6);
  EXPECT_EQ(emitter.population().size(), 6u);
  EXPECT_GT(emitter.record().bootstrap_improvement, 0.0);
  EXPECT_EQ(emitter.stage(), EmitterStage::buffered);
  EXPECT_EQ(emitter.record().ancestor_evaluation, 0);
  EXPECT_EQ(emitter.record().area, 0);
  EXPECT_GE(emitter.best_reward(), ancestor.outcomes.reward[0]);
}

TEST(Emitter, NoImprovementIsDiscardedAndCannotRun) {
  ToyTask task = wide_reward_task();
  EvaluationBudget budget(task, 10000);
  const PolicySet ancestor = ancestor_at(3.0, budget);  // far outside the area: every reward is 0
  Emitter emitter(0, ancestor, 0, 0.01, small_settings());
  Random random(2);
  PolicySet reward_archive(kGenes);
  emitter.bootstrap(random, budget, reward_archive);
  EXPECT_EQ(emitter.record().bootstrap_improvement, 0.0);
  EXPECT_EQ(emitter.stage(), EmitterStage::discarded);
  EXPECT_EQ(emitter_ending(emitter.stage()), "discarded_at_bootstrap");
  EXPECT_THROW(emitter.pick(0.0), std::logic_error);
  EXPECT_THROW(emitter.bootstrap(random, budget, reward_archive), std::logic_error);
  EXPECT_EQ(reward_archive.size(), 0u);
}

TEST(Emitter, BootstrapNeedsItsWholeBudget) {
  ToyTask task = wide_reward_task();
  EvaluationBudget budget(task, 66);
  const PolicySet ancestor = ancestor_at(0.8, budget);
  Emitter emitter(0, ancestor, 0, 0.3, small_settings());
  Random random(3);
  PolicySet reward_archive(kGenes);
  EXPECT_THROW(emitter.bootstrap(random, budget, reward_archive), std::logic_error);
  EXPECT_EQ(budget.used(), 1);
}

TEST(Emitter, StepKeepsTheBestAndFeedsTheArchives) {
  ToyTask task = wide_reward_task();
  EvaluationBudget budget(task, 100000);
  const PolicySet ancestor = ancestor_at(0.8, budget);
  const double eta = 0.6;
  Emitter emitter(0, ancestor, 0, 0.3, small_settings());
  Random random(4);
  PolicySet reward_archive(kGenes);
  emitter.bootstrap(random, budget, reward_archive);
  ASSERT_EQ(emitter.stage(), EmitterStage::buffered);
  EXPECT_THROW(emitter.draw_children(random, budget.remaining()), std::logic_error);  // not picked yet
  emitter.pick(eta);
  EXPECT_EQ(emitter.record().ancestor_novelty, eta);

  const auto novelty = [](const double* bd) { return bd[0]; };  // "novel" = far to the right
  long more_novel = 0;
  for (int generation = 0; generation < 30; ++generation) {
    const PolicySet parents = emitter.population();
    const double best_before = emitter.best_reward();
    const std::size_t archived_before = reward_archive.size();
    run_emitter_generation(emitter, random, budget, reward_archive, novelty);
    const PolicySet& children = emitter.offspring();
    ASSERT_EQ(children.size(), 12u);
    // Exactly the children that beat the best so far join the reward archive.
    std::vector<long> beating;
    for (std::size_t c = 0; c < children.size(); ++c) {
      if (children.outcomes.reward[c] > best_before) beating.push_back(children.evaluation[c]);
      more_novel += novelty(children.bd(c)) > eta;
    }
    const std::vector<long> archived(reward_archive.evaluation.begin() + archived_before, reward_archive.evaluation.end());
    EXPECT_EQ(archived, beating);
    // Survivors: the 6 best rewards of parents and children.
    std::vector<double> all = parents.outcomes.reward;
    all.insert(all.end(), children.outcomes.reward.begin(), children.outcomes.reward.end());
    std::sort(all.rbegin(), all.rend());
    std::vector<double> survivors = emitter.population().outcomes.reward;
    std::sort(survivors.rbegin(), survivors.rend());
    EXPECT_EQ(survivors, std::vector<double>(all.begin(), all.begin() + 6));
  }
  EXPECT_GT(reward_archive.size(), 0u);
  EXPECT_EQ(emitter.record().novelty_candidates, more_novel);
  EXPECT_EQ(emitter.record().generations, 36);
  EXPECT_EQ(emitter.record().evaluations, 66 + 30 * 12);

  emitter.pause();
  EXPECT_EQ(emitter.stage(), EmitterStage::buffered);
  EXPECT_THROW(emitter.terminate(), std::logic_error);
  emitter.pick(eta);
  // N_Q = 5 of the candidates, each more novel than the ancestor.
  const PolicySet& samples = emitter.terminate();
  EXPECT_EQ(static_cast<long>(samples.size()), std::min<long>(5, more_novel));
  for (std::size_t s = 0; s < samples.size(); ++s) EXPECT_GT(novelty(samples.bd(s)), eta);
  EXPECT_EQ(emitter_ending(emitter.stage()), "terminated_stagnation");
}

// Children of a running emitter are parent + s z with z the random source's
// normals: s = sigma_i per gene, or sigma_i / sqrt(n) = 0.3 / 2 with
// --emitter-sigma-scale distance on these 4 genes. The emitter log keeps sigma_i.
TEST(Emitter, MutationScaleIsSigmaPerGeneOrSigmaOverRootN) {
  for (const auto& [scale, per_gene] :
       {std::pair{EmitterSigmaScale::per_gene, 0.3}, std::pair{EmitterSigmaScale::distance, 0.15}}) {
    SCOPED_TRACE(per_gene);
    ToyTask task = wide_reward_task();
    EvaluationBudget budget(task, 10000);
    const PolicySet ancestor = ancestor_at(0.8, budget);
    EmitterSettings settings = small_settings();
    settings.sigma_scale = scale;
    Emitter emitter(0, ancestor, 0, 0.3, settings);
    Random random(4);
    PolicySet reward_archive(kGenes);
    emitter.bootstrap(random, budget, reward_archive);
    ASSERT_EQ(emitter.stage(), EmitterStage::buffered);
    emitter.pick(0.0);
    Random normals = random;
    const std::size_t drawn = emitter.draw_children(random, budget.remaining());
    ASSERT_EQ(drawn, 12u);
    const GenomeMatrix& parents = emitter.population().genomes;
    const GenomeMatrix& children = emitter.offspring().genomes;
    for (std::size_t c = 0; c < drawn; ++c)
      for (std::size_t g = 0; g < kGenes; ++g)
        EXPECT_EQ(children.row(c)[g], parents.row(c / 2)[g] + per_gene * normals.normal()) << c << " " << g;
    EXPECT_EQ(emitter.record().sigma, 0.3);
  }
}

TEST(Emitter, NoveltySampleIsUniformOverTheCandidates) {
  // With 3 of 12 children offered per step over many steps, every sampled
  // candidate is equally likely: the sample's mean evaluation index sits in
  // the middle of the candidates' range.
  ToyTask task = wide_reward_task();
  double position_sum = 0;
  int samples_taken = 0;
  for (int run = 0; run < 40; ++run) {
    EvaluationBudget budget(task, 100000);
    const PolicySet ancestor = ancestor_at(0.8, budget);
    Emitter emitter(0, ancestor, 0, 0.3, small_settings());
    Random random(100 + run);
    PolicySet rewards(kGenes);
    emitter.bootstrap(random, budget, rewards);
    if (emitter.stage() != EmitterStage::buffered) continue;
    emitter.pick(0.0);
    long first = -1, last = -1;
    for (int generation = 0; generation < 50; ++generation) {
      const long next = budget.used();
      // Children 0, 4 and 8 of each step are the candidates.
      run_emitter_generation(emitter, random, budget, rewards, [index = next](const double*) mutable { return index++ % 4 == 0 ? 1.0 : 0.0; });
      if (first < 0) first = next;
      last = budget.used() - 1;
    }
    const PolicySet& samples = emitter.terminate();
    ASSERT_EQ(samples.size(), 5u);
    for (long e : samples.evaluation) position_sum += static_cast<double>(e - first) / (last - first);
    samples_taken += 5;
  }
  ASSERT_GT(samples_taken, 100);
  EXPECT_NEAR(position_sum / samples_taken, 0.5, 0.06);
}

}  // namespace
}  // namespace serene

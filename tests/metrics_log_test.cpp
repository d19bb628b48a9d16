// The paper's readings in the metrics log (docs/spec.md §5): max reward over
// the algorithm's archives as they stand at each row, beside the max over
// every evaluation, and coverage over the exploration phase alone.
#include <gtest/gtest.h>

#include <vector>

#include "experiment/metrics/metrics_log.hpp"

namespace serene {
namespace {

// Genes are the outcome: (bd_x, bd_y, reward, area).
class GeneTask : public BatchEvaluator {
 public:
  GeneTask() {
    problem_.genome_size = 4;
    problem_.reward_areas = 2;
  }
  const ProblemInfo& problem() const override { return problem_; }
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override {
    out.resize(genomes.rows(), 0);
    for (std::size_t i = 0; i < genomes.rows(); ++i) {
      const double* g = genomes.row(i);
      out.bd[2 * i] = g[0];
      out.bd[2 * i + 1] = g[1];
      out.reward[i] = g[2];
      out.area[i] = static_cast<int>(g[3]);
    }
  }

 private:
  ProblemInfo problem_;
};

using Batch = std::vector<std::vector<double>>;  // genomes

// Evaluates its batches in turn and keeps only the first policy of each in
// its archive. With `phases`, it declares exploration and emitter phases and
// evaluates every batch after the first in the emitter phase.
class KeepsFirstOfEachBatch : public Algorithm {
 public:
  KeepsFirstOfEachBatch(std::vector<Batch> batches, bool phases)
      : batches_(std::move(batches)), phases_(phases), archive_(4) {}
  void run(EvaluationBudget& budget) override {
    if (phases_) budget.set_phases({"exploration", "emitter"});
    for (std::size_t b = 0; b < batches_.size(); ++b) {
      if (phases_ && b == 1) budget.enter_phase(1);
      PolicySet batch(4);
      for (const std::vector<double>& genome : batches_[b]) batch.genomes.append_row(genome.data());
      budget.evaluate(batch);
      archive_.append(batch, 0);
    }
  }
  std::vector<NamedArchive> archives() const override { return {{"archive", &archive_}}; }

 private:
  std::vector<Batch> batches_;
  bool phases_;
  PolicySet archive_;
};

struct LoggedRun {
  LoggedRun(std::vector<Batch> batches, long row_every, bool phases = false)
      : algorithm(std::move(batches), phases), log(task.problem(), row_every, &algorithm) {
    EvaluationBudget budget(task, 100);
    budget.add_observer(log);
    algorithm.run(budget);
    log.finish();
  }
  GeneTask task;
  KeepsFirstOfEachBatch algorithm;
  MetricsLog log;
};

TEST(MetricsLog, ArchiveMaxRewardReadsTheArchivesAsTheyStandAtEachRow) {
  // Archived: 0.3 (area 0) after the first batch, 0.5 (area 0) after the
  // second. Never archived: 0.9 (area 0) and 0.95 (area 1).
  const LoggedRun run({{{0.1, 0.1, 0.3, 0}, {0.2, 0.2, 0.9, 0}, {0.3, 0.3, 0.0, -1}},
                       {{0.4, 0.4, 0.5, 0}, {0.5, 0.5, 0.95, 1}}},
                      /*row_every=*/2);
  const std::vector<MetricsRow>& rows = run.log.rows();
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].evaluations, 2);  // inside the first batch: nothing archived yet
  EXPECT_EQ(rows[0].max_reward, (std::vector<double>{0.9, 0.0}));
  EXPECT_EQ(rows[0].max_reward_archive, (std::vector<double>{0.0, 0.0}));
  EXPECT_EQ(rows[1].evaluations, 4);  // inside the second: the first batch's archiving
  EXPECT_EQ(rows[1].max_reward, (std::vector<double>{0.9, 0.0}));
  EXPECT_EQ(rows[1].max_reward_archive, (std::vector<double>{0.3, 0.0}));
  EXPECT_EQ(rows[2].evaluations, 5);  // the final row: the archive the run returns
  EXPECT_EQ(rows[2].max_reward, (std::vector<double>{0.9, 0.95}));
  EXPECT_EQ(rows[2].max_reward_archive, (std::vector<double>{0.5, 0.0}));
}

TEST(MetricsLog, AFinalRowOnTheLastEvaluationIsReadAgainAfterTheRun) {
  const LoggedRun run({{{0.1, 0.1, 0.3, 1}, {0.2, 0.2, 0.9, 1}}}, /*row_every=*/2);
  ASSERT_EQ(run.log.rows().size(), 1u);
  EXPECT_EQ(run.log.rows()[0].evaluations, 2);
  EXPECT_EQ(run.log.rows()[0].max_reward_archive, (std::vector<double>{0.0, 0.3}));
  EXPECT_EQ(run.log.rows()[0].max_reward, (std::vector<double>{0.0, 0.9}));
}

TEST(MetricsLog, ExplorationCoverageLeavesOutTheLaterPhases) {
  // Exploration fills cells 0 and 2499; the emitter phase one new cell (near
  // the middle) and cell 0 again.
  const std::vector<Batch> batches = {{{0.0, 0.0, 0, -1}, {0.99, 0.99, 0, -1}},
                                      {{0.5, 0.5, 0, -1}, {0.01, 0.01, 0, -1}}};
  const MetricsRow phased = LoggedRun(batches, 10, /*phases=*/true).log.rows().back();
  EXPECT_DOUBLE_EQ(phased.coverage, 3.0 / 2500);
  EXPECT_DOUBLE_EQ(phased.coverage_exploration, 2.0 / 2500);
  EXPECT_EQ(phased.evals_phase, (std::vector<long>{2, 2}));
  // Without phases every evaluation is exploration.
  const MetricsRow plain = LoggedRun(batches, 10).log.rows().back();
  EXPECT_DOUBLE_EQ(plain.coverage_exploration, 3.0 / 2500);
  EXPECT_EQ(plain.coverage_exploration, plain.coverage);
}

TEST(MaxRewardPerArea, OverEveryArchiveCountingOnlyRewardedPolicies) {
  PolicySet first(1), second(1), batch(1);
  batch.outcomes.resize(3, 0);
  batch.genomes.resize(3, 1);
  batch.evaluation = {0, 1, 2};
  batch.outcomes.reward = {0.4, 0.0, 0.7};
  batch.outcomes.area = {0, 1, 0};  // the second sits in area 1 unrewarded
  first.append(batch, 0);
  second.append(batch, 1);
  second.append(batch, 2);
  EXPECT_EQ(max_reward_per_area({{"first", &first}, {"second", &second}}, 2), (std::vector<double>{0.7, 0.0}));
  EXPECT_EQ(max_reward_per_area({{"first", &first}}, 2), (std::vector<double>{0.4, 0.0}));
  EXPECT_EQ(max_reward_per_area({}, 2), (std::vector<double>{0.0, 0.0}));
}

}  // namespace
}  // namespace serene

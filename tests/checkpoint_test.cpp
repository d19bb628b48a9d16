// The checkpoint's pieces: the binary file format (bit-exact round trip,
// refusal of foreign, old, truncated and corrupt files) and the journal
// evaluator that replays a run's recorded outcomes instead of simulating.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "algorithms/evaluation_budget.hpp"
#include "algorithms/novelty_search.hpp"
#include "support/toy_task.hpp"
#include "experiment/checkpoint/checkpoint_file.hpp"
#include "experiment/checkpoint/journal_evaluator.hpp"

namespace serene {
namespace {

using serene::testing::ToyTask;

Evaluations outcomes_of(std::vector<double> bd, std::vector<double> reward, std::vector<int> area) {
  Evaluations out;
  out.bd = std::move(bd);
  out.reward = std::move(reward);
  out.area = std::move(area);
  return out;
}

// Doubles whose bits a decimal or lossy round trip would change.
Checkpoint awkward_checkpoint() {
  Checkpoint checkpoint;
  checkpoint.task = "redarm";
  checkpoint.algorithm = "serene";
  checkpoint.settings = R"({"budget":1000,"seed":7})";
  checkpoint.simulated_seconds = 0.1 + 0.2;
  const double denormal = std::numeric_limits<double>::denorm_min();
  checkpoint.journal.append(0x0123456789ABCDEFull, outcomes_of({-0.0, denormal, 1e308, 0.1 + 0.2}, {0.0, 0.999999999999}, {-1, 2}));
  checkpoint.journal.append(42, outcomes_of({}, {}, {}));  // an empty batch is legal
  checkpoint.journal.append(~0ull, outcomes_of({std::nextafter(1.0, 2.0), -1.0}, {-0.0}, {0}));
  return checkpoint;
}

std::string error_of(const std::string& bytes) {
  try {
    decode_checkpoint(bytes, 2);
  } catch (const CheckpointError& error) {
    return error.what();
  }
  return "";
}

TEST(CheckpointFile, RoundTripIsBitExact) {
  const Checkpoint original = awkward_checkpoint();
  const std::string bytes = encode_checkpoint(original);
  const Checkpoint read = decode_checkpoint(bytes, 2);
  EXPECT_EQ(read.task, original.task);
  EXPECT_EQ(read.algorithm, original.algorithm);
  EXPECT_EQ(read.settings, original.settings);
  EXPECT_EQ(std::memcmp(&read.simulated_seconds, &original.simulated_seconds, sizeof(double)), 0);
  EXPECT_TRUE(read.journal == original.journal);  // bitwise: -0.0 and the denormal survive
  EXPECT_EQ(read.journal.batches(), 3u);
  EXPECT_EQ(read.journal.evaluations(), 3);
  EXPECT_EQ(read.journal.batch(0).genome_hash, 0x0123456789ABCDEFull);
  EXPECT_TRUE(std::signbit(read.journal.bd()[0]));
  EXPECT_EQ(encode_checkpoint(read), bytes);
}

TEST(CheckpointFile, IsLittleEndianWithTheDocumentedLayout) {
  const std::string bytes = encode_checkpoint(awkward_checkpoint());
  EXPECT_EQ(bytes.substr(0, 8), "SERENECK");
  EXPECT_EQ(bytes.substr(8, 4), std::string("\x02\x00\x00\x00", 4));  // version 2
  EXPECT_EQ(bytes.substr(12, 10), std::string("\x06\x00\x00\x00redarm", 10));
  // The last record (bd_x, bd_y, reward, area) ends where the 8-byte checksum starts.
  EXPECT_EQ(bytes.substr(bytes.size() - 8 - 20, 8), std::string("\x00\x00\x00\x00\x00\x00\xF0\xBF", 8));  // -1.0
  EXPECT_EQ(bytes.substr(bytes.size() - 8 - 4, 4), std::string("\x00\x00\x00\x00", 4));                   // area 0
}

TEST(CheckpointFile, RefusesBadMagicOtherVersionsTruncationAndCorruption) {
  const std::string good = encode_checkpoint(awkward_checkpoint());
  std::string magic = good;
  magic[0] = 'X';
  EXPECT_NE(error_of(magic).find("bad magic"), std::string::npos);
  EXPECT_NE(error_of("").find("bad magic"), std::string::npos);
  std::string version = good;
  version[8] = 1;
  EXPECT_EQ(error_of(version), "has format version 1; this build reads version 2");
  for (std::size_t size = 8; size < good.size(); ++size) {
    SCOPED_TRACE(size);
    EXPECT_EQ(error_of(good.substr(0, size)), "is truncated");
  }
  for (std::size_t at : {40ul, good.size() / 2, good.size() - 12}) {
    std::string flipped = good;
    flipped[at] ^= 0x10;
    EXPECT_NE(error_of(flipped), "") << at;
  }
  EXPECT_NE(error_of(good + "x").find("corrupt"), std::string::npos);
}

// A journal recorded by one run of NS on the toy task.
EvaluationJournal recorded_ns_run(long budget, std::vector<std::size_t>* archive_evaluations = nullptr) {
  ToyTask task;
  EvaluationJournal journal;
  JournalEvaluator journaled(task, journal);
  EvaluationBudget evaluations(journaled, budget);
  NoveltySearch ns(settings_with_seed(3), task.problem().genome_size);
  ns.run(evaluations);
  if (archive_evaluations)
    for (const NamedArchive& archive : ns.archives())
      archive_evaluations->insert(archive_evaluations->end(), archive.policies->evaluation.begin(),
                                  archive.policies->evaluation.end());
  return journal;
}

// A journal of d-dimensional BDs is checked on every coordinate (a 3-D BD's
// third, a 1-D BD without reading past its end).
TEST(CheckpointFile, JournalOutcomesAreCheckedOnEveryBdCoordinate) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const std::size_t dims : {1u, 3u}) {
    SCOPED_TRACE(dims);
    ProblemInfo problem;
    problem.bd_lower.assign(dims, 0.0);
    problem.bd_upper.assign(dims, 1.0);
    std::vector<double> bd(2 * dims, 0.5);
    EvaluationJournal good;
    Evaluations outcomes = outcomes_of(bd, {0.0, 0.0}, {-1, -1});
    outcomes.bd_dims = dims;
    good.append(1, outcomes);
    EXPECT_NO_THROW(check_journal_outcomes(good, problem, 10));
    outcomes.bd.back() = nan;  // the last coordinate of the last evaluation
    EvaluationJournal bad;
    bad.append(1, outcomes);
    try {
      check_journal_outcomes(bad, problem, 10);
      ADD_FAILURE() << "a NaN BD coordinate was accepted";
    } catch (const std::invalid_argument& error) {
      EXPECT_STREQ(error.what(), "evaluation 1 has a non-finite BD");
    }
  }
}

TEST(JournalEvaluator, RecordsEveryBatchWhileSimulating) {
  ToyTask task;
  EvaluationJournal journal;
  JournalEvaluator journaled(task, journal);
  EvaluationBudget budget(journaled, 700);
  NoveltySearch(settings_with_seed(3), 4).run(budget);
  EXPECT_EQ(task.batches, 4);  // 100 + 3 x 200
  ASSERT_EQ(journal.batches(), 4u);
  EXPECT_EQ(journal.evaluations(), 700);
  EXPECT_EQ(journal.batch(0).size, 100u);
  EXPECT_FALSE(journaled.replaying());
  EXPECT_EQ(journaled.replayed_evaluations(), 0);
}

TEST(JournalEvaluator, ReplaysAPrefixWithoutSimulatingThenContinuesIdentically) {
  std::vector<std::size_t> uninterrupted_archive;
  const EvaluationJournal full = recorded_ns_run(1500, &uninterrupted_archive);
  // The first 3 batches, as a checkpoint would have kept them.
  EvaluationJournal prefix;
  Evaluations batch;
  for (std::size_t b = 0; b < 3; ++b) {
    full.copy_outcomes(b, batch);
    prefix.append(full.batch(b).genome_hash, batch);
  }
  ToyTask task;
  JournalEvaluator journaled(task, prefix, 12.5);
  EvaluationBudget budget(journaled, 1500);
  NoveltySearch ns(settings_with_seed(3), 4);
  ns.run(budget);
  EXPECT_EQ(task.batches, static_cast<int>(full.batches()) - 3);  // the replayed ones were not simulated
  EXPECT_EQ(journaled.replayed_evaluations(), 500);
  EXPECT_GE(journaled.simulated_seconds(), 12.5);
  EXPECT_TRUE(prefix == full);  // the continued journal is the uninterrupted one
  std::vector<std::size_t> resumed_archive;
  for (const NamedArchive& archive : ns.archives())
    resumed_archive.insert(resumed_archive.end(), archive.policies->evaluation.begin(),
                           archive.policies->evaluation.end());
  EXPECT_EQ(resumed_archive, uninterrupted_archive);
}

TEST(JournalEvaluator, RefusesAnAlgorithmThatAsksForOtherGenomes) {
  EvaluationJournal journal = recorded_ns_run(700);
  ToyTask task;
  JournalEvaluator journaled(task, journal);
  EvaluationBudget budget(journaled, 700);
  NoveltySearch other_seed(settings_with_seed(4), 4);
  try {
    other_seed.run(budget);
    FAIL() << "a journal of seed 3 replayed into seed 4";
  } catch (const JournalMismatch& error) {
    EXPECT_NE(std::string(error.what()).find("checkpoint does not match this run/build: batch 0"), std::string::npos)
        << error.what();
  }
  EXPECT_EQ(task.batches, 0);

  EvaluationJournal journal2 = recorded_ns_run(700);
  JournalEvaluator journaled2(task, journal2);
  EvaluationBudget budget2(journaled2, 700);
  AlgorithmSettings bigger = settings_with_seed(3);
  bigger.population = 150;
  NoveltySearch other_size(bigger, 4);
  EXPECT_THROW(other_size.run(budget2), JournalMismatch);
}

TEST(JournalEvaluator, GenomeHashSeesEveryBit) {
  GenomeMatrix a(2, 3), b(2, 3);
  EXPECT_EQ(hash_genomes(a), hash_genomes(b));
  b.row(1)[2] = -0.0;
  EXPECT_NE(hash_genomes(a), hash_genomes(b));
  b.row(1)[2] = 0.0;
  EXPECT_EQ(hash_genomes(a), hash_genomes(b));
  b.row(0)[0] = std::nextafter(0.0, 1.0);
  EXPECT_NE(hash_genomes(a), hash_genomes(b));
}

}  // namespace
}  // namespace serene

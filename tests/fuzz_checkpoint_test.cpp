// Fuzz corpus of the checkpoint reader (--resume): a damaged checkpoint.bin
// (cut short, a byte changed) is refused by its checksum, with one error line
// and exit code 2, its folder untouched; a crafted one, whose checksum was
// recomputed over changed settings or journal, resumes cleanly or is refused
// just as well. No case crashes or hangs.
#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "experiment/checkpoint/checkpoint_file.hpp"
#include "support/folder_snapshot.hpp"
#include "support/fuzz_binary_test.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::folder_contents;
using serene::testing::InputMutator;
using serene::testing::printable;
using serene::testing::Result;
using serene::testing::slurp;

constexpr int kCases = 25;

class FuzzCheckpoint : public serene::testing::FuzzBinaryTest {
 protected:
  FuzzCheckpoint() : FuzzBinaryTest(SERENE_REDARM_BINARY, "serene_redarm") {}

  // The folder of an NS and of an ME run whose last checkpoint holds every
  // evaluation of its budget, as a run killed before writing its results
  // leaves it: a resume replays the journal and simulates nothing, so that a
  // crafted checkpoint costs no simulation.
  void SetUp() override {
    FuzzBinaryTest::SetUp();
    for (const char* algorithm : {"ns", "me"}) {
      const fs::path run_dir = dir_ / (std::string("base_") + algorithm);
      const Result result = run(std::string("--algo ") + algorithm + " --budget 400 --seed 3 --episode-steps 20 "
                                "--threads 1 --checkpoint-every 200 --out " + run_dir.string());
      ASSERT_EQ(result.exit_code, 0) << result.err;
      for (const auto& entry : fs::directory_iterator(run_dir))
        if (entry.path().filename() != "config.json" && entry.path().filename() != kCheckpointFileName)
          fs::remove(entry.path());
      bases_.push_back(run_dir);
    }
  }

  // Resumes a copy of a base folder whose checkpoint holds `bytes`: a clean
  // result, or one error line with exit code 2 and the folder untouched.
  void expect_resumed_or_refused(const fs::path& base, const std::string& bytes) {
    const fs::path run_dir = dir_ / "run";
    fs::remove_all(run_dir);
    fs::copy(base, run_dir);
    std::ofstream(run_dir / kCheckpointFileName, std::ios::binary) << bytes;
    const auto before = folder_contents(run_dir);
    const Result result = run_guarded("--resume " + run_dir.string() + " --threads 1");
    if (expect_clean_or_one_error_line(result, {2}))
      EXPECT_TRUE(folder_contents(run_dir) == before) << "a refused checkpoint changed its folder";
    else
      EXPECT_TRUE(fs::exists(run_dir / "summary.json"));
  }

  // For every case: one base, its checkpoint decoded, changed by `craft`,
  // encoded again with a valid checksum, and resumed.
  void fuzz_crafted(std::uint64_t seed, const std::function<std::string(InputMutator&, Checkpoint&)>& craft) {
    InputMutator mutator(seed);
    for (int n = 0; n < kCases && !HasFailure(); ++n) {
      const fs::path& base = bases_[mutator.below(bases_.size())];
      Checkpoint checkpoint = read_checkpoint((base / kCheckpointFileName).string(), 2);
      const std::string change = craft(mutator, checkpoint);
      SCOPED_TRACE("case " + std::to_string(n) + " on " + base.filename().string() + ": " + change);
      expect_resumed_or_refused(base, encode_checkpoint(checkpoint));
    }
  }

  std::vector<fs::path> bases_;
};

// The journal with each batch's outcomes passed through `change`.
EvaluationJournal journal_with(const EvaluationJournal& journal,
                               const std::function<void(std::size_t, Evaluations&)>& change) {
  EvaluationJournal changed;
  Evaluations batch;
  for (std::size_t b = 0; b < journal.batches(); ++b) {
    journal.copy_outcomes(b, batch);
    change(b, batch);
    changed.append(journal.batch(b).genome_hash, batch);
  }
  return changed;
}

const std::vector<double> kOddValues = {std::numeric_limits<double>::quiet_NaN(),
                                        std::numeric_limits<double>::infinity(),
                                        -std::numeric_limits<double>::infinity(),
                                        1e308, -1e308, 1e-320, -0.0, 2.0, -1.0, 0.5};

TEST_F(FuzzCheckpoint, DamagedFilesAreRefusedByTheirChecksum) {
  InputMutator mutator(7);
  for (int n = 0; n < kCases && !HasFailure(); ++n) {
    const fs::path& base = bases_[mutator.below(bases_.size())];
    const std::string valid = slurp(base / kCheckpointFileName);
    const std::string bytes = n % 2 ? mutator.truncated(valid) : mutator.byte_flipped(valid);
    if (bytes == valid) continue;  // a byte replaced by itself
    SCOPED_TRACE("case " + std::to_string(n) + (n % 2 ? ": truncated to " : ": a byte changed, ") +
                 std::to_string(bytes.size()) + " bytes");
    expect_resumed_or_refused(base, bytes);
  }
}

TEST_F(FuzzCheckpoint, CraftedSettingsResumeOrAreRefused) {
  // Numbers that do not make a long run: the journal holds the whole budget,
  // and a valid larger budget would be simulated.
  const std::vector<std::string> odd_numbers = {"1e308", "-1e308", "1e999", "nan", "-0", "0", "-1", "1.5",
                                                "9223372036854775808", "18446744073709551616", "-2147483649"};
  fuzz_crafted(11, [&](InputMutator& mutator, Checkpoint& checkpoint) {
    std::string kind = "number replaced";
    if (mutator.below(2) == 0)
      checkpoint.settings = mutator.any(checkpoint.settings, kind);
    else
      checkpoint.settings = mutator.number_replaced(checkpoint.settings, odd_numbers);
    return "settings " + kind + ": " + printable(checkpoint.settings, 1000);
  });
}

TEST_F(FuzzCheckpoint, CraftedJournalsResumeOrAreRefused) {
  fuzz_crafted(13, [](InputMutator& mutator, Checkpoint& checkpoint) -> std::string {
    EvaluationJournal& journal = checkpoint.journal;
    const std::size_t batch = mutator.below(journal.batches());
    switch (mutator.below(6)) {
      case 0:
        journal = journal_with(journal, [&](std::size_t b, Evaluations& outcomes) {
          if (b == batch) outcomes.resize(outcomes.size() - 1, 0);
        });
        return "batch " + std::to_string(batch) + " one evaluation short";
      case 1: {
        EvaluationJournal changed;
        Evaluations outcomes;
        for (std::size_t b = 0; b < journal.batches(); ++b) {
          journal.copy_outcomes(b, outcomes);
          changed.append(journal.batch(b).genome_hash ^ (b == batch ? 1u : 0u), outcomes);
        }
        journal = changed;
        return "batch " + std::to_string(batch) + "'s genome hash changed";
      }
      case 2: {
        EvaluationJournal kept;
        Evaluations outcomes;
        for (std::size_t b = 0; b < batch; ++b) {
          journal.copy_outcomes(b, outcomes);
          kept.append(journal.batch(b).genome_hash, outcomes);
        }
        journal = kept;
        return "the journal cut after " + std::to_string(batch) + " batches";
      }
      case 3: {
        std::string kind;
        checkpoint.task = mutator.any(checkpoint.task, kind);
        return "task " + printable(checkpoint.task);
      }
      case 4: {
        std::string kind;
        checkpoint.algorithm = mutator.any(checkpoint.algorithm, kind);
        return "algorithm " + printable(checkpoint.algorithm);
      }
      default:
        checkpoint.simulated_seconds = kOddValues[mutator.below(kOddValues.size())];
        return "simulated seconds " + std::to_string(checkpoint.simulated_seconds);
    }
  });
}

TEST_F(FuzzCheckpoint, CraftedOutcomesResumeOrAreRefused) {
  // Journaled outcomes no task produces (a non-finite BD, an area outside
  // -1..areas-1, a reward outside [0, 1]) are refused as a corrupt checkpoint.
  fuzz_crafted(17, [](InputMutator& mutator, Checkpoint& checkpoint) {
    const std::size_t evaluation = mutator.below(checkpoint.journal.evaluations());
    const std::vector<int> odd_areas = {-2, 1, 2, 1000, std::numeric_limits<int>::max(), std::numeric_limits<int>::min()};
    const std::size_t field = mutator.below(4);  // bd_x, bd_y, reward, area
    const double value = kOddValues[mutator.below(kOddValues.size())];
    const int area = odd_areas[mutator.below(odd_areas.size())];
    std::size_t first = 0;
    checkpoint.journal = journal_with(checkpoint.journal, [&](std::size_t, Evaluations& outcomes) {
      if (evaluation >= first && evaluation < first + outcomes.size()) {
        const std::size_t i = evaluation - first;
        if (field < 2) outcomes.bd[2 * i + field] = value;
        if (field == 2) outcomes.reward[i] = value;
        if (field == 3) outcomes.area[i] = area;
      }
      first += outcomes.size();
    });
    const char* names[] = {"bd_x", "bd_y", "reward", "area"};
    return "evaluation " + std::to_string(evaluation) + "'s " + names[field] + " = " +
           (field == 3 ? std::to_string(area) : std::to_string(value));
  });
}

}  // namespace
}  // namespace serene

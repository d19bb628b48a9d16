// Replay mode reads, evaluates and writes a genome file a block of rows at a
// time (so that its memory does not grow with the file): the blocks must
// give the results of one whole-file batch, and an error in any block must
// leave no results file, as when everything was read first.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "experiment/files/csv.hpp"
#include "experiment/files/genome_file.hpp"
#include "experiment/run/replay.hpp"
#include "support/task_binary_test.hpp"
#include "support/toy_task.hpp"
#include "tasks/task_registry.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::slurp;

// Genome r of a file: every gene r + g / 10, so a row tells its index.
std::string genome_row(std::size_t r, std::size_t genome_size) {
  std::string row;
  for (std::size_t g = 0; g < genome_size; ++g) row += (g ? "," : "") + format_exact(r + g / 10.0);
  return row + "\n";
}

// Fails the genome whose first gene is `poisoned`, naming its row in the batch.
class FailingTask : public serene::testing::ToyTask {
 public:
  explicit FailingTask(double poisoned) : poisoned_(poisoned) {}
  void evaluate(const GenomeMatrix& genomes, Evaluations& out) override {
    for (std::size_t i = 0; i < genomes.rows(); ++i)
      if (genomes.row(i)[0] == poisoned_) throw NonFiniteValue("toy", "action", i);
    ToyTask::evaluate(genomes, out);
  }

 private:
  double poisoned_;
};

class ReplayBlocks : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("serene_replay_blocks_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A file of `rows` genomes of the toy task's 4 genes, after a header row.
  fs::path genome_file(const std::string& name, std::size_t rows, const std::string& bad_row = "",
                       std::size_t bad_at = 0) const {
    const fs::path path = dir_ / name;
    std::ofstream out(path);
    out << "g0,g1,g2,g3\n";
    for (std::size_t r = 0; r < rows; ++r) out << (r == bad_at && !bad_row.empty() ? bad_row : genome_row(r, 4));
    return path;
  }

  // Only the files a test wrote itself: no temporary left behind.
  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
};

TEST_F(ReplayBlocks, BlocksGiveTheRowsOfTheWholeFileInOrder) {
  constexpr std::size_t kBlock = 3;
  const fs::path genomes = genome_file("genomes.csv", 2 * kBlock + 1);
  GenomeFileReader reader(genomes.string(), 4);
  const GenomeMatrix whole = read_genome_file(genomes.string(), 4);
  ASSERT_EQ(whole.rows(), 2 * kBlock + 1);
  GenomeMatrix block;
  std::vector<std::size_t> sizes;
  std::size_t next = 0;
  while (reader.read_block(kBlock, block)) {
    sizes.push_back(block.rows());
    for (std::size_t r = 0; r < block.rows(); ++r, ++next)
      EXPECT_TRUE(std::equal(block.row(r), block.row(r) + 4, whole.row(next))) << next;
  }
  EXPECT_EQ(sizes, (std::vector<std::size_t>{kBlock, kBlock, 1}));
  EXPECT_EQ(block.rows(), 0u);
  EXPECT_FALSE(reader.read_block(kBlock, block));  // and it stays done
}

TEST_F(ReplayBlocks, AFileOfOneBlockAndOneRowIsReplayedInTwoBatchesAsInOne) {
  constexpr std::size_t kBlock = 5;
  const fs::path genomes = genome_file("genomes.csv", kBlock + 1);
  serene::testing::ToyTask in_blocks, at_once;
  EXPECT_EQ(replay_genome_file(genomes.string(), in_blocks, (dir_ / "blocks.csv").string(), kBlock), kBlock + 1);
  EXPECT_EQ(in_blocks.batches, 2);
  EXPECT_EQ(replay_genome_file(genomes.string(), at_once, (dir_ / "once.csv").string(), kBlock + 1), kBlock + 1);
  EXPECT_EQ(at_once.batches, 1);
  const std::string results = slurp(dir_ / "blocks.csv");
  EXPECT_EQ(results, slurp(dir_ / "once.csv"));
  EXPECT_EQ(std::count(results.begin(), results.end(), '\n'), static_cast<long>(kBlock + 2));  // header + rows
  EXPECT_EQ(results.rfind("bd_x,bd_y,reward,area\n", 0), 0u);
  EXPECT_EQ(files(), (std::vector<std::string>{"blocks.csv", "genomes.csv", "once.csv"}));
}

TEST_F(ReplayBlocks, ABadRowInALaterBlockLeavesTheEarlierResultsUntouched) {
  constexpr std::size_t kBlock = 4;
  // Rows of the second block: a short one, then a word (line 1 is the header).
  for (const auto& [bad_row, message] :
       std::vector<std::pair<std::string, std::string>>{{"1,2\n", "bad.csv:7: expected 4 genes, found 2"},
                                                        {"1,2,x,4\n", "bad.csv:7: gene 2 is not a number: 'x'"}}) {
    SCOPED_TRACE(message);
    const fs::path genomes = genome_file("bad.csv", 2 * kBlock, bad_row, kBlock + 1);
    const fs::path results = dir_ / "results.csv";
    std::ofstream(results) << "earlier results\n";
    serene::testing::ToyTask task;
    try {
      replay_genome_file(genomes.string(), task, results.string(), kBlock);
      ADD_FAILURE() << "no error";
    } catch (const BadInputFile& error) {
      EXPECT_NE(std::string(error.what()).find(message), std::string::npos) << error.what();
    }
    EXPECT_EQ(task.batches, 1);  // the first block was evaluated, then the file stopped the replay
    EXPECT_EQ(slurp(results), "earlier results\n");
    EXPECT_EQ(files(), (std::vector<std::string>{"bad.csv", "results.csv"}));
  }
}

TEST_F(ReplayBlocks, AFailedEvaluationNamesTheGenomeByItsIndexInTheFile) {
  constexpr std::size_t kBlock = 4;
  const std::size_t poisoned = kBlock + 2;  // the third genome of the second block
  const fs::path genomes = genome_file("genomes.csv", 3 * kBlock);
  FailingTask task(static_cast<double>(poisoned));
  try {
    replay_genome_file(genomes.string(), task, (dir_ / "results.csv").string(), kBlock);
    ADD_FAILURE() << "no error";
  } catch (const NonFiniteValue& error) {
    EXPECT_EQ(std::string(error.what()), "toy: non-finite action for genome " + std::to_string(poisoned));
  }
  EXPECT_EQ(files(), (std::vector<std::string>{"genomes.csv"}));
}

// The real simulators: a genome's outcome does not depend on the block it
// is evaluated in, nor on its place there.
TEST_F(ReplayBlocks, EveryTaskGivesTheSameResultsWhateverTheBlockSize) {
  for (const std::string name : {"redarm", "hardmaze", "curling"}) {
    SCOPED_TRACE(name);
    const TaskBinding task = make_task_binding(name);
    const std::unique_ptr<BatchEvaluator> evaluator = task.make_evaluator(TaskRuntime{2, 40, 1}, PluginSettings());
    const std::size_t genome_size = evaluator->problem().genome_size;
    std::mt19937_64 random(7);
    std::normal_distribution<double> gene(0.0, 1.0);
    std::ostringstream text;
    for (int r = 0; r < 11; ++r)
      for (std::size_t g = 0; g < genome_size; ++g)
        text << format_exact(gene(random)) << (g + 1 < genome_size ? ',' : '\n');
    const fs::path genomes = dir_ / (name + ".csv");
    std::ofstream(genomes) << text.str();
    std::string at_once;
    for (const std::size_t block : {11, 4, 1}) {
      const fs::path results = dir_ / (name + "_" + std::to_string(block) + ".csv");
      ASSERT_EQ(replay_genome_file(genomes.string(), *evaluator, results.string(), block), 11u);
      if (block == 11)
        at_once = slurp(results);
      else
        EXPECT_EQ(slurp(results), at_once) << "blocks of " << block;
    }
  }
}

}  // namespace
}  // namespace serene

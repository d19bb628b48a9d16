// The task binary as a researcher runs it: flags, run folder, replay mode and
// the one-line errors on bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/golden_csv.hpp"
#include "support/task_binary_test.hpp"
#include "experiment/files/csv.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::csv_header;
using serene::testing::Result;
using serene::testing::slurp;

class RedarmBinary : public serene::testing::TaskBinaryTest {
 protected:
  RedarmBinary() : TaskBinaryTest(SERENE_REDARM_BINARY, "serene_redarm") {}
};

// One arm genome (228 genes) with every gene `value`, as a CSV row.
std::string constant_genome_row(const std::string& value) {
  std::string row = value;
  for (int g = 1; g < 228; ++g) row += "," + value;
  return row;
}

TEST_F(RedarmBinary, HelpNamesEveryFlag) {
  const Result result = run("--help");
  EXPECT_EQ(result.exit_code, 0);
  for (const char* flag : {"--algo", "--budget", "--seed", "--threads", "--out", "--overwrite", "--eval",
                           "--episode-steps", "--reward-mode", "--sigma", "--pop-size", "--metrics-every"})
    EXPECT_NE(result.out.find(flag), std::string::npos) << flag;
}

TEST_F(RedarmBinary, RunWritesEveryOutputFile) {
  const fs::path out = dir_ / "run";
  const Result result = run("--algo ns --budget 2500 --seed 3 --threads 2 --out " + out.string());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const std::string metrics = slurp(out / "metrics.csv");
  EXPECT_EQ(csv_header(metrics),
            "evaluations,coverage,coverage_exploration,uniformity,max_reward_area_0,max_reward_area_1,"
            "max_reward_area_2,max_reward_archive_area_0,max_reward_archive_area_1,max_reward_archive_area_2,"
            "qd_score,evals_exploration,evals_area_0,evals_area_1,evals_area_2");
  // A row at least every 1000 evaluations, ending on the budget.
  std::vector<long> evaluations;
  std::istringstream lines(metrics.substr(metrics.find('\n') + 1));
  for (std::string line; std::getline(lines, line);) {
    evaluations.push_back(std::stol(line.substr(0, line.find(','))));
    long split = 0;
    std::istringstream fields(line);
    std::string field;
    for (int c = 0; std::getline(fields, field, ','); ++c)
      if (c >= 10) split += std::stol(field);
    EXPECT_EQ(split, evaluations.back());  // exploration + areas = evaluations
  }
  ASSERT_FALSE(evaluations.empty());
  EXPECT_EQ(evaluations.back(), 2500);
  EXPECT_EQ(evaluations, (std::vector<long>{1000, 2000, 2500}));

  const std::string archive = slurp(out / "novelty_archive.csv");
  EXPECT_EQ(csv_header(archive).substr(0, 6), "g0,g1,");
  EXPECT_NE(csv_header(archive).find(",g227,bd_x,bd_y,reward,area,evaluation"), std::string::npos);
  EXPECT_EQ(std::count(archive.begin(), archive.end(), '\n'), 1 + 12 * 5 - 5 + 5);  // 12 generations

  const auto summary = nlohmann::json::parse(slurp(out / "summary.json"));
  EXPECT_EQ(summary["evaluations"], 2500);
  EXPECT_GT(summary["coverage"].get<double>(), 0.0);
  EXPECT_EQ(summary["coverage_exploration"], summary["coverage"]);  // NS has no other phase
  EXPECT_GT(summary["wall_seconds"].get<double>(), 0.0);
  EXPECT_GT(summary["evaluations_per_second"].get<double>(), 0.0);
  EXPECT_EQ(summary["archives"]["novelty_archive"]["size"], 60);
  const auto config = nlohmann::json::parse(slurp(out / "config.json"));
  EXPECT_EQ(config["algorithm"], "ns");
  EXPECT_EQ(config["seed"], 3);
  EXPECT_EQ(config["threads"], 2);
  EXPECT_EQ(config["episode_steps"], 100);
  EXPECT_EQ(config["task_settings"]["reward_mode"], "final");
  EXPECT_EQ(config["problem"]["genome_size"], 228);
}

TEST_F(RedarmBinary, OneSeedGivesIdenticalFilesOnOneAndTwoThreads) {
  const fs::path one = dir_ / "one", two = dir_ / "two";
  ASSERT_EQ(run("--algo ns --budget 1500 --seed 8 --threads 1 --out " + one.string()).exit_code, 0);
  ASSERT_EQ(run("--algo ns --budget 1500 --seed 8 --threads 2 --out " + two.string()).exit_code, 0);
  EXPECT_EQ(slurp(one / "novelty_archive.csv"), slurp(two / "novelty_archive.csv"));
  EXPECT_EQ(slurp(one / "metrics.csv"), slurp(two / "metrics.csv"));
}

TEST_F(RedarmBinary, ReplayReproducesTheGoldenFile) {
  const auto golden = serene::testing::read_golden("redarm_golden.csv");
  const GenomeMatrix genomes = golden.genomes();
  std::ostringstream text;
  for (std::size_t g = 0; g < genomes.genome_size(); ++g) text << (g ? "," : "") << "g" << g;
  text << '\n';
  for (std::size_t r = 0; r < genomes.rows(); ++r)
    for (std::size_t g = 0; g < genomes.genome_size(); ++g)
      text << format_exact(genomes.row(r)[g]) << (g + 1 < genomes.genome_size() ? ',' : '\n');
  const fs::path input = write_file("golden_genomes.csv", text.str());
  for (const std::string mode : {"final", "stop"}) {
    const fs::path output = dir_ / ("replay_" + mode + ".csv");
    const Result result = run("--eval " + input.string() + " --out " + output.string() + " --reward-mode " + mode);
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const std::vector<CsvRow> rows = read_csv(output.string());
    ASSERT_EQ(rows.size(), golden.rows.size() + 1);
    EXPECT_EQ(rows[0].fields, (std::vector<std::string>{"bd_x", "bd_y", "reward", "area", "stop_step"}));
    for (std::size_t r = 0; r < golden.rows.size(); ++r) {
      const auto& f = rows[r + 1].fields;
      EXPECT_NEAR(std::stod(f[0]), golden.number(r, "x"), 1e-12);
      EXPECT_NEAR(std::stod(f[1]), golden.number(r, "y"), 1e-12);
      EXPECT_NEAR(std::stod(f[2]), golden.number(r, "reward_" + mode), 1e-12);
      EXPECT_EQ(std::stod(f[3]), golden.number(r, "area_" + mode));
      EXPECT_EQ(std::stod(f[4]), golden.number(r, "stop_step"));
    }
  }
}

TEST_F(RedarmBinary, BadFlagsAreOneLineErrors) {
  const std::string out = " --out " + (dir_ / "run").string();
  expect_error("--algo nope --budget 10" + out, "unknown algorithm 'nope'");
  expect_error("--budget 0" + out, "--budget");
  expect_error("--budget -5" + out, "--budget");
  expect_error("--budget abc" + out, "--budget");
  expect_error("--seed x1" + out, "--seed");
  expect_error("--threads 0 --budget 10" + out, "--threads");
  expect_error("--reward-mode sometimes" + out, "--reward-mode");
  expect_error("--budget 10", "--out");
  EXPECT_FALSE(fs::exists(dir_ / "run"));
}

// A number that does not fit its flag is refused, not saturated or wrapped
// (CLI11 alone would run --budget 99999999999999999999 for ever and read
// --seed -1 as 2^64 - 1), with one short line naming the flag's range.
TEST_F(RedarmBinary, NumbersOutsideTheirFlagsRangeAreRefused) {
  const std::string out = " --out " + (dir_ / "run").string();
  const std::string longs = "1..9223372036854775807", seeds = "0..18446744073709551615";
  const std::vector<std::pair<std::string, std::string>> refused = {
      {"--budget 99999999999999999999", "--budget: must be a whole number in " + longs},
      {"--budget 0", "--budget: must be a whole number in " + longs + " (got 0)"},
      {"--seed -1", "--seed: must be a whole number in " + seeds + " (got -1)"},
      {"--seed 99999999999999999999999", "--seed: must be a whole number in " + seeds},
      {"--stagnation-window -1", "--stagnation-window: must be a whole number in " + seeds},
      {"--checkpoint-every 0", "--checkpoint-every: must be a whole number in " + longs + " (got 0)"},
      {"--threads 1000", "--threads: must be a whole number in 1..256 (got 1000)"},
      {"--threads 0", "--threads: must be a whole number in 1..256 (got 0)"},
      {"--episode-steps 2147483648", "--episode-steps: must be a whole number in 1..2147483647"},
      {"--pop-size 1.5", "--pop-size: must be a whole number in 1..2147483647 (got 1.5)"},
  };
  for (const auto& [flags, message] : refused) {
    expect_error(flags + out, message);
    EXPECT_LT(run(flags + out).err.size(), 120u) << flags;
  }
  EXPECT_FALSE(fs::exists(dir_ / "run"));
  // The edges of a range are accepted, and a leading zero is decimal, not octal.
  const fs::path good = write_file("good.csv", constant_genome_row("0.3") + "\n");
  const fs::path results = dir_ / "r.csv";
  ASSERT_EQ(run("--eval " + good.string() + " --threads 256 --episode-steps 010 --out " + results.string()).exit_code,
            0);
  EXPECT_EQ(run("--algo rnd --budget 1 --seed 18446744073709551615 --out " + (dir_ / "seed").string()).exit_code, 0);
  const fs::path ten = dir_ / "ten.csv";
  ASSERT_EQ(run("--eval " + good.string() + " --episode-steps 10 --out " + ten.string()).exit_code, 0);
  EXPECT_EQ(slurp(results), slurp(ten));
}

TEST_F(RedarmBinary, BadGenomeFilesAreOneLineErrors) {
  const std::string good_row = constant_genome_row("0.1");
  const fs::path out = dir_ / "results.csv";
  const fs::path short_row = write_file("short.csv", good_row + "\n0.1,0.2\n");
  expect_error("--eval " + short_row.string() + " --out " + out.string(), "short.csv:2: expected 228 genes, found 2");
  std::string with_nan = good_row;
  with_nan.replace(0, 3, "nan");
  const fs::path nan_row = write_file("nan.csv", with_nan + "\n");
  expect_error("--eval " + nan_row.string() + " --out " + out.string(), "nan.csv:1: gene 0 is not finite");
  const fs::path word = write_file("word.csv", good_row + "\n" + "x" + good_row.substr(3) + "\n");
  expect_error("--eval " + word.string() + " --out " + out.string(), "word.csv:2: gene 0 is not a number");
  expect_error("--eval " + (dir_ / "missing.csv").string() + " --out " + out.string(), "cannot read");
  EXPECT_FALSE(fs::exists(out));
}

// A replay reads genomes, not a search's settings: a flag it would ignore is
// refused, naming it; the flags both modes read are taken.
TEST_F(RedarmBinary, ReplayRefusesTheFlagsOfASearch) {
  const fs::path good = write_file("good.csv", constant_genome_row("0.2") + "\n");
  const std::string replay = "--eval " + good.string() + " --out " + (dir_ / "results.csv").string() + " ";
  for (const std::string flag : {"--algo ns", "--budget 10", "--seed 3", "--metrics-every 5", "--checkpoint-every 5",
                                 "--pop-size 10", "--sigma 0.5", "--novelty-k 3", "--chunk-size 50",
                                 "--me-batch 10", "--cmame-ranking released"})
    expect_error(replay + flag,
                 "--eval replays the genomes as given; only a search reads " + flag.substr(0, flag.find(' ')));
  expect_error(replay + "--budget 10 --seed 3", "only a search reads --budget, --seed");
  EXPECT_FALSE(fs::exists(dir_ / "results.csv"));
  const Result taken = run(replay + "--threads 1 --episode-steps 20 --reward-mode stop --quiet --overwrite");
  EXPECT_EQ(taken.exit_code, 0) << taken.err;
  EXPECT_TRUE(fs::exists(dir_ / "results.csv"));
}

// A first row is a header only if no cell of it is a number: a typo in the
// first genome is an error, not a header that drops the genome.
TEST_F(RedarmBinary, OnlyARowWithoutNumbersIsAHeader) {
  const std::string good_row = constant_genome_row("0.1");
  std::string names = "g0";
  for (int g = 1; g < 228; ++g) names += ",g" + std::to_string(g);
  const fs::path out = dir_ / "results.csv";
  const auto replayed_rows = [&](const std::string& name, const std::string& text) {
    const Result result = run("--eval " + write_file(name, text).string() + " --overwrite --out " + out.string());
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return read_csv(out.string()).size() - 1;
  };
  EXPECT_EQ(replayed_rows("named.csv", names + "\n" + good_row + "\n" + good_row + "\n"), 2u);
  EXPECT_EQ(replayed_rows("words.csv", constant_genome_row("gene") + "\n" + good_row + "\n"), 1u);
  EXPECT_EQ(replayed_rows("bare.csv", good_row + "\n" + good_row + "\n"), 2u);
  // A byte order mark (spreadsheet exports) before a header or before a genome.
  EXPECT_EQ(replayed_rows("bom_named.csv", "\xEF\xBB\xBF" + names + "\n" + good_row + "\n"), 1u);
  EXPECT_EQ(replayed_rows("bom_bare.csv", "\xEF\xBB\xBF" + good_row + "\n" + good_row + "\n"), 2u);
  const fs::path typo = write_file("typo.csv", "0.1x" + good_row.substr(3) + "\n" + good_row + "\n");
  expect_error("--eval " + typo.string() + " --overwrite --out " + out.string(),
               "typo.csv:1: gene 0 is not a number: '0.1x'");
}

// A cell too big for a double (1e400) is a number all the same: a first row
// of them is a genome to refuse, not a header that silently drops it.
TEST_F(RedarmBinary, AFirstRowOfOutOfRangeNumbersIsAGenomeNotAHeader) {
  const fs::path huge = write_file("huge.csv", constant_genome_row("1e400") + "\n" + constant_genome_row("0.1") + "\n");
  const fs::path out = dir_ / "results.csv";
  expect_error("--eval " + huge.string() + " --out " + out.string(), "huge.csv:1: gene 0 is out of a double's range: '1e400'");
  EXPECT_FALSE(fs::exists(out));
}

// A line and a cell are bounded: a line of commas, or a file without line
// ends (/dev/zero), is refused once the bound is passed, without reading it
// whole (the address space is limited to show it; sanitized binaries need theirs).
TEST_F(RedarmBinary, ALineOrACellPastItsBoundIsRefusedWithoutReadingItWhole) {
  const fs::path out = dir_ / "results.csv";
  const fs::path commas = write_file("commas.csv", std::string(1 << 20, ',') + "\n");
  expect_error("--eval " + commas.string() + " --out " + out.string(), "commas.csv:1: the line is longer than");
  std::string long_cell = constant_genome_row("0.1");
  long_cell.replace(0, 3, "0." + std::string(300, '1'));
  const fs::path cell = write_file("cell.csv", long_cell + "\n");
  expect_error("--eval " + cell.string() + " --out " + out.string(), "cell.csv:1: gene 0 is longer than");
#if defined(SERENE_SANITIZED_BINARIES)
  const std::string limit;
#else
  const std::string limit = "ulimit -v 400000; ";
#endif
  const Result zeros = run_command(limit + binary_ + " --eval /dev/zero --out " + out.string());
  EXPECT_EQ(zeros.exit_code, 2) << zeros.err;
  EXPECT_NE(zeros.err.find("/dev/zero:1: the line is longer than"), std::string::npos) << zeros.err;
  EXPECT_FALSE(fs::exists(out));
}

// The results file's folder must be writable, found before any genome is
// replayed: bad input, exit code 2, as for a run folder.
TEST_F(RedarmBinary, AResultsFolderThatCannotBeWrittenIsBadInput) {
  const fs::path good = write_file("good.csv", constant_genome_row("0") + "\n");
  expect_error("--eval " + good.string() + " --out /proc/self/results.csv", "/proc/self is not writable");
}

TEST_F(RedarmBinary, EarlierResultsAreNeverOverwrittenByMistake) {
  const fs::path run_dir = dir_ / "earlier";
  fs::create_directories(run_dir);
  std::ofstream(run_dir / "metrics.csv") << "precious\n";
  expect_error("--budget 200 --out " + run_dir.string(), "not empty");
  EXPECT_EQ(slurp(run_dir / "metrics.csv"), "precious\n");

  const fs::path results = dir_ / "results.csv";
  std::ofstream(results) << "precious\n";
  const fs::path good = write_file("good.csv", constant_genome_row("0") + "\n");
  expect_error("--eval " + good.string() + " --out " + results.string(), "exists");
  EXPECT_EQ(slurp(results), "precious\n");

  // With --overwrite the same commands replace the results.
  EXPECT_EQ(run("--budget 200 --overwrite --out " + run_dir.string()).exit_code, 0);
  EXPECT_NE(slurp(run_dir / "metrics.csv"), "precious\n");
  EXPECT_EQ(run("--eval " + good.string() + " --overwrite --out " + results.string()).exit_code, 0);
  EXPECT_EQ(csv_header(slurp(results)), "bd_x,bd_y,reward,area,stop_step");
}

TEST_F(RedarmBinary, UnwritableOutputIsAnError) {
  const fs::path file = dir_ / "a_file";
  std::ofstream(file) << "x";
  expect_error("--budget 200 --out " + (file / "run").string(), "--out");
  expect_error("--budget 200 --out " + file.string(), "not a folder");
}

TEST_F(RedarmBinary, EpisodeStepsOverrideReachesTheSimulator) {
  const fs::path good = write_file("good.csv", constant_genome_row("0.3") + "\n");
  const fs::path results = dir_ / "r.csv";
  ASSERT_EQ(run("--eval " + good.string() + " --episode-steps 3 --out " + results.string()).exit_code, 0);
  const auto rows = read_csv(results.string());
  EXPECT_EQ(rows.at(1).fields.at(4), "-1");  // 3 steps: too short to stop
  expect_error("--eval " + good.string() + " --episode-steps 0 --overwrite --out " + results.string(),
               "--episode-steps");
}

}  // namespace
}  // namespace serene

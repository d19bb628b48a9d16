// The one error line of docs/cli.md, "Errors": at most 240 characters
// whatever the input, control characters escaped so that a path or a cell
// never splits or cuts it, and the unexpected arguments in their order.
#include <gtest/gtest.h>

#include "cli/error_line.hpp"
#include "support/task_binary_test.hpp"

namespace serene {
namespace {

namespace fs = std::filesystem;
using serene::testing::Result;

TEST(ErrorLine, IsTheMessageAfterTheProgramWhenShort) {
  EXPECT_EQ(error_line("serene_redarm", "--budget: must be a whole number"),
            "serene_redarm: error: --budget: must be a whole number");
}

TEST(ErrorLine, LongWordsLoseTheirMiddlesFirst) {
  const std::string path = "/data/" + std::string(300, 'x') + "/seed_1/config.json";
  // 16 characters of the word, then its last 24 (its colon included).
  EXPECT_EQ(error_line("p", "cannot read " + path + ": gone"),
            "p: error: cannot read /data/" + std::string(10, 'x') + "..." + std::string(4, 'x') +
                "/seed_1/config.json: gone");
}

TEST(ErrorLine, ALongListLosesItsMiddleKeepingBothEnds) {
  std::string differences = "settings differ:";
  for (int i = 0; i < 100; ++i) differences += " field_" + std::to_string(i) + " (1, 2);";
  const std::string line = error_line("p", differences + " start again");
  EXPECT_EQ(line.size(), kMaxErrorLineChars);
  EXPECT_EQ(line.rfind("p: error: settings differ: field_0 (1, 2);", 0), 0u) << line;
  EXPECT_NE(line.find(" ... "), std::string::npos) << line;
  const std::string end = "field_99 (1, 2); start again";
  EXPECT_EQ(line.substr(line.size() - end.size()), end) << line;
}

TEST(ErrorLine, EscapesControlCharactersAndCutsNoEscapeNorCharacter) {
  EXPECT_EQ(error_line("p", std::string("a\nb\r\t\0c\x7f", 8)), "p: error: a\\nb\\r\\t\\x00c\\x7f");
  // Every cut falls between two characters as printed: a NUL's \x00, an e acute's two bytes.
  for (const std::string& unit : {std::string(1, '\0'), std::string("\xC3\xA9")}) {
    std::string message;
    for (int i = 0; i < 300; ++i) message += unit + " ";
    const std::string line = error_line("p", message);
    EXPECT_LE(line.size(), kMaxErrorLineChars);
    const std::string printed = escape_control_characters(unit);
    for (std::size_t at = std::string("p: error: ").size(); at < line.size();) {
      if (line.compare(at, printed.size(), printed) == 0) {
        at += printed.size();
      } else {
        EXPECT_TRUE(line[at] == ' ' || line[at] == '.') << line;
        ++at;
      }
    }
  }
}

class ErrorLines : public serene::testing::TaskBinaryTest {
 protected:
  ErrorLines() : TaskBinaryTest(SERENE_REDARM_BINARY, "serene_redarm") {}

  // An arm genome file (228 genes) whose first gene is `first`.
  fs::path genome_file(const std::string& name, const std::string& first) const {
    std::string row = first;
    for (int g = 1; g < 228; ++g) row += ",0.1";
    return write_file(name, row + "\n");
  }
};

TEST_F(ErrorLines, ALongMessageIsCutToTheLimit) {
  const fs::path deep = dir_ / std::string(200, 'a') / std::string(200, 'b');
  fs::create_directories(deep.parent_path());
  write_file(deep.lexically_relative(dir_).string(), "a file, not a folder");
  const Result result = run("--budget 10 --out " + deep.string());
  EXPECT_EQ(result.exit_code, 2);
  ASSERT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
  EXPECT_LE(result.err.size() - 1, 240u) << result.err;
  // The middle of the path goes; its start and what is wrong stay.
  EXPECT_EQ(result.err.rfind("serene_redarm: error: --out " + dir_.string().substr(0, 16) + "...bbb", 0), 0u)
      << result.err;
  const std::string end = "bbb is a regular file, not a folder\n";
  EXPECT_EQ(result.err.substr(result.err.size() - end.size()), end) << result.err;
  // A campaign's line too.
  const Result campaign = run_command(std::string(SERENE_CAMPAIGN_BINARY) + " --budget 10 --tasks " +
                                      std::string(500, 'x') + " --out " + (dir_ / "c").string());
  EXPECT_EQ(campaign.exit_code, 2);
  EXPECT_LE(campaign.err.size() - 1, 240u) << campaign.err;
}

TEST_F(ErrorLines, ControlCharactersInPathsAndCellsAreEscaped) {
  const fs::path out = dir_ / "results.csv";
  const fs::path cr = genome_file("cr.csv", std::string("1\r2"));
  expect_error("--eval " + cr.string() + " --out " + out.string(), "gene 0 is not a number: '1\\r2'");
  const fs::path nul = genome_file("nul.csv", std::string("1\0002", 3));
  expect_error("--eval " + nul.string() + " --out " + out.string(), "gene 0 is not a number: '1\\x002'");
  // A file named with a line break, given as --out: one line, the break escaped.
  const fs::path broken = write_file("run\nfolder", "a file, not a folder");
  expect_error("--budget 10 --out '" + broken.string() + "'", "run\\nfolder is a regular file, not a folder");
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(ErrorLines, UnexpectedArgumentsAreListedInTheirOrder) {
  const std::string out = " --out " + (dir_ / "run").string();
  expect_error("--budget 10 first second third" + out,
               "The following arguments were not expected: first second third");
  const Result campaign =
      run_command(std::string(SERENE_CAMPAIGN_BINARY) + " --budget 10 first second" + out);
  EXPECT_EQ(campaign.exit_code, 2);
  EXPECT_NE(campaign.err.find("not expected: first second"), std::string::npos) << campaign.err;
  const Result run_flags = run_command(std::string(SERENE_CAMPAIGN_BINARY) + " --budget 10" + out + " -- one two");
  EXPECT_EQ(run_flags.exit_code, 2);
  EXPECT_NE(run_flags.err.find("not expected: one two"), std::string::npos) << run_flags.err;
  EXPECT_FALSE(fs::exists(dir_ / "run"));
}

}  // namespace
}  // namespace serene

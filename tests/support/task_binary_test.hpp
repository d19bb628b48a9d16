#pragma once
// Runs a task binary as a researcher does, capturing exit code and output.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace serene::testing {

namespace fs = std::filesystem;

struct Result {
  int exit_code;
  std::string out;
  std::string err;
};

inline std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline std::string csv_header(const std::string& text) { return text.substr(0, text.find('\n')); }

// The pieces of `line` between separators (a CSV row's cells, a file's lines).
inline std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  for (std::string cell; std::getline(stream, cell, separator);) cells.push_back(cell);
  return cells;
}

// How many times `what` occurs in `text` (overlaps counted).
inline std::size_t occurrences(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A fresh temporary folder per test and the binary under test.
class TaskBinaryTest : public ::testing::Test {
 protected:
  TaskBinaryTest(std::string binary, std::string program) : binary_(std::move(binary)), program_(std::move(program)) {}

  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("serene_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Result run(const std::string& arguments) const { return run_command(binary_ + " " + arguments); }

  // Any shell command, its output captured like run()'s.
  Result run_command(const std::string& shell_command) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string command = shell_command + " >" + out.string() + " 2>" + err.string() + " </dev/null";
    const int status = std::system(command.c_str());
    Result result{WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
    fs::remove(out);
    fs::remove(err);
    return result;
  }

  // Bad input: exit code 2 and exactly one line on stderr naming `what`.
  void expect_error(const std::string& arguments, const std::string& what) const {
    SCOPED_TRACE(arguments);
    const Result result = run(arguments);
    EXPECT_EQ(result.exit_code, 2);
    expect_one_error_line(result.err);
    EXPECT_NE(result.err.find(what), std::string::npos) << result.err;
  }

  // docs/cli.md's error line: "<program>: error: ...", one line of at most
  // 240 characters, with no control character in it.
  void expect_one_error_line(const std::string& err) const {
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_EQ(err.rfind(program_ + ": error: ", 0), 0u) << err;
    const std::string line = err.substr(0, err.find('\n'));
    EXPECT_LE(line.size(), 240u) << err;
    EXPECT_TRUE(std::none_of(line.begin(), line.end(), [](char c) { return c >= 0 && c < 0x20; })) << err;
  }

  fs::path write_file(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path;
  }

  std::string binary_;
  std::string program_;
  fs::path dir_;
};

}  // namespace serene::testing

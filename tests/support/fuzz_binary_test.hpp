#pragma once
// A binary fed mutated inputs: each run under a hang guard, each outcome
// held to the rule of docs/cli.md#errors (a clean result, or one error line
// with the documented exit code).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "support/input_mutator.hpp"
#include "support/task_binary_test.hpp"

namespace serene::testing {

class FuzzBinaryTest : public TaskBinaryTest {
 protected:
  using TaskBinaryTest::TaskBinaryTest;

  // Far above what one case takes, even in the sanitizer build on a loaded
  // machine; a case that takes longer hangs.
  static constexpr int kHangSeconds = 60;

  // run(), but killed after kHangSeconds (exit code 124: `timeout`'s), run in
  // `folder` if given.
  Result run_guarded(const std::string& arguments, const fs::path& folder = {}) const {
    const std::string guard = "timeout -k 5 " + std::to_string(kHangSeconds) + " " + binary_ + " " + arguments;
    return run_command(folder.empty() ? guard : "cd " + folder.string() + " && " + guard);
  }

  // A mutated input's outcome: exit 0, or one of `error_codes` with exactly
  // one line on stderr, "<program>: error: ...". Returns whether it failed
  // (so that the caller checks that nothing was written).
  bool expect_clean_or_one_error_line(const Result& result, const std::vector<int>& error_codes) const {
    EXPECT_NE(result.exit_code, 124) << "hung: killed after " << kHangSeconds << " s";
    if (result.exit_code == 0) return false;
    EXPECT_NE(std::find(error_codes.begin(), error_codes.end(), result.exit_code), error_codes.end())
        << "exit code " << result.exit_code << "; stderr: " << printable(result.err, 2000);
    SCOPED_TRACE(printable(result.err, 2000));
    expect_one_error_line(result.err);
    return true;
  }
};

// A shell word: the text in single quotes, so that any bytes but NUL pass.
inline std::string shell_quoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

}  // namespace serene::testing

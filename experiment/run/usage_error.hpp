#pragma once
// How the task binary's parts (task_binary.cpp, run_session.cpp, resume.cpp)
// tell bad input from a failure while running: bad input, found before any
// work, is a UsageError, exit code 2 (a failure while running: 1).
#include <stdexcept>

namespace serene {

// Bad input, found before any work: exit code 2 (a failure while running: 1).
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What `check` throws (a bad setting, map or genome file, an --out that must
// not be written) is bad input.
template <class Check>
auto as_usage_error(Check&& check) {
  try {
    return check();
  } catch (const std::runtime_error& error) {
    throw UsageError(error.what());
  } catch (const std::invalid_argument& error) {
    throw UsageError(error.what());
  }
}

}  // namespace serene

#pragma once
// A binary started as a child process, for tests that interrupt it (SIGKILL,
// SIGTERM) while it runs.
#include <fcntl.h>
#include <spawn.h>
#include <sys/types.h>

#include <string>
#include <vector>

extern char** environ;

namespace serene::testing {

// Starts `program` with `arguments`, its stdout discarded and its stderr
// written to `stderr_path`. Returns the child's pid, or -1 if it could not start.
inline pid_t spawn_child(const std::string& program, const std::vector<std::string>& arguments,
                         const std::string& stderr_path = "/dev/null") {
  std::vector<char*> argv{const_cast<char*>(program.c_str())};
  for (const std::string& argument : arguments) argv.push_back(const_cast<char*>(argument.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return failed ? -1 : pid;
}

}  // namespace serene::testing

#pragma once
// Launching a binary over 2 MPI ranks on this machine (tests built with MPI
// only: SERENE_MPIEXEC), and stopping a launch midway. As root Open MPI needs
// --allow-run-as-root, and 2 ranks on 2 cores --oversubscribe.
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace serene::testing {

// Prefix of a command that runs it over 2 ranks.
inline std::string two_ranks(const std::string& command) {
  return std::string(SERENE_MPIEXEC) + " --allow-run-as-root --oversubscribe -n 2 " + command;
}

// The lines of stderr that are the program's (mpirun adds its own banners).
inline std::vector<std::string> error_lines(const std::string& err, const std::string& program) {
  std::vector<std::string> lines;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(program + ": ", 0) == 0) lines.push_back(line);
  return lines;
}

// A bash script that starts `launch` in the background, waits until `ready`
// is a non-empty file (60 s at most) and `settle` seconds more, then runs the
// shell command `action` ($launcher is the launched process), and ends with
// the launcher's exit code.
inline std::string when_ready_script(const std::string& launch, const std::filesystem::path& ready,
                                     const std::string& action, double settle = 0.0) {
  return launch + " &\nlauncher=$!\nfor _ in $(seq 3000); do [ -s " + ready.string() +
         " ] && break; sleep 0.02; done\nsleep " + std::to_string(settle) + "\n" + action + "\nwait $launcher\n";
}

// when_ready_script's action is to send `signal` (e.g. "KILL") to the
// launched process itself (rank < 0) or to MPI rank `rank` (found by its Open
// MPI rank among the launcher's children).
inline std::string stop_when_ready_script(const std::string& launch, const std::filesystem::path& ready,
                                          const std::string& signal, int rank, double settle = 0.0) {
  const std::string action =
      rank < 0 ? "kill -" + signal + " $launcher"
               : "for child in $(pgrep -P $launcher); do\n"
                 "  if tr '\\0' '\\n' < /proc/$child/environ | grep -qx OMPI_COMM_WORLD_RANK=" +
                     std::to_string(rank) + "; then kill -" + signal + " $child; fi\ndone";
  return when_ready_script(launch, ready, action, settle);
}

}  // namespace serene::testing

#pragma once
// The command line every task binary shares: experiment mode (--algo ...
// --out DIR, run_session.hpp; --resume DIR, resume.hpp) and replay mode
// (--eval GENOMES.csv --out RESULTS.csv). A task binary only gives its
// TaskBinding; the algorithms are the registry's.
#include <string>
#include <vector>

#include "experiment/mpi/rank_world.hpp"
#include "experiment/run/run_config.hpp"
#include "experiment/task/task_binding.hpp"

namespace serene {

// Parses the command line, runs, and returns the process exit code: 0 on
// success, 2 on a usage error, 1 on a failure while running. Every error is
// one line on stderr: "serene_<task>: error: ...". Started by an MPI
// launcher, it spreads the run's batches over the ranks (RankWorld).
int run_task_binary(int argc, char** argv, const TaskBinding& task);

// The same from `config` with `command_line` (argv, the program first)
// parsed over it, over a given world; RankWorld() runs the whole run in this
// process whatever the launch (one run per rank of a campaign).
int run_task(const TaskBinding& task, RunConfig config, const std::vector<std::string>& command_line,
             const RankWorld& world);

}  // namespace serene

#pragma once
// One run of a task binary in experiment mode, from its start to its files:
// the algorithm built, the run folder prepared (or, resumed, checked against
// its checkpoint), the budget spent with its metrics, progress line and
// checkpoints, then the archives, tables and summary.json written.
#include <optional>

#include "engine/evaluation.hpp"
#include "experiment/checkpoint/checkpoint_file.hpp"
#include "experiment/run/run_config.hpp"
#include "experiment/task/task_binding.hpp"

namespace serene {

// Runs `config` on `simulator` into config.out and returns the exit code;
// `resumed`: the checkpoint --resume read (prepare_resume(), resume.hpp).
// Bad input is a UsageError (usage_error.hpp).
int run_session(const RunConfig& config, const TaskBinding& task, BatchEvaluator& simulator,
                std::optional<Checkpoint> resumed);

}  // namespace serene

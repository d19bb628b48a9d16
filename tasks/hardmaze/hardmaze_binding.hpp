#pragma once
// HardMaze as a task of the shared command line (serene_hardmaze, serene_campaign).
#include "experiment/task/task_binding.hpp"

namespace serene {

// Its binding; its settings live in the run's PluginSettings.
TaskBinding hardmaze_binding();

}  // namespace serene

#pragma once
// The ant maze as a task of the shared command line (serene_antmaze, serene_campaign).
#include "experiment/task/task_binding.hpp"

namespace serene {

// Its binding; its settings live in the run's PluginSettings.
TaskBinding antmaze_binding();

}  // namespace serene

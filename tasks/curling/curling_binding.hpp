#pragma once
// Curling as a task of the shared command line (serene_curling, serene_campaign).
#include "experiment/task/task_binding.hpp"

namespace serene {

// Its binding; its settings live in the run's PluginSettings.
TaskBinding curling_binding();

}  // namespace serene

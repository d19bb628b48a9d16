#pragma once
// The arm as a task of the shared command line (serene_redarm, serene_campaign).
#include "experiment/task/task_binding.hpp"

namespace serene {

// Its binding; its settings live in the run's PluginSettings.
TaskBinding redarm_binding();

}  // namespace serene

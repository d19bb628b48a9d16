#pragma once
// HardMaze as a task of the shared command line (serene_hardmaze, serene_campaign).
#include "experiment/task_binary.hpp"

namespace serene {

// A fresh binding owning its flag values, so that several runs can coexist.
TaskBinding hardmaze_binding();

}  // namespace serene

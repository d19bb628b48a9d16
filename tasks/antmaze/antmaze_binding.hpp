#pragma once
// The ant maze as a task of the shared command line (serene_antmaze, serene_campaign).
#include "experiment/task_binary.hpp"

namespace serene {

// A fresh binding owning its flag values, so that several runs can coexist.
TaskBinding antmaze_binding();

}  // namespace serene

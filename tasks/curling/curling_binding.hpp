#pragma once
// Curling as a task of the shared command line (serene_curling, serene_campaign).
#include "experiment/task_binary.hpp"

namespace serene {

// A fresh binding owning its flag values, so that several runs can coexist.
TaskBinding curling_binding();

}  // namespace serene

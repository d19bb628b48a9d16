#pragma once
// The arm as a task of the shared command line (serene_redarm, serene_campaign).
#include "experiment/task_binary.hpp"

namespace serene {

// A fresh binding owning its flag values, so that several runs can coexist.
TaskBinding redarm_binding();

}  // namespace serene

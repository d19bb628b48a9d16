#pragma once
// The tasks this build can run (the ant maze only with MuJoCo) and a fresh
// binding of each, for serene_campaign and the Python module.
#include <string>
#include <vector>

#include "experiment/run/task_binary.hpp"

namespace serene {

// Every task of the project, built or not (budgets may name any of them).
std::vector<std::string> known_task_names();
std::vector<std::string> built_task_names();
// Throws std::invalid_argument for a name not in built_task_names().
TaskBinding make_task_binding(const std::string& name);

}  // namespace serene

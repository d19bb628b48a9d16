#include "apps/campaign/task_registry.hpp"

#include <stdexcept>

#include "tasks/curling/curling_binding.hpp"
#include "tasks/hardmaze/hardmaze_binding.hpp"
#include "tasks/redarm/redarm_binding.hpp"
#ifdef SERENE_WITH_ANTMAZE
#include "tasks/antmaze/antmaze_binding.hpp"
#endif

namespace serene {

namespace {

struct TaskEntry {
  std::string name;
  TaskBinding (*binding)();  // null: not built here
};

// Every task of the project, in the order --tasks lists them.
const std::vector<TaskEntry>& task_entries() {
  static const std::vector<TaskEntry> entries = {
      {"redarm", redarm_binding},
      {"hardmaze", hardmaze_binding},
      {"curling", curling_binding},
#ifdef SERENE_WITH_ANTMAZE
      {"antmaze", antmaze_binding},
#else
      {"antmaze", nullptr},  // needs MuJoCo
#endif
  };
  return entries;
}

}  // namespace

std::vector<std::string> known_task_names() {
  std::vector<std::string> names;
  for (const TaskEntry& entry : task_entries()) names.push_back(entry.name);
  return names;
}

std::vector<std::string> built_task_names() {
  std::vector<std::string> names;
  for (const TaskEntry& entry : task_entries())
    if (entry.binding) names.push_back(entry.name);
  return names;
}

TaskBinding make_task_binding(const std::string& name) {
  for (const TaskEntry& entry : task_entries())
    if (entry.name == name && entry.binding) return entry.binding();
  throw std::invalid_argument("task " + name + " is not built here");
}

}  // namespace serene

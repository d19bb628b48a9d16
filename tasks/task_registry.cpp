#include "tasks/task_registry.hpp"

#include <stdexcept>

namespace serene {

// The tasks every build has, in the order --tasks lists them: X(x) stands for
// the binding x_binding(), defined in tasks/x/x_binding.cpp. Adding a task is
// one entry here. The ant maze, built only with MuJoCo, comes last.
#define SERENE_TASKS(X) \
  X(redarm)             \
  X(hardmaze)           \
  X(curling)

#define SERENE_DECLARE_BINDING(x) TaskBinding x##_binding();
SERENE_TASKS(SERENE_DECLARE_BINDING)
#ifdef SERENE_WITH_ANTMAZE
SERENE_DECLARE_BINDING(antmaze)
#endif
#undef SERENE_DECLARE_BINDING

namespace {

struct TaskEntry {
  std::string name;
  TaskBinding (*binding)();  // null: not built here
};

const std::vector<TaskEntry>& task_entries() {
#define SERENE_ENTRY(x) {#x, x##_binding},
  static const std::vector<TaskEntry> entries = {
      SERENE_TASKS(SERENE_ENTRY)
#ifdef SERENE_WITH_ANTMAZE
      SERENE_ENTRY(antmaze)
#else
      {"antmaze", nullptr},  // needs MuJoCo
#endif
  };
#undef SERENE_ENTRY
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

#include "apps/campaign/task_registry.hpp"

#include <stdexcept>

#include "tasks/curling/curling_binding.hpp"
#include "tasks/hardmaze/hardmaze_binding.hpp"
#include "tasks/redarm/redarm_binding.hpp"
#ifdef SERENE_WITH_ANTMAZE
#include "tasks/antmaze/antmaze_binding.hpp"
#endif

namespace serene {

std::vector<std::string> known_task_names() { return {"redarm", "hardmaze", "curling", "antmaze"}; }

std::vector<std::string> built_task_names() {
#ifdef SERENE_WITH_ANTMAZE
  return {"redarm", "hardmaze", "curling", "antmaze"};
#else
  return {"redarm", "hardmaze", "curling"};
#endif
}

TaskBinding make_task_binding(const std::string& name) {
  if (name == "redarm") return redarm_binding();
  if (name == "hardmaze") return hardmaze_binding();
  if (name == "curling") return curling_binding();
#ifdef SERENE_WITH_ANTMAZE
  if (name == "antmaze") return antmaze_binding();
#endif
  throw std::invalid_argument("task " + name + " is not built here");
}

}  // namespace serene

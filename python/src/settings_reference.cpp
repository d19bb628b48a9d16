#include "python/src/settings_reference.hpp"

#include <pybind11/stl.h>

#include "algorithms/bindings/algorithm_binding.hpp"
#include "tasks/task_registry.hpp"

namespace serene {

namespace {

py::list entries(const std::vector<SettingInfo>& infos) {
  py::list list;
  for (const SettingInfo& info : infos) {
    py::dict entry;
    entry["keyword"] = info.keyword();
    entry["flag"] = info.words.flag;
    entry["section"] = info.words.section;
    entry["key"] = info.words.key;
    entry["kind"] = std::string(kind_name(info.kind));
    entry["range"] = info.range;
    entry["choices"] = info.choices;
    entry["default"] = info.default_text;
    entry["help"] = info.words.help;
    entry["symbol"] = info.words.symbol;
    entry["recorded_when_default"] = info.recorded_when_default;
    list.append(entry);
  }
  return list;
}

}  // namespace

py::dict settings_reference() {
  py::dict algorithms, tasks;
  for (const AlgorithmBinding& binding : algorithm_bindings())
    algorithms[py::str(binding.name)] = entries(infos_of(binding.settings));
  for (const std::string& name : built_task_names())
    tasks[py::str(name)] = entries(infos_of(make_task_binding(name).settings));
  py::dict reference;
  reference["shared"] = entries(infos_of(shared_settings_schema()));
  reference["algorithms"] = algorithms;
  reference["tasks"] = tasks;
  return reference;
}

}  // namespace serene

#pragma once
// The own settings of the plug-ins of a run (its task, its algorithms), each
// a struct of the plug-in's own type, held by the harness without naming the
// type: one value per type, the type's defaults until set. Copies are deep.
#include <any>
#include <map>
#include <typeindex>

namespace serene {

class PluginSettings {
 public:
  // The value, created with its defaults on first use; the reference stays
  // valid for the life of this object (command-line options bind to it).
  template <typename Settings>
  Settings& get() {
    std::any& slot = slots_[std::type_index(typeid(Settings))];
    if (!slot.has_value()) slot = Settings{};
    return std::any_cast<Settings&>(slot);
  }
  template <typename Settings>
  Settings value() const {
    const auto found = slots_.find(std::type_index(typeid(Settings)));
    return found == slots_.end() ? Settings{} : std::any_cast<const Settings&>(found->second);
  }

 private:
  std::map<std::type_index, std::any> slots_;
};

}  // namespace serene

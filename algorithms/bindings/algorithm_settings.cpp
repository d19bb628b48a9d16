#include "algorithms/bindings/algorithm_binding.hpp"

namespace serene {

void describe_algorithm_settings(const AlgorithmBinding& binding, const PluginSettings& own,
                                 const ProblemInfo& problem, nlohmann::json& algorithm_settings) {
  write_settings(binding.settings, own, algorithm_settings);
  binding.resolve(own, problem, algorithm_settings);
}

void read_algorithm_settings(const AlgorithmBinding& binding, const nlohmann::json& algorithm_settings,
                             PluginSettings& own) {
  read_settings(binding.settings, algorithm_settings, own);
}

void check_algorithm_settings(const AlgorithmBinding& binding, const PluginSettings& own) {
  check_settings(binding.settings, own);
  binding.check(own);
}

}  // namespace serene

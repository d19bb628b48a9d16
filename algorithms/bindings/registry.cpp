#include <stdexcept>

#include "algorithms/bindings/algorithm_binding.hpp"

namespace serene {

// Each defined in its <algorithm>_binding.cpp.
AlgorithmBinding novelty_search_binding();
AlgorithmBinding random_search_binding();
AlgorithmBinding serene_binding();
AlgorithmBinding nsga2_binding();
AlgorithmBinding map_elites_binding();
AlgorithmBinding cma_me_binding();

const std::vector<AlgorithmBinding>& algorithm_bindings() {
  static const std::vector<AlgorithmBinding> bindings = {novelty_search_binding(), random_search_binding(),
                                                         serene_binding(),         nsga2_binding(),
                                                         map_elites_binding(),     cma_me_binding()};
  return bindings;
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const AlgorithmBinding& binding : algorithm_bindings()) names.push_back(binding.name);
  return names;
}

std::string default_algorithm_name() { return "serene"; }

const AlgorithmBinding& find_algorithm(const std::string& name) {
  for (const AlgorithmBinding& binding : algorithm_bindings())
    if (binding.name == name) return binding;
  std::string choices;
  for (const std::string& known : algorithm_names()) choices += (choices.empty() ? "" : ", ") + known;
  throw std::invalid_argument("unknown algorithm '" + name + "' (expected one of: " + choices + ")");
}

}  // namespace serene

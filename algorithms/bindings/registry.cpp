#include <stdexcept>

#include "algorithms/bindings/algorithm_binding.hpp"

namespace serene {

// Every algorithm, in the order --algo lists them: X(x) stands for the
// binding x_binding(), defined in x_binding.cpp. Adding an algorithm is one
// entry here.
#define SERENE_ALGORITHMS(X) \
  X(novelty_search)          \
  X(random_search)           \
  X(serene)                  \
  X(nsga2)                   \
  X(map_elites)              \
  X(cma_me)

#define SERENE_DECLARE_BINDING(x) AlgorithmBinding x##_binding();
SERENE_ALGORITHMS(SERENE_DECLARE_BINDING)
#undef SERENE_DECLARE_BINDING

const std::vector<AlgorithmBinding>& algorithm_bindings() {
#define SERENE_BINDING(x) x##_binding(),
  static const std::vector<AlgorithmBinding> bindings = {SERENE_ALGORITHMS(SERENE_BINDING)};
#undef SERENE_BINDING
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

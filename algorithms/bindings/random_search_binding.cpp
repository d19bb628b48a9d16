#include "algorithms/bindings/algorithm_binding.hpp"
#include "algorithms/random_search.hpp"

namespace serene {

AlgorithmBinding random_search_binding() { return shared_settings_only<RandomSearch>("rnd"); }

}  // namespace serene

#include "algorithms/bindings/algorithm_binding.hpp"
#include "algorithms/novelty_search.hpp"

namespace serene {

AlgorithmBinding novelty_search_binding() { return shared_settings_only<NoveltySearch>("ns"); }

}  // namespace serene

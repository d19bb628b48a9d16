#include "algorithms/bindings/algorithm_binding.hpp"
#include "algorithms/nsga2.hpp"

namespace serene {

AlgorithmBinding nsga2_binding() { return shared_settings_only<Nsga2>("nsga2"); }

}  // namespace serene

# Each algorithm as the experiment harness sees it (flags, checks, config.json
# part, factory), and the registry that lists them.
add_library(serene_algorithm_bindings STATIC
  cma_me_binding.cpp
  map_elites_binding.cpp
  novelty_search_binding.cpp
  nsga2_binding.cpp
  random_search_binding.cpp
  registry.cpp
  serene_binding.cpp
)
target_link_libraries(serene_algorithm_bindings PUBLIC serene_algorithms CLI11::CLI11 nlohmann_json::nlohmann_json)

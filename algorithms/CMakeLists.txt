add_library(serene_algorithms STATIC
  cma_es.cpp
  cma_me.cpp
  crowding.cpp
  emitter.cpp
  evaluation_budget.cpp
  genome_ops.cpp
  grid_archive.cpp
  improvement.cpp
  map_elites.cpp
  novelty.cpp
  novelty_search.cpp
  nsga2.cpp
  optimizing_emitter.cpp
  pareto.cpp
  policy_set.cpp
  random_search.cpp
  serene.cpp
  stagnation.cpp
)
target_link_libraries(serene_algorithms PUBLIC serene_engine Eigen3::Eigen PRIVATE nanoflann::nanoflann)
# CMA-ES's linear algebra stays on the algorithm's single thread: Eigen would
# otherwise split products over OpenMP threads, and its blocking (so the sums'
# order) would depend on the thread count.
target_compile_definitions(serene_algorithms PUBLIC EIGEN_DONT_PARALLELIZE)
add_subdirectory(bindings)

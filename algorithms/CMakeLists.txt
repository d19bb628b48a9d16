# Every .cpp here is part of the library: an algorithm's files need no line of their own.
file(GLOB algorithm_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(serene_algorithms STATIC ${algorithm_sources})
target_link_libraries(serene_algorithms PUBLIC serene_engine Eigen3::Eigen PRIVATE nanoflann::nanoflann)
# CMA-ES's linear algebra stays on the algorithm's single thread: Eigen would
# otherwise split products over OpenMP threads, and its blocking (so the sums'
# order) would depend on the thread count.
target_compile_definitions(serene_algorithms PUBLIC EIGEN_DONT_PARALLELIZE)
serene_install(serene_algorithms)
add_subdirectory(bindings)

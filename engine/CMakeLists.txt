add_library(serene_engine STATIC
  bd_grid.cpp
  episode_runner.cpp
  json_fields.cpp
  reward_area_fields.cpp
  task_file.cpp
  network.cpp
  parallel.cpp
  random.cpp
  reward_areas.cpp
)
target_include_directories(serene_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(serene_engine PUBLIC OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
# The SLP vectorizer is off project-wide (CMakeLists: it drops HardMaze's float
# roundings). The network is double arithmetic only, and vectorized it keeps every
# operation and its order, so it gets the vectorizer back: each layer's outputs are
# summed in pairs (the same run files for every task, compared; 2 % fewer instructions
# in the Curling benchmark).
set_source_files_properties(network.cpp PROPERTIES COMPILE_OPTIONS "-ftree-slp-vectorize")

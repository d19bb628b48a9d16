add_library(serene_engine STATIC
  asset_path.cpp
  bd_columns.cpp
  bd_grid.cpp
  episode_runner.cpp
  json_fields.cpp
  reward_area_fields.cpp
  task_file.cpp
  network.cpp
  parallel.cpp
  physical_memory.cpp
  random.cpp
  reward_areas.cpp
)
target_include_directories(serene_engine PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                 $<INSTALL_INTERFACE:${SERENE_INSTALL_INCLUDEDIR}>)
# Installed binaries find the shipped assets from their own folder (find_asset()).
file(RELATIVE_PATH assets_from_bin "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/serene")
set_source_files_properties(asset_path.cpp PROPERTIES COMPILE_DEFINITIONS "SERENE_ASSETS_FROM_BIN=\"${assets_from_bin}\"")
target_link_libraries(serene_engine PUBLIC OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
serene_install(serene_engine)
# The SLP vectorizer is off project-wide (CMakeLists: it drops HardMaze's float
# roundings). The network is double arithmetic only, and vectorized it keeps every
# operation and its order, so it gets the vectorizer back: each layer's outputs are
# summed in pairs (the same run files for every task, compared; 2 % fewer instructions
# in the Curling benchmark).
set_source_files_properties(network.cpp PROPERTIES COMPILE_OPTIONS "-ftree-slp-vectorize")

# The command line, run folder and output files shared by every task binary.
add_library(serene_experiment STATIC
  atomic_file.cpp
  batch_split.cpp
  checkpoint_file.cpp
  content_hash.cpp
  csv.cpp
  evaluation_journal.cpp
  exclusive_lock.cpp
  genome_file.cpp
  journal_evaluator.cpp
  metrics_log.cpp
  output_dir.cpp
  progress.cpp
  replay.cpp
  resume.cpp
  run_config.cpp
  run_files.cpp
  run_metrics.cpp
  run_results.cpp
  run_session.cpp
  settings_differences.cpp
  task_binary.cpp
  task_file_option.cpp
  task_settings.cpp
  version.cpp
)
# The version is defined on version.cpp alone, and the commit in a file of its own
# rewritten at every build when it changes: a new commit recompiles one file.
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS "SERENE_VERSION=\"${PROJECT_VERSION}\"")
find_program(GIT_EXECUTABLE git)
set(build_commit_file "${CMAKE_CURRENT_BINARY_DIR}/build_commit.cpp")
add_custom_target(serene_build_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGIT=${GIT_EXECUTABLE} -DOUTPUT=${build_commit_file}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_commit.cmake
  BYPRODUCTS ${build_commit_file}
  COMMENT "Recording the git commit of the build")
target_sources(serene_experiment PRIVATE ${build_commit_file})
add_dependencies(serene_experiment serene_build_commit)
target_link_libraries(serene_experiment PUBLIC serene_algorithm_bindings serene_cli serene_engine CLI11::CLI11 nlohmann_json::nlohmann_json)
# One run over several MPI ranks (SERENE_WITH_MPI); without MPI the world is
# always this process alone.
if(MPI_CXX_FOUND)
  target_sources(serene_experiment PRIVATE mpi_batches.cpp rank_world_mpi.cpp)
  target_link_libraries(serene_experiment PUBLIC MPI::MPI_CXX)
else()
  target_sources(serene_experiment PRIVATE rank_world_alone.cpp)
endif()
serene_install(serene_experiment)

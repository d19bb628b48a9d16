# The harness every task binary shares, one library over its parts' folders:
# files/ (atomic writes, CSV, locks, hashes, the genome file), checkpoint/ (the
# evaluation journal and checkpoint.bin), mpi/ (a run's batches over ranks),
# metrics/ (metrics.csv's rows and the progress line), task/ (how a task plugs
# in), output/ (the run folder and what a run writes) and run/ (a run from its
# configuration and command line to its end: session, resume, replay).
add_library(serene_experiment STATIC
  checkpoint/checkpoint_file.cpp
  checkpoint/evaluation_journal.cpp
  checkpoint/journal_evaluator.cpp
  files/atomic_file.cpp
  files/content_hash.cpp
  files/csv.cpp
  files/exclusive_lock.cpp
  files/genome_file.cpp
  metrics/metrics_log.cpp
  metrics/progress.cpp
  metrics/run_metrics.cpp
  mpi/batch_split.cpp
  output/output_dir.cpp
  output/run_files.cpp
  output/run_results.cpp
  run/replay.cpp
  run/resume.cpp
  run/run_config.cpp
  run/run_session.cpp
  run/settings_differences.cpp
  run/task_binary.cpp
  run/version.cpp
  task/task_file_option.cpp
  task/task_settings.cpp
)
# The version is defined on run/version.cpp alone, and the commit in a file of its own
# rewritten at every build when it changes: a new commit recompiles one file.
set_source_files_properties(run/version.cpp PROPERTIES COMPILE_DEFINITIONS "SERENE_VERSION=\"${PROJECT_VERSION}\"")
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
  target_sources(serene_experiment PRIVATE mpi/mpi_batches.cpp mpi/rank_world_mpi.cpp)
  target_link_libraries(serene_experiment PUBLIC MPI::MPI_CXX)
else()
  target_sources(serene_experiment PRIVATE mpi/rank_world_alone.cpp)
endif()
serene_install(serene_experiment)

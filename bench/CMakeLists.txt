# Every *_bench.cpp here is part of serene_bench; bench_main.cpp is its main (--version, then Google Benchmark's).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
# The ant maze needs MuJoCo (SERENE_WITH_MUJOCO).
if(NOT mujoco_FOUND)
  list(FILTER bench_sources EXCLUDE REGEX "/antmaze[^/]*_bench\\.cpp$")
endif()
add_executable(serene_bench ${bench_sources} bench_main.cpp)
# nanoflann 1.4.3's dynamic index leaves a bounding box it never reads uninitialised.
target_compile_options(serene_bench PRIVATE -Wno-maybe-uninitialized)
target_link_libraries(serene_bench PRIVATE serene_task_curling serene_task_hardmaze serene_task_redarm serene_experiment serene_algorithms nanoflann::nanoflann benchmark::benchmark)
if(mujoco_FOUND)
  target_link_libraries(serene_bench PRIVATE serene_task_antmaze)
endif()

# The MPI spread's batch latency (bench/README.md, "MPI: batch latency of the spread"); run by scripts/bench-spread.sh.
if(MPI_CXX_FOUND)
  add_executable(serene_spread_latency spread_latency.cpp)
  target_link_libraries(serene_spread_latency PRIVATE serene_task_hardmaze serene_task_redarm serene_experiment)
  if(mujoco_FOUND)
    target_link_libraries(serene_spread_latency PRIVATE serene_task_antmaze)
    target_compile_definitions(serene_spread_latency PRIVATE SERENE_BENCH_ANTMAZE)
  endif()
endif()

# The Curling agreement study (docs/tasks/curling.md, "Agreement on what the experiment sees"): SoA against Box2D.
add_executable(curling_agreement curling_agreement.cpp)
target_link_libraries(curling_agreement PRIVATE serene_task_curling serene_algorithms serene_cli serene_experiment)
target_compile_definitions(curling_agreement PRIVATE SERENE_CURLING_GOLDEN="${PROJECT_SOURCE_DIR}/tests/data/curling_golden.csv")

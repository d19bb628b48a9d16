# Every *_test.cpp here is part of the suite.
file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
# The ant maze needs MuJoCo (SERENE_WITH_MUJOCO).
if(NOT mujoco_FOUND)
  list(FILTER test_sources EXCLUDE REGEX "/antmaze[^/]*_test\\.cpp$")
endif()
# One run over MPI ranks (SERENE_WITH_MPI): its tests launch mpiexec.
if(NOT MPI_CXX_FOUND)
  list(FILTER test_sources EXCLUDE REGEX "/mpi[^/]*_test\\.cpp$")
endif()
# The sanitizer build leaves out the files none of whose tests it runs (below):
# the runs under mpirun, the plots and the claims tables.
if(SERENE_SANITIZE)
  list(FILTER test_sources EXCLUDE REGEX "/(mpi[^/]*|campaign_plot|paper_claims)_test\\.cpp$")
endif()
add_executable(serene_tests ${test_sources} support/golden_csv.cpp)
# The sanitizers instrument the project's code (its libraries, binaries and
# module), not the test files': these compile without them (they were 40 % of
# the sanitizer build) and link the same runtimes, so every library function
# a test calls is checked as before.
# SERENE_SANITIZED_BINARIES tells them that the binaries they start are.
# Eigen allocates by hand where AddressSanitizer is on (its Memory.h): the
# test files must make the same choice as the libraries they share matrices with.
if(SERENE_SANITIZE)
  target_compile_options(serene_tests PRIVATE -fno-sanitize=all)
  target_compile_definitions(serene_tests PRIVATE SERENE_SANITIZED_BINARIES EIGEN_MALLOC_ALREADY_ALIGNED=0)
endif()
target_include_directories(serene_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The headers nearly every test includes, parsed once for the ~80 files
# instead of in each (a third of a test file's compile time).
target_precompile_headers(serene_tests PRIVATE <gtest/gtest.h> <nlohmann/json.hpp> <filesystem> <string> <vector>)
target_link_libraries(serene_tests PRIVATE serene_task_curling serene_task_hardmaze serene_task_redarm serene_experiment
  serene_task_registry serene_campaign_lib GTest::gtest_main)
target_compile_definitions(serene_tests PRIVATE
  SERENE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SERENE_REDARM_BINARY="$<TARGET_FILE:serene_redarm>"
  SERENE_HARDMAZE_BINARY="$<TARGET_FILE:serene_hardmaze>"
  SERENE_CURLING_BINARY="$<TARGET_FILE:serene_curling>"
  SERENE_CAMPAIGN_BINARY="$<TARGET_FILE:serene_campaign>"
  SERENE_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts"
  SERENE_HARDMAZE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/tasks/hardmaze/examples")
add_dependencies(serene_tests serene_redarm serene_hardmaze serene_curling serene_campaign)
if(MPI_CXX_FOUND)
  target_compile_definitions(serene_tests PRIVATE SERENE_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()
# The benchmarks' --version (version_cli_test.cpp), where they are built (bench/CMakeLists.txt).
if(SERENE_BUILD_BENCH)
  target_compile_definitions(serene_tests PRIVATE SERENE_BENCH_BINARY="$<TARGET_FILE:serene_bench>"
    SERENE_CURLING_AGREEMENT_BINARY="$<TARGET_FILE:curling_agreement>")
  add_dependencies(serene_tests serene_bench curling_agreement)
  if(MPI_CXX_FOUND)
    target_compile_definitions(serene_tests PRIVATE SERENE_SPREAD_LATENCY_BINARY="$<TARGET_FILE:serene_spread_latency>")
    add_dependencies(serene_tests serene_spread_latency)
  endif()
endif()
if(mujoco_FOUND)
  target_link_libraries(serene_tests PRIVATE serene_task_antmaze)
  target_compile_definitions(serene_tests PRIVATE SERENE_ANTMAZE_BINARY="$<TARGET_FILE:serene_antmaze>")
  add_dependencies(serene_tests serene_antmaze)
endif()

include(GoogleTest)
if(SERENE_SANITIZE)
  # The sanitizer job's subset (scripts/test-sanitize.sh), label "sanitize":
  # every test but the slowest, whose code the others run too (the ant's long
  # replay; CMA-ES descending Rosenbrock in 100 dimensions, 32 s under the
  # sanitizers, where the sphere in 100 takes 5; NS against random search
  # over whole runs, 17 s). Nor are the files left out above built: the plots
  # and the claims tables test Python scripts, and under mpirun Open MPI's
  # plug-ins leak at exit from modules LeakSanitizer cannot name, so no
  # suppression matches them (the normal suite runs all of these).
  # The cache holds only a filter of one's own, so that a build tree follows
  # this default when it changes.
  set(SERENE_SANITIZE_TESTS "" CACHE STRING "GoogleTest filter of the tests a sanitizer build runs (empty: the default)")
  set(sanitize_tests "${SERENE_SANITIZE_TESTS}")
  if(NOT sanitize_tests)
    set(sanitize_tests
        "*:-AntmazeGoldenSlow.*:CmaEs.DescendsRosenbrockIn100Dimensions:NoveltySearch.ExploresTheArmBetterThanRandomSearch")
  endif()
  gtest_discover_tests(serene_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${sanitize_tests}"
                       PROPERTIES LABELS sanitize)
else()
  gtest_discover_tests(serene_tests DISCOVERY_TIMEOUT 60)
endif()

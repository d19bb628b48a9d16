cmake_minimum_required(VERSION 3.18)
project(serene LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Bit-exact agreement with the original simulators (docs/spec.md §1): -O2, no FP
# contraction, no fast-math, no -march=native.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
# GCC 12's SLP vectorizer drops float roundings such as
# (double)(float)(a * b) when it pairs two such expressions: HardMaze's
# libfastsim arithmetic then drifts by an ulp. Keep it off.
add_compile_options(-ffp-contract=off -fno-tree-slp-vectorize -Wall -Wextra)

# AddressSanitizer and UndefinedBehaviorSanitizer, for the CI's sanitizer job
# (scripts/test-sanitize.sh). GCC leaves float-cast-overflow out of
# "undefined"; a NaN or huge double cast to an index is just what bad input
# produces. Every finding stops the process: none is only printed.
option(SERENE_SANITIZE "Build with -fsanitize=address,undefined,float-cast-overflow" OFF)
if(SERENE_SANITIZE)
  set(sanitize_flags -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
  add_compile_options(${sanitize_flags} -fno-omit-frame-pointer -g1)
  add_link_options(${sanitize_flags})
endif()

set(SERENE_WITH_MUJOCO AUTO CACHE STRING "Build the ant-maze task: AUTO (if libmujoco-dev is found), ON or OFF")
set_property(CACHE SERENE_WITH_MUJOCO PROPERTY STRINGS AUTO ON OFF)
set(SERENE_WITH_MPI AUTO CACHE STRING "Spread a run's batches over MPI ranks: AUTO (if an MPI library is found), ON or OFF")
set_property(CACHE SERENE_WITH_MPI PROPERTY STRINGS AUTO ON OFF)
option(SERENE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SERENE_BUILD_BENCH "Build serene_bench (Google Benchmark)" ON)

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(nanoflann REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
if(NOT SERENE_WITH_MUJOCO STREQUAL "OFF")
  find_package(mujoco QUIET)
  if(SERENE_WITH_MUJOCO STREQUAL "ON" AND NOT mujoco_FOUND)
    message(FATAL_ERROR "SERENE_WITH_MUJOCO=ON but MuJoCo was not found (apt-get install libmujoco-dev)")
  endif()
endif()

if(NOT SERENE_WITH_MPI STREQUAL "OFF")
  # Only MPI's C API is used: its deprecated C++ bindings stay out of the headers.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX QUIET)
  if(SERENE_WITH_MPI STREQUAL "ON" AND NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "SERENE_WITH_MPI=ON but MPI was not found (apt-get install libopenmpi-dev openmpi-bin)")
  endif()
endif()

add_subdirectory(engine)
add_subdirectory(algorithms)
add_subdirectory(experiment)
add_subdirectory(tasks)
add_subdirectory(apps/campaign)

if(SERENE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SERENE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

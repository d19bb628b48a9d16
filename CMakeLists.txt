cmake_minimum_required(VERSION 3.18)
# The one definition of the version: the file VERSION, which pyproject.toml also reads.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/VERSION" serene_version LIMIT_COUNT 1)
project(serene LANGUAGES CXX VERSION ${serene_version})
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/VERSION")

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
  # -O1, as AddressSanitizer advises: the same checks, in about half -O2's
  # compile time for the template-heavy code (the sanitizer job's build is
  # most of CI's time), and no value changes without fast-math (the golden
  # tests pass in this build).
  set(CMAKE_CXX_FLAGS_RELEASE "-O1 -DNDEBUG")
endif()

set(SERENE_WITH_MUJOCO AUTO CACHE STRING "Build the ant-maze task: AUTO (if libmujoco-dev is found), ON or OFF")
set_property(CACHE SERENE_WITH_MUJOCO PROPERTY STRINGS AUTO ON OFF)
set(SERENE_WITH_MPI AUTO CACHE STRING "Spread a run's batches over MPI ranks: AUTO (if an MPI library is found), ON or OFF")
set_property(CACHE SERENE_WITH_MPI PROPERTY STRINGS AUTO ON OFF)
set(SERENE_BUILD_PYTHON AUTO CACHE STRING "Build the Python module serene: AUTO (if pybind11 and NumPy are found), ON or OFF")
set_property(CACHE SERENE_BUILD_PYTHON PROPERTY STRINGS AUTO ON OFF)
option(SERENE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SERENE_BUILD_BENCH "Build serene_bench (Google Benchmark)" ON)

include(GNUInstallDirs)
# Headers install under include/serene, included as "engine/...", "algorithms/...".
set(SERENE_INSTALL_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}/serene")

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

# Whether the building machine runs x86-64-v3 code (AVX2): the defaults of the
# options that build a task's hot loops for it (SERENE_SOA_X86_64_V3, SERENE_ARM_X86_64_V3,
# SERENE_ANT_X86_64_V3).
include(CheckCXXSourceRuns)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"x86-64-v3\") ? 0 : 1; }"
                      SERENE_BUILD_MACHINE_HAS_X86_64_V3)

# The compile options of a task's hot loops in a Release build: -O3, with
# -march=x86-64-v3 when `arch_option` (SERENE_SOA_X86_64_V3, ...) is on, then
# ARGN. The sanitizer build leaves them out and compiles these files at its
# -O1 like the rest: the sanitizers check the same code, and the -O3 files
# were a tenth of that build's time (docs/development.md, "CI time").
function(serene_hot_loop_options out arch_option)
  set(options -O3)
  if(${arch_option})
    list(APPEND options -march=x86-64-v3)
  endif()
  list(APPEND options ${ARGN})
  if(SERENE_SANITIZE)
    set(${out} "" PARENT_SCOPE)
  else()
    set(${out} "$<$<CONFIG:Release>:${options}>" PARENT_SCOPE)
  endif()
endfunction()

# Libraries join the exported package as serene::<name without "serene_">
# (serene_algorithms: serene::algorithms); executables go to bin/.
# docs/install.md describes the installed tree.
function(serene_install)
  foreach(target IN LISTS ARGN)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "EXECUTABLE")
      install(TARGETS ${target} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    else()
      string(REGEX REPLACE "^serene_" "" export_name ${target})
      set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
      install(TARGETS ${target} EXPORT serene-targets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
    endif()
  endforeach()
endfunction()

if(NOT SERENE_BUILD_PYTHON STREQUAL "OFF")
  # Debian's interpreter, the one python3-numpy installs into (a python3 earlier
  # on PATH, e.g. pyenv's, may have no NumPy); -DPython_EXECUTABLE= overrides it.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module NumPy QUIET)
  if(Python_FOUND AND Python_NumPy_FOUND)
    find_package(pybind11 CONFIG QUIET)
  endif()
  if(NOT pybind11_FOUND AND SERENE_BUILD_PYTHON STREQUAL "ON")
    message(FATAL_ERROR "SERENE_BUILD_PYTHON=ON but pybind11 or NumPy was not found (apt-get install pybind11-dev python3-numpy)")
  endif()
endif()

add_subdirectory(engine)
add_subdirectory(cli)
add_subdirectory(algorithms)
add_subdirectory(experiment)
add_subdirectory(tasks)
add_subdirectory(apps/campaign)

# The headers, as the source tree lays them out.
install(DIRECTORY engine cli algorithms experiment tasks apps DESTINATION ${SERENE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp")
# find_package(serene): the targets, and the packages their link interfaces name.
include(CMakePackageConfigHelpers)
set(serene_config_dir "${CMAKE_INSTALL_LIBDIR}/cmake/serene")
install(EXPORT serene-targets NAMESPACE serene:: DESTINATION ${serene_config_dir})
set(SERENE_PACKAGE_WITH_MPI ${MPI_CXX_FOUND})
set(SERENE_PACKAGE_WITH_MUJOCO ${mujoco_FOUND})
configure_package_config_file(cmake/serene-config.cmake.in "${PROJECT_BINARY_DIR}/serene-config.cmake"
                              INSTALL_DESTINATION ${serene_config_dir})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/serene-config-version.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/serene-config.cmake" "${PROJECT_BINARY_DIR}/serene-config-version.cmake"
        DESTINATION ${serene_config_dir})

if(SERENE_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SERENE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(pybind11_FOUND)
  add_subdirectory(python)
endif()

# The ant maze needs MuJoCo (SERENE_WITH_MUJOCO): without it, no target here.
if(NOT mujoco_FOUND)
  return()
endif()

# Debian's mujoco::mujoco also names /usr/include/libqhull_r/, a folder that
# none of its dependencies installs and that CMake refuses when it is missing.
get_target_property(mujoco_include_dirs mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(mujoco_existing_include_dirs)
foreach(dir IN LISTS mujoco_include_dirs)
  if(EXISTS "${dir}")
    list(APPEND mujoco_existing_include_dirs "${dir}")
  endif()
endforeach()
set_property(TARGET mujoco::mujoco PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${mujoco_existing_include_dirs}")

add_library(serene_task_antmaze STATIC
  ant_model.cpp
  ant_simulator.cpp
  antmaze_evaluator.cpp
  contact_pairs.cpp
  mujoco_errors.cpp
  reset_noise.cpp
  soa_ant_batch.cpp
  soa_ant_collide.cpp
  soa_ant_dynamics.cpp
  soa_ant_model.cpp
  soa_ant_solver.cpp
)
target_link_libraries(serene_task_antmaze PUBLIC serene_engine mujoco::mujoco)
# The SoA backend's physics at -O3, and for x86-64-v3 (AVX2) when the building
# machine has it: no value changes (-ffp-contract=off keeps FMA out; --eval
# output compared byte for byte), with fewer instructions (bench/README.md,
# "Ant maze"). Turn SERENE_ANT_X86_64_V3 off for binaries that must run on
# older processors.
option(SERENE_ANT_X86_64_V3 "Build the ant's SoA physics for x86-64-v3 (same results, faster)"
       ${SERENE_BUILD_MACHINE_HAS_X86_64_V3})
serene_hot_loop_options(soa_ant_options SERENE_ANT_X86_64_V3)
set_source_files_properties(soa_ant_batch.cpp soa_ant_collide.cpp soa_ant_solver.cpp
                            PROPERTIES COMPILE_OPTIONS "${soa_ant_options}")
# The lanes (soa_ant_lanes.hpp) are short fixed loops that GCC unrolls before
# its loop vectoriser sees them: only the SLP vectoriser, off elsewhere for a
# float rounding it drops (top-level CMakeLists.txt), packs them. This file
# has no float: the same numbers, checked byte for byte.
serene_hot_loop_options(soa_ant_dynamics_options SERENE_ANT_X86_64_V3 -ftree-slp-vectorize)
set_source_files_properties(soa_ant_dynamics.cpp PROPERTIES COMPILE_OPTIONS "${soa_ant_dynamics_options}")
# The model ships with the project (default_model_path(): installed, share/serene);
# --model points elsewhere.
target_compile_definitions(serene_task_antmaze PRIVATE
  SERENE_ANTMAZE_MODEL="${CMAKE_CURRENT_SOURCE_DIR}/assets/ant_maze.xml"
  SERENE_ANTMAZE_BOX_WALLS_MODEL="${CMAKE_CURRENT_SOURCE_DIR}/assets/ant_maze_box_walls.xml")

# The task as seen by the shared command line, for serene_antmaze and serene_campaign.
add_library(serene_binding_antmaze STATIC antmaze_binding.cpp)
target_link_libraries(serene_binding_antmaze PUBLIC serene_experiment PRIVATE serene_task_antmaze)
set_property(GLOBAL APPEND PROPERTY SERENE_TASK_BINDINGS serene_binding_antmaze)  # serene_campaign links it

add_executable(serene_antmaze main.cpp)
target_link_libraries(serene_antmaze PRIVATE serene_binding_antmaze)
serene_install(serene_task_antmaze serene_binding_antmaze serene_antmaze)
install(FILES assets/ant_maze.xml assets/ant_maze_box_walls.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/serene)

# The SoA backend's physics: SoaTables and the phases of its step.
set(soa_physics_sources
  arm_against_corner.cpp
  soa_active_set.cpp
  soa_closed_forms.cpp
  soa_islands.cpp
  soa_position_correction.cpp
  soa_tables.cpp
  soa_time_of_impact.cpp
  soa_touches.cpp
)
add_library(serene_task_curling STATIC
  box2d_table.cpp
  curling_evaluator.cpp
  outcome_statistics.cpp
  ${soa_physics_sources}
)
target_link_libraries(serene_task_curling PUBLIC serene_engine PRIVATE box2d::box2d)

# The task as seen by the shared command line, for serene_curling and serene_campaign.
add_library(serene_binding_curling STATIC curling_binding.cpp)
target_link_libraries(serene_binding_curling PUBLIC serene_experiment PRIVATE serene_task_curling)
set_property(GLOBAL APPEND PROPERTY SERENE_TASK_BINDINGS serene_binding_curling)  # serene_campaign links it

add_executable(serene_curling main.cpp)
target_link_libraries(serene_curling PRIVATE serene_binding_curling)
serene_install(serene_task_curling serene_binding_curling serene_curling)

# The SoA physics has no original to match bit for bit, and -O3 changes no value here
# (no fast-math, no contraction: the same run files, checked): 1 to 10 % faster (bench/README.md, "Curling").
# It is also built for x86-64-v3 (AVX2, three-operand instructions) when the building
# machine has it: -ffp-contract=off keeps FMA out, so every value stays the same (run files
# compared), with 6 % fewer instructions. Turn SERENE_SOA_X86_64_V3 off for binaries that
# must run on older processors.
option(SERENE_SOA_X86_64_V3 "Build Curling's SoA physics for x86-64-v3 (same results, faster)"
       ${SERENE_BUILD_MACHINE_HAS_X86_64_V3})
serene_hot_loop_options(soa_options SERENE_SOA_X86_64_V3)
set_source_files_properties(${soa_physics_sources} PROPERTIES COMPILE_OPTIONS "${soa_options}")

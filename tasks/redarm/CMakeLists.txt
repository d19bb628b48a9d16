add_library(serene_task_redarm STATIC
  arm_batch.cpp
  arm_kinematics.cpp
  redarm_evaluator.cpp
)
target_link_libraries(serene_task_redarm PUBLIC serene_engine)

# The task as seen by the shared command line, for serene_redarm and serene_campaign.
add_library(serene_binding_redarm STATIC redarm_binding.cpp)
target_link_libraries(serene_binding_redarm PUBLIC serene_experiment PRIVATE serene_task_redarm)
set_property(GLOBAL APPEND PROPERTY SERENE_TASK_BINDINGS serene_binding_redarm)  # serene_campaign links it

add_executable(serene_redarm main.cpp)
target_link_libraries(serene_redarm PRIVATE serene_binding_redarm)

# The step's hot loops (the legality tests, branch-free over vectors of 4
# doubles; the joints' divisions) vectorise when built for x86-64-v3 (AVX2) at
# -O3, with no value changed (no FMA contraction, -ffp-contract=off; run files
# compared): 1.5 times the env steps per CPU-second (bench/README.md,
# "Redundant arm"). Turn SERENE_ARM_X86_64_V3 off for binaries that must run
# on older processors.
option(SERENE_ARM_X86_64_V3 "Build the arm's step for x86-64-v3 (same results, faster)"
       ${SERENE_BUILD_MACHINE_HAS_X86_64_V3})
if(SERENE_ARM_X86_64_V3)
  serene_hot_loop_options(arm_options SERENE_ARM_X86_64_V3)
  set_source_files_properties(arm_kinematics.cpp arm_batch.cpp PROPERTIES COMPILE_OPTIONS "${arm_options}")
endif()
serene_install(serene_task_redarm serene_binding_redarm serene_redarm)

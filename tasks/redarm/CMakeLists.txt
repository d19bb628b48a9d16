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
serene_install(serene_task_redarm serene_binding_redarm serene_redarm)

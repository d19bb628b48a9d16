add_library(serene_task_curling STATIC
  box2d_table.cpp
  curling_evaluator.cpp
  outcome_statistics.cpp
  soa_table.cpp
)
target_link_libraries(serene_task_curling PUBLIC serene_engine PRIVATE serene_algorithms box2d::box2d)

# The task as seen by the shared command line, for serene_curling and serene_campaign.
add_library(serene_binding_curling STATIC curling_binding.cpp)
target_link_libraries(serene_binding_curling PUBLIC serene_experiment PRIVATE serene_task_curling)

add_executable(serene_curling main.cpp)
target_link_libraries(serene_curling PRIVATE serene_binding_curling)

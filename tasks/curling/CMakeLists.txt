add_library(serene_task_curling STATIC
  box2d_table.cpp
  curling_evaluator.cpp
  outcome_statistics.cpp
  soa_table.cpp
)
target_link_libraries(serene_task_curling PUBLIC serene_engine PRIVATE serene_algorithms box2d::box2d)

add_executable(serene_curling main.cpp)
target_link_libraries(serene_curling PRIVATE serene_task_curling serene_experiment)

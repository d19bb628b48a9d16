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

# The SoA physics has no original to match bit for bit, and -O3 changes no value here
# (no fast-math, no contraction: the same run files, checked): 1 to 10 % faster (bench/README.md).
set_source_files_properties(soa_table.cpp PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Release>:-O3>")

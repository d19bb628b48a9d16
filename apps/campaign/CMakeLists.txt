# serene_campaign: a grid of runs of every task binding, in one process or shared
# out over MPI ranks (each run whole on one rank).
add_library(serene_campaign_lib STATIC
  campaign_folder.cpp
  campaign_grid.cpp
  campaign_lock.cpp
  campaign_runner.cpp
  campaign_tally.cpp
  run_command.cpp
  run_folder.cpp
  task_registry.cpp
)
# Every task binding tasks/ built (each task's CMakeLists adds its own).
get_property(task_bindings GLOBAL PROPERTY SERENE_TASK_BINDINGS)
target_link_libraries(serene_campaign_lib PUBLIC serene_experiment PRIVATE ${task_bindings})
if(mujoco_FOUND)
  target_compile_definitions(serene_campaign_lib PRIVATE SERENE_WITH_ANTMAZE)
endif()

add_executable(serene_campaign main.cpp)
target_link_libraries(serene_campaign PRIVATE serene_campaign_lib)
serene_install(serene_campaign_lib serene_campaign)

# serene_campaign: a grid of runs of every task binding, in one process or shared
# out over MPI ranks (each run whole on one rank).
add_library(serene_campaign_lib STATIC
  campaign_folder.cpp
  campaign_grid.cpp
  campaign_runner.cpp
  campaign_tally.cpp
  run_command.cpp
  run_folder.cpp
  task_registry.cpp
)
target_link_libraries(serene_campaign_lib PUBLIC serene_experiment
  PRIVATE serene_binding_redarm serene_binding_hardmaze serene_binding_curling)
if(mujoco_FOUND)
  target_link_libraries(serene_campaign_lib PRIVATE serene_binding_antmaze)
  target_compile_definitions(serene_campaign_lib PRIVATE SERENE_WITH_ANTMAZE)
endif()

add_executable(serene_campaign main.cpp)
target_link_libraries(serene_campaign PRIVATE serene_campaign_lib)

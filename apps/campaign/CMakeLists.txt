# serene_campaign: a grid of runs of every task binding (tasks/task_registry.*),
# in one process or shared out over MPI ranks (each run whole on one rank).
add_library(serene_campaign_lib STATIC
  campaign_folder.cpp
  campaign_grid.cpp
  campaign_lock.cpp
  campaign_runner.cpp
  campaign_tally.cpp
  run_command.cpp
  run_folder.cpp
)
target_link_libraries(serene_campaign_lib PUBLIC serene_experiment serene_task_registry)

add_executable(serene_campaign main.cpp)
target_link_libraries(serene_campaign PRIVATE serene_campaign_lib)
serene_install(serene_campaign_lib serene_campaign)

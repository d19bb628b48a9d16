add_library(serene_task_hardmaze STATIC
  hardmaze_evaluator.cpp
  hardmaze_task.cpp
  maze_batch.cpp
  maze_map.cpp
  maze_map_file.cpp
  pbm_image.cpp
  robot_motion.cpp
)
target_link_libraries(serene_task_hardmaze PUBLIC serene_engine)
# The maze ships with the project (default_map_path(): installed, share/serene);
# --map points elsewhere.
target_compile_definitions(serene_task_hardmaze PRIVATE
  SERENE_HARDMAZE_MAP="${CMAKE_CURRENT_SOURCE_DIR}/assets/maze_hard.pbm")

# The task as seen by the shared command line, for serene_hardmaze and serene_campaign.
add_library(serene_binding_hardmaze STATIC hardmaze_binding.cpp)
target_link_libraries(serene_binding_hardmaze PUBLIC serene_experiment PRIVATE serene_task_hardmaze)
set_property(GLOBAL APPEND PROPERTY SERENE_TASK_BINDINGS serene_binding_hardmaze)  # serene_campaign links it

add_executable(serene_hardmaze main.cpp)
target_link_libraries(serene_hardmaze PRIVATE serene_binding_hardmaze)
serene_install(serene_task_hardmaze serene_binding_hardmaze serene_hardmaze)
install(FILES assets/maze_hard.pbm DESTINATION ${CMAKE_INSTALL_DATADIR}/serene)

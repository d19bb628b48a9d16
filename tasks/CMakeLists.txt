# Every folder here with a CMakeLists.txt is a task: adding one needs no line here.
# A task that needs an optional package (the ant maze: MuJoCo) returns early without it.
file(GLOB task_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS task_dirs)
  if(EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()

# Every task binding built here, by name (task_registry.*): serene_campaign's
# grid and the Python module reach the tasks through it.
add_library(serene_task_registry STATIC task_registry.cpp)
get_property(task_bindings GLOBAL PROPERTY SERENE_TASK_BINDINGS)
target_link_libraries(serene_task_registry PUBLIC serene_experiment PRIVATE ${task_bindings})
if(mujoco_FOUND)
  target_compile_definitions(serene_task_registry PRIVATE SERENE_WITH_ANTMAZE)
endif()
serene_install(serene_task_registry)

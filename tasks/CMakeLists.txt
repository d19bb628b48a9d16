# Every folder here with a CMakeLists.txt is a task: adding one needs no line here.
# A task that needs an optional package (the ant maze: MuJoCo) returns early without it.
file(GLOB task_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS task_dirs)
  if(EXISTS "${dir}/CMakeLists.txt")
    add_subdirectory("${dir}")
  endif()
endforeach()

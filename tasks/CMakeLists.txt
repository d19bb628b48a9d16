add_subdirectory(curling)
add_subdirectory(hardmaze)
add_subdirectory(redarm)
# The ant maze needs MuJoCo (SERENE_WITH_MUJOCO).
if(mujoco_FOUND)
  add_subdirectory(antmaze)
endif()

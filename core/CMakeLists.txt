# motion_core: geometry, motion, the bug world, presets. Depends on GLM and nlohmann-json only.
add_library(motion_core STATIC
  pose.cpp
  preset.cpp
  preset_file.cpp
  preset_json.cpp
  preset_bugs.cpp
  quaternion.cpp
  screw.cpp
  decoupled.cpp
  polyscrew.cpp
  polytwist.cpp
  rigid.cpp
  subdivision.cpp
  motion.cpp
  analysis.cpp
  bug_world.cpp
  bug_hash.cpp
  bug_random.cpp
  bug_grid.cpp
  bug_behaviors.cpp
  bug_gait.cpp
  bug_ring.cpp
  bug_step.cpp
)
target_include_directories(motion_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motion_core
  PUBLIC glm::glm
  PRIVATE nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX motionlab_options)

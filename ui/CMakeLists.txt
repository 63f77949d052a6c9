# motionlab_ui: the editor's logic (document, camera, gizmo, panels, scene building). Dear ImGui and
# the core; no GLFW and no OpenGL, so headless tests run it with a null renderer.

add_library(motionlab_ui STATIC
  app_settings.cpp
  bug_scene.cpp
  bug_templates.cpp
  camera.cpp
  document.cpp
  editor.cpp
  editor_bugs.cpp
  editor_files.cpp
  editor_obstacles.cpp
  editor_panels.cpp
  editor_recording.cpp
  editor_twister.cpp
  editor_sweep.cpp
  editor_window.cpp
  file_browser.cpp
  gizmo.cpp
  labels.cpp
  modal_transform.cpp
  picking.cpp
  playground.cpp
  replay.cpp
  scene.cpp
  selection.cpp
  sweep_job.cpp
  video.cpp
  view_gizmo.cpp
)
target_include_directories(motionlab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(motionlab_ui
  PUBLIC motionlab_preset motionlab_drive motionlab_export PkgConfig::IMGUI
  PRIVATE nlohmann_json::nlohmann_json PkgConfig::STB motionlab_options)

# The OpenGL 3.3 renderer: the only code of ours that calls OpenGL.
add_library(motionlab_gl STATIC gl/gl_renderer.cpp gl/unit_meshes.cpp)
target_link_libraries(motionlab_gl PUBLIC motionlab_ui OpenGL::GL PRIVATE motionlab_options)

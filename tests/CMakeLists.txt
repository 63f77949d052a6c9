find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests of core/, one file per area. Labelled "core": the sanitizer preset runs them.
add_executable(motion_core_tests
  pose_test.cpp
  screw_test.cpp
  polyscrew_test.cpp
  subdivision_test.cpp
  preset_test.cpp
  preset_fuzz_test.cpp
  preset_bugs_test.cpp
  bug_physics_test.cpp
  bug_gait_test.cpp
  bug_grid_test.cpp
  bug_world_test.cpp
  alloc_counter.cpp
)
target_link_libraries(motion_core_tests PRIVATE motionlab_preset motionlab_options OpenMP::OpenMP_CXX
  GTest::gtest_main)
# Lets tests find files of the source tree, such as the shipped presets/.
target_compile_definitions(motion_core_tests PRIVATE MOTIONLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(motion_core_tests
  PROPERTIES LABELS core
  DISCOVERY_TIMEOUT 60)

# End-to-end tests of the command-line tool: they run the built binary and parse its output.
add_executable(cli_tests cli_test.cpp cli/help_test.cpp)
target_link_libraries(cli_tests PRIVATE motionlab_preset motionlab_options nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_definitions(cli_tests PRIVATE
  MOTIONLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIONLAB_CLI_PATH="$<TARGET_FILE:motionlab-cli>")
add_dependencies(cli_tests motionlab-cli)
gtest_discover_tests(cli_tests
  PROPERTIES LABELS cli
  DISCOVERY_TIMEOUT 60)

# The editor's logic, headless: Dear ImGui without a backend, the null renderer.
add_executable(ui_tests editor_test.cpp document_test.cpp)
target_link_libraries(ui_tests PRIVATE motionlab_ui motionlab_options GTest::gtest_main)
target_compile_definitions(ui_tests PRIVATE MOTIONLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(ui_tests
  PROPERTIES LABELS ui
  DISCOVERY_TIMEOUT 60)

# End to end: the real editor under xvfb-run (the test starts it), driven by a replay script.
add_executable(editor_e2e_tests editor_e2e_test.cpp)
target_link_libraries(editor_e2e_tests PRIVATE motionlab_ui motionlab_options PkgConfig::STB
  nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(editor_e2e_tests PRIVATE
  MOTIONLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOTIONLAB_EDITOR_PATH="$<TARGET_FILE:motionlab>")
add_dependencies(editor_e2e_tests motionlab)
gtest_discover_tests(editor_e2e_tests
  PROPERTIES LABELS e2e
  DISCOVERY_TIMEOUT 60)

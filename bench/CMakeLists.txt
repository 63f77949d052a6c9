find_package(benchmark REQUIRED)

# Each benchmark program also gets a smoke run in ctest, so they keep building and working.
# The figures come from full runs (scripts/bench), never from the test suite.
function(motionlab_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE motionlab_preset motionlab_options benchmark::benchmark ${ARGN})
  if(MOTIONLAB_BUILD_TESTS)
    add_test(NAME bench.${name}_smoke COMMAND ${name} --benchmark_min_time=0.001)
    set_tests_properties(bench.${name}_smoke PROPERTIES LABELS bench)
  endif()
endfunction()

motionlab_benchmark(motion_bench)
motionlab_benchmark(subdivision_bench)
motionlab_benchmark(bugs_bench)
motionlab_benchmark(editor_bench motionlab_ui)
# Recordings: reads docs/images/overview.png from the source tree.
motionlab_benchmark(recording_bench motionlab_ui PkgConfig::STB)
target_compile_definitions(recording_bench PRIVATE MOTIONLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Meshes: reads the shipped bunny and presets from the source tree.
motionlab_benchmark(mesh_bench)
target_compile_definitions(mesh_bench PRIVATE MOTIONLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
motionlab_benchmark(contact_bench)
# Export: bakes the shipped presets from the source tree (docs/benchmarks.md, "Export").
motionlab_benchmark(export_bench motionlab_export)
target_compile_definitions(export_bench PRIVATE MOTIONLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Presets of hostile shapes up to 64 MiB; the smoke run reads only the 1 MiB ones.
add_executable(preset_bench preset_bench.cpp)
target_link_libraries(preset_bench PRIVATE motionlab_preset motionlab_options benchmark::benchmark)
if(MOTIONLAB_BUILD_TESTS)
  add_test(NAME bench.preset_bench_smoke
    COMMAND preset_bench --benchmark_min_time=0.001 --benchmark_filter=MiB:1$)
  set_tests_properties(bench.preset_bench_smoke PROPERTIES LABELS bench)
endif()

# Contact compared with FCL (docs/benchmarks.md, "Contact: compared with FCL"). FCL is used here
# only, never in core/. Both programs share the random cases and the reference of the tests
# (tests/support/contact_reference.h).
find_package(fcl REQUIRED)
motionlab_benchmark(contact_fcl_bench motionlab_geometry fcl)
target_include_directories(contact_fcl_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
add_executable(contact_fcl_compare contact_fcl_compare.cpp)
target_include_directories(contact_fcl_compare PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(contact_fcl_compare PRIVATE motionlab_geometry motionlab_options fcl)
if(MOTIONLAB_BUILD_TESTS)
  add_test(NAME bench.contact_fcl_compare_smoke COMMAND contact_fcl_compare 3)
  set_tests_properties(bench.contact_fcl_compare_smoke PROPERTIES LABELS bench)
endif()
motionlab_benchmark(twister_bench)


# Swept volumes: the dart along the shipped screwbender preset. The smoke run sweeps at 128
# voxels across only (half a second; the full runs take several).
add_executable(sweep_bench sweep_bench.cpp)
target_link_libraries(sweep_bench PRIVATE motionlab_preset motionlab_options benchmark::benchmark)
target_compile_definitions(sweep_bench PRIVATE MOTIONLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(MOTIONLAB_BUILD_TESTS)
  add_test(NAME bench.sweep_bench_smoke
    COMMAND sweep_bench --benchmark_min_time=0.001 --benchmark_filter=/0/128)
  set_tests_properties(bench.sweep_bench_smoke PROPERTIES LABELS bench)
endif()

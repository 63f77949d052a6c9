find_package(benchmark REQUIRED)

add_executable(motion_bench motion_bench.cpp)
target_link_libraries(motion_bench PRIVATE motion_core motionlab_options benchmark::benchmark)

# Smoke run in ctest: every benchmark runs briefly, so they keep building and working. The
# figures come from a full run (scripts/bench), never from the test suite.
if(MOTIONLAB_BUILD_TESTS)
  add_test(NAME bench.motion_smoke COMMAND motion_bench --benchmark_min_time=0.001)
  set_tests_properties(bench.motion_smoke PROPERTIES LABELS bench)
endif()

# The libFuzzer target of the preset reader, built by the "fuzz" preset (clang, with
# -fsanitize=fuzzer,address,undefined). scripts/fuzz seeds it with presets/ and runs it.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "MOTIONLAB_FUZZ needs clang (libFuzzer); configure with the fuzz preset")
endif()
add_executable(preset_fuzzer preset_fuzzer.cpp)
target_link_libraries(preset_fuzzer PRIVATE motionlab_preset motionlab_options)
target_link_options(preset_fuzzer PRIVATE -fsanitize=fuzzer)

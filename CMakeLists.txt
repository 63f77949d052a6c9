cmake_minimum_required(VERSION 3.25)
project(motionlab VERSION 0.1.0 LANGUAGES CXX)

option(MOTIONLAB_BUILD_TESTS "Build the GoogleTest suites" ON)
option(MOTIONLAB_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(MOTIONLAB_WERROR "Treat compiler warnings as errors" OFF)
option(MOTIONLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MOTIONLAB_FUZZ "Build the libFuzzer target of the preset reader (clang; the fuzz preset)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Everything comes from Debian packages; nothing is downloaded.
find_package(glm REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# OpenMP (GCC's libgomp) shares large subdivision levels between the cores; results do not
# depend on the thread count.
find_package(OpenMP REQUIRED)
# tinyobjloader reads OBJ meshes (core/geometry), in double precision.
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)  # glTF export (core/export)
# OpenVDB (with TBB, which it is built on) holds the level sets of swept volumes; only
# core/geometry/sweep_vdb.cpp includes it. Debian's libopenvdb-dev has no CMake package of its
# own that works without Blosc and Imath finds, so the two libraries are linked directly (their
# headers are in /usr/include).
find_library(OPENVDB_LIBRARY openvdb REQUIRED)
find_library(TBB_LIBRARY tbb REQUIRED)
# Imath's half type appears in OpenVDB's value types (its samplers reference it).
find_library(IMATH_LIBRARY NAMES Imath-3_1 Imath REQUIRED)
# Dear ImGui, GLFW and stb come as Debian packages with pkg-config files.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET GLOBAL imgui)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET GLOBAL glfw3)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)
find_package(OpenGL REQUIRED)

# Warnings and floating-point rules for all of motionlab's own targets.
# -ffp-contract=off keeps a*b+c from being fused, so results do not depend on the optimiser.
add_library(motionlab_options INTERFACE)
target_compile_options(motionlab_options INTERFACE -Wall -Wextra -Wpedantic -ffp-contract=off)
# GCC 12 reports -Wrestrict falsely on "text" + std::string at -O2 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(motionlab_options INTERFACE -Wno-restrict)
endif()
if(MOTIONLAB_WERROR)
  target_compile_options(motionlab_options INTERFACE -Werror)
endif()
if(MOTIONLAB_SANITIZE)
  target_compile_options(motionlab_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(motionlab_options INTERFACE -fsanitize=address,undefined)
endif()
if(MOTIONLAB_FUZZ)
  # libFuzzer's coverage instrumentation in every library; tests/fuzz links its runtime.
  target_compile_options(motionlab_options INTERFACE -fsanitize=fuzzer-no-link)
endif()

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)

if(MOTIONLAB_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MOTIONLAB_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MOTIONLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(MOTIONLAB_BUILD_TESTS)
  # Every C++ file follows the root .clang-format.
  add_test(NAME format.check COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format)
  set_tests_properties(format.check PROPERTIES LABELS format)
endif()

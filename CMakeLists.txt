cmake_minimum_required(VERSION 3.20)
project(bcs_explorer LANGUAGES CXX)

# One project, two presets (CMakePresets.json): `native` (core, the `bcs` tool, tests,
# benchmarks) and `wasm` (core + the web app, built with Debian's Emscripten 3.1.6).
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

include(cmake/third_party.cmake)
if(EMSCRIPTEN)
  include(cmake/wasm_flags.cmake)
endif()

add_subdirectory(core)

# Where tests and benchmarks read their meshes (the one definition of BCS_TEST_DATA_DIR).
add_library(bcs_test_data INTERFACE)
target_compile_definitions(bcs_test_data INTERFACE BCS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
if(EMSCRIPTEN)
  add_subdirectory(web)
  add_subdirectory(tests/wasm)
  add_subdirectory(bench/timings)
else()
  add_subdirectory(cli)
  enable_testing()
  add_subdirectory(tests/core)
  add_subdirectory(bench)
  # libFuzzer targets (tests/fuzz/README.md): clang only, set by the native-asan preset.
  option(BCS_FUZZ "build the libFuzzer targets of tests/fuzz (needs clang with libFuzzer)" OFF)
  if(BCS_FUZZ)
    add_subdirectory(tests/fuzz)
  endif()
endif()

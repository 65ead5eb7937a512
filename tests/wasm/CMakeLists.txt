# The core's GoogleTest suites compiled to wasm and run in Node (tests/wasm/run_core_tests.mjs),
# so the wasm build of core is tested, not only compiled. Same sources as the native
# `core_tests` (tests/core/*_test.cpp) except files named *_cli_test.cpp: those run the
# native `bcs` binary, which does not exist in wasm (BCS_CLI_PATH is "" here).
# GoogleTest itself is compiled from Debian's sources (libgtest-dev ships /usr/src/googletest).
set(gtest_src /usr/src/googletest/googletest)
if(NOT EXISTS "${gtest_src}/src/gtest-all.cc")
  message(FATAL_ERROR "GoogleTest sources missing in ${gtest_src}: apt-get install libgtest-dev")
endif()
add_library(wasm_gtest STATIC "${gtest_src}/src/gtest-all.cc" "${gtest_src}/src/gtest_main.cc")
target_include_directories(wasm_gtest SYSTEM PUBLIC "${gtest_src}/include" PRIVATE "${gtest_src}")
target_link_libraries(wasm_gtest PUBLIC bcs_thirdparty)  # -fexceptions, as core

file(GLOB wasm_test_sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tests/core/*_test.cpp")
list(FILTER wasm_test_sources EXCLUDE REGEX "_cli_test\\.cpp$")
add_executable(core_tests_wasm ${wasm_test_sources})
target_link_libraries(core_tests_wasm PRIVATE bcs_core wasm_gtest)
target_include_directories(core_tests_wasm PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(core_tests_wasm PRIVATE BCS_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
                                                   BCS_CLI_PATH="")
set_target_properties(core_tests_wasm PROPERTIES SUFFIX ".js")
# NODERAWFS: the tests read tests/data from the real file system. EXIT_RUNTIME: gtest's
# return value becomes the process's exit status.
target_link_options(core_tests_wasm PRIVATE
  -O3 "SHELL:-s BINARYEN_EXTRA_PASSES=--one-caller-inline-max-function-size=1000" -fexceptions
  -sENVIRONMENT=node -sNODERAWFS=1 -sEXIT_RUNTIME=1
  -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=2147483648 -sTOTAL_STACK=8388608)
# The repository's package.json says "type": "module"; Emscripten's node output is CommonJS.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/package.json" "{ \"type\": \"commonjs\" }\n")

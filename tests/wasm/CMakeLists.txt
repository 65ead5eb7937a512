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
target_link_libraries(core_tests_wasm PRIVATE bcs_core bcs_test_data wasm_gtest)
target_include_directories(core_tests_wasm PRIVATE "${PROJECT_SOURCE_DIR}")
target_compile_definitions(core_tests_wasm PRIVATE BCS_CLI_PATH="")
bcs_wasm_node_program(core_tests_wasm -sTOTAL_STACK=8388608)

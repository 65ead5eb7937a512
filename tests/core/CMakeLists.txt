# Native GoogleTest suites. Every tests/core/*_test.cpp is part of `core_tests` (default run);
# every tests/slow/*_test.cpp is part of `core_slow_tests`, labelled `slow` (CI runs it too).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB fast_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
add_executable(core_tests ${fast_tests})
target_link_libraries(core_tests PRIVATE bcs_core bcs_test_data GTest::gtest_main)
target_compile_definitions(core_tests PRIVATE BCS_CLI_PATH="$<TARGET_FILE:bcs>")
target_include_directories(core_tests PRIVATE "${PROJECT_SOURCE_DIR}")
gtest_discover_tests(core_tests PROPERTIES LABELS fast DISCOVERY_TIMEOUT 60)

file(GLOB slow_tests CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/tests/slow/*_test.cpp")
if(slow_tests)
  add_executable(core_slow_tests ${slow_tests})
  target_link_libraries(core_slow_tests PRIVATE bcs_core bcs_test_data GTest::gtest_main)
  target_compile_definitions(core_slow_tests PRIVATE BCS_CLI_PATH="$<TARGET_FILE:bcs>")
  target_include_directories(core_slow_tests PRIVATE "${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(core_slow_tests PROPERTIES LABELS slow DISCOVERY_TIMEOUT 60)
endif()

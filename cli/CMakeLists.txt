# The `bcs` command-line tool: thin wrappers (parse arguments, call core, print).
file(GLOB cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(bcs ${cli_sources})
target_link_libraries(bcs PRIVATE bcs_core)
target_compile_options(bcs PRIVATE -Wall -Wextra -Wno-unused-parameter)

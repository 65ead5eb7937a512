# libFuzzer targets (tests/fuzz/README.md): one per parser of user input. Built by the
# native-asan preset (clang 14, AddressSanitizer + UBSan, the library instrumented with
# -fsanitize=fuzzer-no-link); scripts/fuzz.sh runs them on their seed corpora.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "BCS_FUZZ needs clang (libFuzzer): configure with the native-asan preset")
endif()

add_custom_target(fuzz_targets)

function(bcs_fuzz_target name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE bcs_core)
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer -Wall -Wextra -Wno-unused-parameter)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_targets ${name})
endfunction()

# Every mesh reader, from one source: the format is a compile-time choice.
foreach(format obj off ply gltf glb)
  bcs_fuzz_target(fuzz_${format} mesh_reader_fuzz.cpp)
  target_compile_definitions(fuzz_${format} PRIVATE BCS_FUZZ_FORMAT=${format})
endforeach()
bcs_fuzz_target(fuzz_rosy rosy_fuzz.cpp)
bcs_fuzz_target(fuzz_cover_map cover_map_fuzz.cpp)
bcs_fuzz_target(fuzz_scene scene_fuzz.cpp)
bcs_fuzz_target(fuzz_scene_url scene_url_fuzz.cpp)
bcs_fuzz_target(fuzz_base64 base64_fuzz.cpp)
# The SPEC parser is the CLI's (cli/field_input.h): built from its sources.
bcs_fuzz_target(fuzz_singularity_spec singularity_spec_fuzz.cpp
                "${PROJECT_SOURCE_DIR}/cli/field_input.cpp" "${PROJECT_SOURCE_DIR}/cli/args.cpp"
                "${PROJECT_SOURCE_DIR}/cli/mesh_input.cpp")

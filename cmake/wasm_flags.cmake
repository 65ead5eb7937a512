# Emscripten link flags, defined once for every wasm program here (why each flag: web/README.md,
# "Build flags"). -fexceptions comes with bcs_thirdparty (cmake/third_party.cmake).
# Shared: binaryen's inlining kept from slowing Eigen down, memory that grows up to 2 GB.
set(BCS_WASM_LINK_OPTIONS
  -O3 "SHELL:-s BINARYEN_EXTRA_PASSES=--one-caller-inline-max-function-size=1000"
  -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=2147483648)

# A program Node runs (tests, timings): `<target>.js` beside its wasm, reading the real file
# system (NODERAWFS: tests/data as it is), main's return value as the process's exit status
# (EXIT_RUNTIME). The repository's package.json says "type": "module" but Emscripten's Node
# output is CommonJS, so the build folder gets a package.json saying so. Extra flags: ARGN.
function(bcs_wasm_node_program target)
  set_target_properties(${target} PROPERTIES SUFFIX ".js")
  target_link_options(${target} PRIVATE ${BCS_WASM_LINK_OPTIONS}
    -sENVIRONMENT=node -sNODERAWFS=1 -sEXIT_RUNTIME=1 ${ARGN})
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/package.json" "{ \"type\": \"commonjs\" }\n")
endfunction()

# `pipeline_timings`: one plain program (no Google Benchmark, which has no wasm build here)
# timing the interactive pipeline steps, built natively and for wasm from the same source so
# the two figures compare like with like: `node --no-experimental-fetch
# build/wasm/bench/timings/pipeline_timings.js` vs `build/native/bench/timings/pipeline_timings`.
add_executable(pipeline_timings pipeline_timings.cpp)
target_link_libraries(pipeline_timings PRIVATE bcs_core)
if(EMSCRIPTEN)
  set_target_properties(pipeline_timings PROPERTIES SUFFIX ".js")
  target_link_options(pipeline_timings PRIVATE
    -O3 "SHELL:-s BINARYEN_EXTRA_PASSES=--one-caller-inline-max-function-size=1000" -fexceptions
    -sENVIRONMENT=node -sNODERAWFS=1 -sEXIT_RUNTIME=1 -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=2147483648)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/package.json" "{ \"type\": \"commonjs\" }\n")
endif()

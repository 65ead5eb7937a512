# `pipeline_timings`: one plain program (no Google Benchmark, which has no wasm build here)
# timing the interactive pipeline steps, built natively and for wasm from the same source so
# the two figures compare like with like: `node --no-experimental-fetch
# build/wasm/bench/timings/pipeline_timings.js` vs `build/native/bench/timings/pipeline_timings`.
# `realization_counts` prints the self-intersection counts of every preset's realizations.
# `step_counts` (native only: callgrind) prints a staged edit's steps, one callgrind dump each.
# `ordering_fill` (native only) compares SteppedLDLT's stepped ordering with plain AMD.
foreach(program pipeline_timings realization_counts)
  add_executable(${program} ${program}.cpp)
  target_link_libraries(${program} PRIVATE bcs_core bcs_test_data)
  if(EMSCRIPTEN)
    bcs_wasm_node_program(${program})
  endif()
endforeach()
# `memory_figures` measures the heavy stages' peak memory per face in wasm, as the app's heap
# sees it (the memory budget's estimates, core/scene/memory_budget.h): wasm only, since
# glibc's malloc keeps large blocks outside the figures it reports.
if(EMSCRIPTEN)
  add_executable(memory_figures memory_figures.cpp)
  target_link_libraries(memory_figures PRIVATE bcs_core)
  bcs_wasm_node_program(memory_figures)
else()
  add_executable(step_counts step_counts.cpp)
  target_link_libraries(step_counts PRIVATE bcs_core)
  add_executable(ordering_fill ordering_fill.cpp)
  target_link_libraries(ordering_fill PRIVATE bcs_core bcs_test_data)
endif()

# Google Benchmark programs: one executable per bench/*_bench.cpp. They print the figures
# the issues ask for; they are not tests and never fail on speed.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp")
foreach(src ${bench_sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE bcs_core bcs_test_data benchmark::benchmark)
endforeach()
add_subdirectory(timings)

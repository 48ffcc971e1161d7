# Benchmarks: Google Benchmark per stage, and the knot generator that
# bench/run.sh uses for whole-process timings.
add_executable(make_knot make_knot.cpp)
set_target_properties(make_knot PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
find_package(benchmark QUIET)
if(benchmark_FOUND)
  # With the command line's memory setup (cli/huge_pages.cpp), so that a
  # stage's fresh memory costs what it costs in a render.
  add_executable(bench_stages bench_stages.cpp ${CMAKE_SOURCE_DIR}/cli/huge_pages.cpp)
  target_include_directories(bench_stages PRIVATE ${CMAKE_SOURCE_DIR}/rasterizer ${CMAKE_SOURCE_DIR}/cli)
  target_link_libraries(bench_stages PRIVATE rasterizer benchmark::benchmark CLI11::CLI11)
  target_compile_definitions(bench_stages PRIVATE LW_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  set_target_properties(bench_stages PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

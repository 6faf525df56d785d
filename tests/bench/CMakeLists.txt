# Google Benchmark micro-benchmarks (never run as timed tests): build/tests/bench/hopbench_bench
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(FATAL_ERROR "hopbench: Google Benchmark not found: install the Debian package 'libbenchmark-dev'")
endif()
add_executable(hopbench_bench
  bench_main.cpp
  bench_parallel.cpp
  bench_eval.cpp
  bench_terrain.cpp
  bench_sim.cpp
)
target_link_libraries(hopbench_bench PRIVATE hopbatch benchmark::benchmark hopbench_warnings)

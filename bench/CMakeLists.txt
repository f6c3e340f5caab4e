# Benchmarks (Google Benchmark). Speed is measured here, never asserted in tests.
add_executable(liftsim_bench step_bench.cc)
target_link_libraries(liftsim_bench PRIVATE liftsim::rt_core liftsim::scenarios benchmark::benchmark
                      benchmark::benchmark_main)
target_compile_definitions(liftsim_bench PRIVATE
  LIFTSIM_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios")

add_executable(liftsim_waves_bench waves_bench.cc)
target_link_libraries(liftsim_waves_bench PRIVATE liftsim::rt_core benchmark::benchmark
                      benchmark::benchmark_main)

add_executable(liftsim_radiation_bench radiation_bench.cc)
target_link_libraries(liftsim_radiation_bench PRIVATE liftsim::rt_core benchmark::benchmark
                      benchmark::benchmark_main)

# Benchmarks (Google Benchmark): they print figures; they are not tests.
# Run: ralign_bench_align --benchmark_counters_tabular=true (see README.md).
add_executable(ralign_bench_align align_naca0012.cpp)
target_link_libraries(ralign_bench_align PRIVATE ralign::core benchmark::benchmark)

add_executable(ralign_bench_warm warm_vs_cold.cpp)
target_link_libraries(ralign_bench_warm PRIVATE ralign::core benchmark::benchmark)

add_executable(ralign_bench_surface surface_vs_plane.cpp)
target_link_libraries(ralign_bench_surface PRIVATE ralign::core benchmark::benchmark)

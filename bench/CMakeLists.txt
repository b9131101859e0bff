# Benchmarks (Google Benchmark): they print figures; they are not tests.
# Run: ralign_bench_align --benchmark_counters_tabular=true (see README.md).
add_executable(ralign_bench_align align_naca0012.cpp)
target_link_libraries(ralign_bench_align PRIVATE ralign::cases ralign::core benchmark::benchmark)

add_executable(ralign_bench_warm warm_vs_cold.cpp)
target_link_libraries(ralign_bench_warm PRIVATE ralign::cases ralign::core benchmark::benchmark)

add_executable(ralign_bench_surface surface_vs_plane.cpp)
target_link_libraries(ralign_bench_surface PRIVATE ralign::cases ralign::core benchmark::benchmark)

if(RALIGN_BUILD_SERVICE)
  # Against the real ralign-server (bench_server.hpp starts it).
  foreach(b IN ITEMS service:service_roundtrip restore:session_restore memory:session_memory)
    string(REPLACE ":" ";" pair ${b})
    list(GET pair 0 name)
    list(GET pair 1 source)
    add_executable(ralign_bench_${name} ${source}.cpp)
    target_link_libraries(ralign_bench_${name} PRIVATE ralign::client ralign::cases ralign::core
      benchmark::benchmark)
    target_compile_definitions(ralign_bench_${name} PRIVATE
      RALIGN_SERVER="$<TARGET_FILE:ralign-server>")
    add_dependencies(ralign_bench_${name} ralign-server)
  endforeach()
  # Many Track streams through the stubs (issue 28's throughput figures).
  add_executable(ralign_bench_track_load track_load.cpp)
  target_link_libraries(ralign_bench_track_load PRIVATE ralign::proto ralign::cases ralign::core)
  target_compile_definitions(ralign_bench_track_load PRIVATE
    RALIGN_SERVER="$<TARGET_FILE:ralign-server>")
  add_dependencies(ralign_bench_track_load ralign-server)
  # Issue 28's figures against PostgreSQL and HAProxy on loopback, started by
  # the service tests' fixtures (tests/service/postgres.hpp).
  find_package(GTest REQUIRED)
  add_executable(ralign_bench_scale_out scale_out.cpp
    ${PROJECT_SOURCE_DIR}/tests/service/postgres.cpp ${PROJECT_SOURCE_DIR}/tests/service/support.cpp)
  target_include_directories(ralign_bench_scale_out PRIVATE ${PROJECT_SOURCE_DIR}/tests/service
    ${PROJECT_SOURCE_DIR}/client/src)
  target_link_libraries(ralign_bench_scale_out PRIVATE ralign::client ralign::proto ralign::cases
    ralign::core GTest::gtest)
  target_compile_definitions(ralign_bench_scale_out PRIVATE
    RALIGN_SERVER_BINARY="$<TARGET_FILE:ralign-server>" RALIGN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RALIGN_TRACK_LOAD="$<TARGET_FILE:ralign_bench_track_load>")
  add_dependencies(ralign_bench_scale_out ralign-server ralign_bench_track_load)
  # The estimate the memory benchmark checks.
  target_link_libraries(ralign_bench_memory PRIVATE ralign_server_parts)
endif()

add_executable(ralign_bench_large large_mesh_steps.cpp)
target_link_libraries(ralign_bench_large PRIVATE ralign::cases ralign::core benchmark::benchmark)

# Not a benchmark: a line per solve for a fixed set of cases, to diff before
# and after a change that must keep results (see case_digest.cpp).
add_executable(ralign_case_digest case_digest.cpp)
target_link_libraries(ralign_case_digest PRIVATE ralign::cases ralign::io ralign::core)

# The figures of the FSI-grade mesh motion issue under its options.
add_executable(ralign_bench_fsi fsi_targets.cpp)
target_link_libraries(ralign_bench_fsi PRIVATE ralign::cases ralign::io ralign::core benchmark::benchmark)

add_executable(ralign_bench_turek_hron turek_hron.cpp)
target_link_libraries(ralign_bench_turek_hron PRIVATE ralign::cases ralign::io ralign::core_internal
  benchmark::benchmark)
target_compile_definitions(ralign_bench_turek_hron PRIVATE RALIGN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

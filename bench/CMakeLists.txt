# Benchmarks (Google Benchmark): they print figures; they are not tests.

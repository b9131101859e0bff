# ralign::cases — the made-up inputs of the demo, the tests and the
# benchmarks (the paper's NACA0012 grid and profile, a terrain, a sphere),
# built in memory so that no data file is needed. Kept out of ralign::core:
# a solver linking the core gets no demo data.
ralign_add_library(cases src/demo_cases.cpp src/tet_demo_cases.cpp)
target_link_libraries(ralign_cases PUBLIC ralign::core)

# The pitching NACA0012 demo's input generator, built against an installed
# ralign (find_package), as a downstream project would:
#   cmake -S examples/naca0012 -B build-gen -DCMAKE_PREFIX_PATH=<ralign prefix>
#   cmake --build build-gen && build-gen/make_inputs OUT_DIR
cmake_minimum_required(VERSION 3.25)
project(ralign_naca0012_inputs LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(ralign REQUIRED)
add_executable(make_inputs make_inputs.cpp)
target_link_libraries(make_inputs PRIVATE ralign::cases ralign::core ralign::io)
install(TARGETS make_inputs RUNTIME DESTINATION bin)

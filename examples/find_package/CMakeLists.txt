# A downstream project: uses an installed ralign through find_package.
cmake_minimum_required(VERSION 3.25)
project(ralign_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(ralign REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE ralign::cases ralign::core ralign::io)

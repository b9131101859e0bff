cmake_minimum_required(VERSION 3.25)
project(ralign VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(RALIGN_BUILD_SERVICE "Build the gRPC server and client" ON)
option(RALIGN_BUILD_TESTS "Build the tests" ON)
option(RALIGN_BUILD_BENCH "Build the benchmarks" ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(cmake/ralign_add_library.cmake)
include(cmake/ralign_sanitize.cmake)

add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(core)

if(RALIGN_BUILD_SERVICE)
  add_subdirectory(proto)
  add_subdirectory(server)
  add_subdirectory(client)
endif()

if(RALIGN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(RALIGN_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(RALIGN_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Package export: find_package(ralign) gives ralign::core, ralign::io and,
# when the service is built, ralign::client.
install(EXPORT ralignTargets NAMESPACE ralign:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ralign)
configure_package_config_file(cmake/ralignConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/ralignConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ralign)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ralignConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ralignConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/ralignConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ralign)

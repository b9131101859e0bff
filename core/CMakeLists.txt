# ralign::core — the mathematics of projecting/smoothing; knows nothing of
# files or gRPC. src/ holds one folder a layer, bottom to top as listed
# below; a file includes its own folder and the folders below it only
# (tests/layers/check_layers.py checks it). include/ralign/ is the face.
set(ralign_core_layers
  support mesh metric curves surfaces state geometry sweep global chains volume step)
set(ralign_core_sources)
foreach(layer IN LISTS ralign_core_layers)
  file(GLOB layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer}/*.cpp)
  list(APPEND ralign_core_sources ${layer_sources})
endforeach()
ralign_add_library(core ${ralign_core_sources})
target_include_directories(ralign_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ralign_core PUBLIC Eigen3::Eigen)

# The core's internal headers, for the project's own tests and benchmarks
# (never installed): a unit test reaches the piece it tests.
add_library(ralign_core_internal INTERFACE)
add_library(ralign::core_internal ALIAS ralign_core_internal)
target_include_directories(ralign_core_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(ralign_core_internal INTERFACE ralign_core)

add_subdirectory(cases)
add_subdirectory(io)
add_subdirectory(cli)

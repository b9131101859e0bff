# ralign::core — the mathematics of projecting/smoothing; knows nothing of
# files or gRPC.
add_library(ralign_core
  src/mesh.cpp
  src/topology.cpp
  src/quality.cpp
  src/curve_spec.cpp
  src/spline.cpp
  src/segment_index.cpp
  src/objective.cpp
  src/local_optimizer.cpp
  src/curve_search.cpp
  src/workspace.cpp
  src/projection.cpp
  src/sweep.cpp
  src/prescribed_points.cpp
  src/gap_repair.cpp
  src/warm_start.cpp
  src/box_grid.cpp
  src/point_location.cpp
  src/surface.cpp
  src/projecting_smoothing.cpp
  src/coverage.cpp
  src/aligner.cpp
  src/report.cpp
  src/demo_cases.cpp
)
add_library(ralign::core ALIAS ralign_core)
set_target_properties(ralign_core PROPERTIES EXPORT_NAME core OUTPUT_NAME ralign_core)
target_include_directories(ralign_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ralign_core PUBLIC Eigen3::Eigen)

install(TARGETS ralign_core EXPORT ralignTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

add_subdirectory(io)
add_subdirectory(cli)

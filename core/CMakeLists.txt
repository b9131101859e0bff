# ralign::core — the mathematics of projecting/smoothing; knows nothing of
# files or gRPC.
ralign_add_library(core
  src/mesh.cpp
  src/topology.cpp
  src/boundary.cpp
  src/quality.cpp
  src/curve_spec.cpp
  src/spline.cpp
  src/segment_index.cpp
  src/objective.cpp
  src/triangle_energy.cpp
  src/local_optimizer.cpp
  src/curve_search.cpp
  src/mesh_state.cpp
  src/schedule.cpp
  src/reference_mesh.cpp
  src/problem.cpp
  src/geometry.cpp
  src/plane_geometry.cpp
  src/surface_geometry.cpp
  src/curve_network.cpp
  src/projection.cpp
  src/sweep.cpp
  src/prescribed_points.cpp
  src/gap_repair.cpp
  src/speed_limit.cpp
  src/warm_start.cpp
  src/wall_nodes.cpp
  src/box_grid.cpp
  src/point_location.cpp
  src/surface.cpp
  src/projecting_smoothing.cpp
  src/coverage.cpp
  src/global_objective.cpp
  src/global_smoothing.cpp
  src/coarse_space.cpp
  src/reference_chain.cpp
  src/chain_alignment.cpp
  src/step_motion.cpp
  src/option_names.cpp
  src/quality_warnings.cpp
  src/single_solve.cpp
  src/step_policy.cpp
  src/relaxed_reference.cpp
  src/aligner.cpp
  src/report.cpp
  src/allocator.cpp
  src/mesh/tet_faces.cpp
  src/mesh/tet_mesh.cpp
  src/mesh/tet_topology.cpp
  src/metric/tet_quality.cpp
  src/metric/tet_objective.cpp
  src/metric/tet_local_optimizer.cpp
  src/support/aabb_tree.cpp
  src/surfaces/space_curve.cpp
  src/surfaces/pn_triangle.cpp
  src/surfaces/patch_closest.cpp
  src/surfaces/surface_edges.cpp
  src/surfaces/surface_check.cpp
  src/surfaces/surface_features.cpp
  src/surfaces/sector_normals.cpp
  src/surfaces/smooth_surface.cpp
  src/surfaces/smooth_surface_queries.cpp
  src/surfaces/surface_charts.cpp
)
target_link_libraries(ralign_core PUBLIC Eigen3::Eigen)
# Internal headers in layer folders (support < mesh < metric < surfaces),
# included as "<folder>/name.hpp".
target_include_directories(ralign_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)

add_subdirectory(cases)
add_subdirectory(io)
add_subdirectory(cli)

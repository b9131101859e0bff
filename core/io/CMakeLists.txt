# ralign::io — mesh file formats, surface triangulations and the JSON
# curve and surface documents.
ralign_add_library(io
  src/text_scanner.cpp
  src/element_types.cpp
  src/element_split.cpp
  src/data_arrays.cpp
  src/gmsh_reader.cpp
  src/vtk_reader.cpp
  src/vtu_reader.cpp
  src/obj_reader.cpp
  src/off_reader.cpp
  src/stl_reader.cpp
  src/output_mesh.cpp
  src/write_common.cpp
  src/vtu_writer.cpp
  src/vtk_writer.cpp
  src/msh_writer.cpp
  src/obj_writer.cpp
  src/off_writer.cpp
  src/unwritten_extras.cpp
  src/mesh_io.cpp
  src/volume_mesh_io.cpp
  src/surface_topology.cpp
  src/surface_check.cpp
  src/surface_io.cpp
  src/curve_json.cpp
  src/surface_json.cpp
)
target_link_libraries(ralign_io PUBLIC ralign::core)
# nlohmann_json is header-only and used only inside src/: wrapping it in
# BUILD_INTERFACE keeps it out of the exported link interface, so
# find_package(ralign) does not need it on the user's machine.
target_link_libraries(ralign_io PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

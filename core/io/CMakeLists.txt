# ralign::io — mesh file formats and the JSON curve document.
add_library(ralign_io
  src/text_scanner.cpp
  src/gmsh_reader.cpp
  src/vtk_reader.cpp
  src/vtu_reader.cpp
  src/obj_reader.cpp
  src/off_reader.cpp
  src/vtu_writer.cpp
  src/vtk_writer.cpp
  src/msh_writer.cpp
  src/obj_writer.cpp
  src/off_writer.cpp
  src/mesh_io.cpp
  src/curve_json.cpp
)
add_library(ralign::io ALIAS ralign_io)
set_target_properties(ralign_io PROPERTIES EXPORT_NAME io OUTPUT_NAME ralign_io)
target_include_directories(ralign_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(ralign_io PUBLIC ralign::core)
# nlohmann_json is header-only and used only inside src/: wrapping it in
# BUILD_INTERFACE keeps it out of the exported link interface, so
# find_package(ralign) does not need it on the user's machine.
target_link_libraries(ralign_io PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

install(TARGETS ralign_io EXPORT ralignTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

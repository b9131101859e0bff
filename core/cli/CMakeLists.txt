# ralign command: align, track, quality, demo. A thin layer over ralign::core and
# ralign::io; argument parsing (CLI11) lives only in main.cpp.
add_executable(ralign
  main.cpp
  align_command.cpp
  align_tets.cpp
  track_command.cpp
  quality_command.cpp
  demo_command.cpp
  svg_picture.cpp
  svg_cut_picture.cpp
  output_fields.cpp
  text_summary.cpp
  alignment_outputs.cpp
  touch_demo.cpp
)
# The alignment flags, shared with ralign-client (client/).
add_library(ralign_cli_flags INTERFACE)
target_include_directories(ralign_cli_flags INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ralign_cli_flags INTERFACE ralign::core CLI11::CLI11)
# The JSON reports (one shape for a step's report) and the streamed report
# file, shared with ralign-client track.
add_library(ralign_cli_report STATIC report_json.cpp json_stream.cpp)
target_include_directories(ralign_cli_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ralign_cli_report PUBLIC ralign::core nlohmann_json::nlohmann_json)

target_link_libraries(ralign PRIVATE ralign_cli_flags ralign_cli_report
  ralign::cases ralign::core ralign::io CLI11::CLI11 nlohmann_json::nlohmann_json spdlog::spdlog)

# The meshes of the demo's Turek-Hron and junction cases (examples/meshes).
target_compile_definitions(ralign PRIVATE
  RALIGN_INSTALLED_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/ralign"
  RALIGN_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/meshes")
install(TARGETS ralign RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${PROJECT_SOURCE_DIR}/examples/meshes/turek_hron.msh
  ${PROJECT_SOURCE_DIR}/examples/meshes/square.msh DESTINATION ${CMAKE_INSTALL_DATADIR}/ralign)

# The end-to-end tests run this binary: building them builds it too. The test
# target is defined later (tests/), hence the deferred call at the end of the
# top-level directory.
function(ralign_e2e_tests_need_cli)
  if(TARGET ralign_e2e_tests)
    add_dependencies(ralign_e2e_tests ralign)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL ralign_e2e_tests_need_cli)

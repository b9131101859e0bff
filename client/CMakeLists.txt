# ralign::client — the solver's side of ralign-server (client/include/ralign/client.hpp),
# and ralign-client, a command line driver over it.
find_package(gRPC CONFIG REQUIRED)

add_library(ralign_client
  src/client.cpp
  src/convert.cpp
  src/credentials.cpp
)
add_library(ralign::client ALIAS ralign_client)
set_target_properties(ralign_client PROPERTIES EXPORT_NAME client OUTPUT_NAME ralign_client)
target_include_directories(ralign_client PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The public header shows only core types; gRPC and the generated code stay private.
target_link_libraries(ralign_client PUBLIC ralign::core PRIVATE ralign::proto ralign::io gRPC::grpc++)

install(TARGETS ralign_client EXPORT ralignTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES include/ralign/client.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/ralign)

add_executable(ralign-client cli/main.cpp)
target_link_libraries(ralign-client PRIVATE ralign::client ralign::io ralign::core
  CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS ralign-client RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# ralign::client — the solver's side of ralign-server (client/include/ralign/client.hpp),
# and ralign-client, a command line driver over it.
find_package(gRPC CONFIG REQUIRED)

ralign_add_library(client
  src/client.cpp
  src/convert.cpp
  src/credentials.cpp
)
# The public header shows only core types; gRPC and the generated code stay private.
target_link_libraries(ralign_client PUBLIC ralign::core PRIVATE ralign::proto ralign::io gRPC::grpc++)

add_executable(ralign-client cli/main.cpp)
target_link_libraries(ralign-client PRIVATE ralign::client ralign::io ralign::core
  ralign_cli_flags ralign_cli_report CLI11::CLI11 nlohmann_json::nlohmann_json)
install(TARGETS ralign-client RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
add_subdirectory(python)

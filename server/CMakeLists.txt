# ralign-server: the gRPC service over ralign::core. Thin: it translates
# messages to core calls and back, and owns sessions, limits, logging and
# errors.
find_package(gRPC CONFIG REQUIRED)

add_executable(ralign-server
  main.cpp
  service.cpp
  session.cpp
  session_store.cpp
  convert.cpp
  security.cpp
)
target_link_libraries(ralign-server PRIVATE
  ralign::proto ralign::io ralign::core
  gRPC::grpc++ gRPC::grpc++_reflection
  spdlog::spdlog CLI11::CLI11)
install(TARGETS ralign-server RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

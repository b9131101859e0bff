# ralign-server: the gRPC service over ralign::core. Thin: it translates
# messages to core calls and back, and owns sessions, limits, logging and
# errors.
find_package(gRPC CONFIG REQUIRED)

# Everything but main(), as a library: the server links it, and so does the
# fuzz target that feeds the handlers decoded requests (tests/fuzz).
add_library(ralign_service STATIC
  service.cpp
  session.cpp
  session_store.cpp
  convert.cpp
  security.cpp
)
target_include_directories(ralign_service PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ralign_service PUBLIC
  ralign::proto ralign::io ralign::core gRPC::grpc++ spdlog::spdlog)

add_executable(ralign-server main.cpp)
target_link_libraries(ralign-server PRIVATE
  ralign_service gRPC::grpc++_reflection CLI11::CLI11)
install(TARGETS ralign-server RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

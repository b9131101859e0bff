# ralign-server: the gRPC service over ralign::core. Thin: it translates
# messages to core calls and back, and owns sessions, limits, logging,
# persistence and errors. Everything but main() is a static library, so that
# tests/server can test the parts (the state encoding, the database) alone.
find_package(gRPC CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(PostgreSQL REQUIRED)
# libcivetweb-dev's CMake package names a civetweb program Debian does not
# ship (find_package fails on it): the library and its header directly.
find_path(RALIGN_CIVETWEB_INCLUDE civetweb.h REQUIRED)
find_library(RALIGN_CIVETWEB_LIBRARY civetweb REQUIRED)

# Everything but main(), as a library: the server links it, and so do the
# server's tests and the fuzz target that feeds the handlers decoded requests.
add_library(ralign_server_parts STATIC
  service.cpp
  session.cpp
  session_store.cpp
  session_db.cpp
  commit_record.cpp
  group_commit.cpp
  pg_connection.cpp
  pg_store.cpp
  metrics.cpp
  metrics_http.cpp
  state_codec.cpp
  memory_estimate.cpp
  convert.cpp
  security.cpp
)
target_include_directories(ralign_server_parts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ralign_server_parts PUBLIC
  ralign::proto ralign::io ralign::core
  gRPC::grpc++ spdlog::spdlog SQLite::SQLite3 PostgreSQL::PostgreSQL ${RALIGN_CIVETWEB_LIBRARY} OpenSSL::Crypto)
target_include_directories(ralign_server_parts SYSTEM PRIVATE ${RALIGN_CIVETWEB_INCLUDE})

add_executable(ralign-server main.cpp)
target_link_libraries(ralign-server PRIVATE
  ralign_server_parts gRPC::grpc++_reflection CLI11::CLI11)
install(TARGETS ralign-server RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

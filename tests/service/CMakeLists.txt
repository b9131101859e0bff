# Tests of the gRPC service: they start the real ralign-server on loopback
# (and the real ralign-client), and talk to it through generated stubs and
# ralign::client.
find_package(gRPC CONFIG REQUIRED)
find_package(Protobuf REQUIRED)

# The test's own stubs for listing services over server reflection.
set(gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(refl grpc/reflection/v1alpha/reflection)
add_custom_command(
  OUTPUT ${gen}/${refl}.pb.cc ${gen}/${refl}.pb.h ${gen}/${refl}.grpc.pb.cc ${gen}/${refl}.grpc.pb.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
  COMMAND ${Protobuf_PROTOC_EXECUTABLE} --proto_path=${CMAKE_CURRENT_SOURCE_DIR}/proto
    --cpp_out=${gen} --grpc_out=${gen}
    --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
    ${CMAKE_CURRENT_SOURCE_DIR}/proto/${refl}.proto
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/proto/${refl}.proto
  COMMENT "protoc ${refl}.proto (tests)"
  VERBATIM)
set_source_files_properties(${gen}/${refl}.pb.cc ${gen}/${refl}.grpc.pb.cc
  PROPERTIES COMPILE_OPTIONS "-w")

file(GLOB service_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(ralign_service_tests ${service_test_sources}
  ${gen}/${refl}.pb.cc ${gen}/${refl}.grpc.pb.cc)
target_include_directories(ralign_service_tests SYSTEM PRIVATE ${gen})
# client/src/convert.hpp: curves and reports to and from messages.
target_include_directories(ralign_service_tests PRIVATE ${PROJECT_SOURCE_DIR}/client/src)
# ralign_server_parts: the memory estimate the admission test checks against.
target_link_libraries(ralign_service_tests PRIVATE
  ralign::client ralign_server_parts ralign::proto ralign::io ralign::core gRPC::grpc++
  nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(ralign_service_tests PRIVATE
  RALIGN_SERVER_BINARY="$<TARGET_FILE:ralign-server>"
  RALIGN_CLIENT_BINARY="$<TARGET_FILE:ralign-client>"
  RALIGN_SHARED_DIR="${RALIGN_SHARED_DIR}"
  RALIGN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(ralign_service_tests ralign-server ralign-client)
gtest_discover_tests(ralign_service_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300 LABELS service)

# The Python example, against a server it starts itself. Debian's python3
# carries grpcio and protobuf; another python3 first on PATH may not.
find_program(RALIGN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RALIGN_PYTHON3)
  find_program(RALIGN_PYTHON3 python3)
endif()
if(RALIGN_PYTHON3)
  add_test(NAME service.python_track_pitching
    COMMAND ${RALIGN_PYTHON3} ${PROJECT_SOURCE_DIR}/examples/python/track_pitching.py
      --start-server $<TARGET_FILE:ralign-server>
      --proto-dir ${PROJECT_SOURCE_DIR}/proto)
  # 77: grpcio or protoc missing.
  set_tests_properties(service.python_track_pitching PROPERTIES
    TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS service)
endif()

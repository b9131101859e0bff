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
  ralign::client ralign_server_parts ralign::proto ralign::cases ralign::io ralign::core gRPC::grpc++
  nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
ralign_target_paths(ralign_service_tests
  RALIGN_SERVER_BINARY "$<TARGET_FILE:ralign-server>"
  RALIGN_CLIENT_BINARY "$<TARGET_FILE:ralign-client>"
  RALIGN_SHARED_DIR "${RALIGN_SHARED_DIR}"
  RALIGN_SOURCE_DIR "${PROJECT_SOURCE_DIR}")
add_dependencies(ralign_service_tests ralign-server ralign-client)
gtest_discover_tests(ralign_service_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 300 LABELS service)

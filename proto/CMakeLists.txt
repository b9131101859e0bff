# ralign/v1 protocol: C++ messages and gRPC stubs generated from the .proto
# files here, in one static library (ralign::proto). The standard health
# protocol is generated alongside for clients (ralign-client health).
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)

set(RALIGN_PROTO_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/gen)
set(RALIGN_PROTOS ralign/v1/ralign.proto grpc/health/v1/health.proto)

set(generated)
foreach(proto IN LISTS RALIGN_PROTOS)
  string(REGEX REPLACE "\\.proto$" "" stem ${proto})
  set(out ${RALIGN_PROTO_GEN_DIR}/${stem})
  add_custom_command(
    OUTPUT ${out}.pb.cc ${out}.pb.h ${out}.grpc.pb.cc ${out}.grpc.pb.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${RALIGN_PROTO_GEN_DIR}
    COMMAND ${Protobuf_PROTOC_EXECUTABLE}
      --proto_path=${CMAKE_CURRENT_SOURCE_DIR}
      --cpp_out=${RALIGN_PROTO_GEN_DIR}
      --grpc_out=${RALIGN_PROTO_GEN_DIR}
      --plugin=protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>
      ${CMAKE_CURRENT_SOURCE_DIR}/${proto}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${proto}
    COMMENT "protoc ${proto}"
    VERBATIM)
  list(APPEND generated ${out}.pb.cc ${out}.grpc.pb.cc)
endforeach()
# Generated code is not ours to keep warning-free.
set_source_files_properties(${generated} PROPERTIES COMPILE_OPTIONS "-w")

add_library(ralign_proto STATIC ${generated})
add_library(ralign::proto ALIAS ralign_proto)
set_target_properties(ralign_proto PROPERTIES EXPORT_NAME proto OUTPUT_NAME ralign_proto)
# SYSTEM: warnings from generated headers do not leak into our code.
target_include_directories(ralign_proto SYSTEM PUBLIC $<BUILD_INTERFACE:${RALIGN_PROTO_GEN_DIR}>)
target_link_libraries(ralign_proto PUBLIC gRPC::grpc++ protobuf::libprotobuf)

# Only the client library is exported; it links this one privately, so the
# export needs the archive but not the generated headers.
install(TARGETS ralign_proto EXPORT ralignTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ralign grpc DESTINATION ${CMAKE_INSTALL_DATADIR}/ralign/proto
  FILES_MATCHING PATTERN "*.proto")

# The Python client (import ralign), assembled in the build tree: the package's
# sources copied, its gRPC stubs generated from proto/ (protoc and Debian's
# grpc_python_plugin; python3-grpc-tools is too old for these protos), a
# pyproject.toml. PYTHONPATH=<build>/client/python uses it in place;
# pip install --no-build-isolation <build>/client/python installs it.
find_program(RALIGN_GRPC_PYTHON_PLUGIN grpc_python_plugin)
if(NOT RALIGN_GRPC_PYTHON_PLUGIN)
  message(STATUS "ralign Python client: no grpc_python_plugin (protobuf-compiler-grpc); not built")
  set(RALIGN_PYTHON_DIR "" CACHE INTERNAL "")
  return()
endif()

# Where the tests find the package (tests/python).
set(RALIGN_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "")
set(package ${CMAKE_CURRENT_BINARY_DIR}/ralign)

# Sources: copied at configure time; an edit re-runs the configure step.
file(GLOB sources CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/ralign/*.py)
foreach(source IN LISTS sources)
  configure_file(${source} ${CMAKE_CURRENT_BINARY_DIR}/${source} COPYONLY)
endforeach()
file(CONFIGURE OUTPUT ${package}/_version.py
  CONTENT "__version__ = \"${PROJECT_VERSION}\"\n")
file(CONFIGURE OUTPUT ${package}/v1/__init__.py
  CONTENT "\"\"\"ralign.v1 messages and stubs, generated from proto/ralign/v1/ralign.proto.\"\"\"\n")
configure_file(pyproject.toml.in ${CMAKE_CURRENT_BINARY_DIR}/pyproject.toml @ONLY)
configure_file(README.md ${CMAKE_CURRENT_BINARY_DIR}/README.md COPYONLY)

set(proto ${PROJECT_SOURCE_DIR}/proto/ralign/v1/ralign.proto)
set(stubs ${package}/v1/ralign_pb2.py ${package}/v1/ralign_pb2.pyi ${package}/v1/ralign_pb2_grpc.py)
add_custom_command(
  OUTPUT ${stubs}
  COMMAND ${Protobuf_PROTOC_EXECUTABLE}
    --proto_path=${PROJECT_SOURCE_DIR}/proto
    --python_out=${CMAKE_CURRENT_BINARY_DIR}
    --pyi_out=${CMAKE_CURRENT_BINARY_DIR}
    --grpc_python_out=${CMAKE_CURRENT_BINARY_DIR}
    --plugin=protoc-gen-grpc_python=${RALIGN_GRPC_PYTHON_PLUGIN}
    ${proto}
  DEPENDS ${proto}
  COMMENT "protoc ralign/v1/ralign.proto (Python)"
  VERBATIM)
add_custom_target(ralign_python ALL DEPENDS ${stubs})

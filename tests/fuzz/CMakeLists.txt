# Fuzzing. The bodies (fuzz_bodies.hpp) are a library of their own: the
# regular suite replays every corpus file through them (test_replay.cpp),
# and with -DRALIGN_BUILD_FUZZ=ON (clang) each body is also a libFuzzer
# target, fuzz_<body>, built by the target ralign_fuzzers. scripts/fuzz runs
# them; corpus/<body>/ holds the seeds and every input that once failed.
set(bodies msh41 msh22 vtk vtu obj off curve_json curve_stream volume_msh stl surface_json
  surface_stream)

add_library(ralign_fuzz_bodies STATIC fuzz_bodies.cpp)
target_link_libraries(ralign_fuzz_bodies PUBLIC ralign::io ralign::core_internal ralign::cases)

if(RALIGN_BUILD_SERVICE)
  find_package(Protobuf REQUIRED)
  find_package(gRPC CONFIG REQUIRED)
  set(gen ${CMAKE_CURRENT_BINARY_DIR}/gen)
  add_custom_command(
    OUTPUT ${gen}/server_input.pb.cc ${gen}/server_input.pb.h
    COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
    COMMAND ${Protobuf_PROTOC_EXECUTABLE} --proto_path=${PROJECT_SOURCE_DIR}/proto
      --proto_path=${CMAKE_CURRENT_SOURCE_DIR} --cpp_out=${gen}
      ${CMAKE_CURRENT_SOURCE_DIR}/server_input.proto
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/server_input.proto
    COMMENT "protoc server_input.proto (fuzz)"
    VERBATIM)
  set_source_files_properties(${gen}/server_input.pb.cc PROPERTIES COMPILE_OPTIONS "-w")
  target_sources(ralign_fuzz_bodies PRIVATE server_body.cpp ${gen}/server_input.pb.cc)
  target_include_directories(ralign_fuzz_bodies SYSTEM PRIVATE ${gen})
  target_link_libraries(ralign_fuzz_bodies PRIVATE ralign_server_parts)
  target_compile_definitions(ralign_fuzz_bodies PRIVATE RALIGN_FUZZ_SERVER=1)
  list(APPEND bodies server_request)

  # Writes the binary seeds of corpus/server_request (see its README).
  add_executable(ralign_fuzz_server_seeds server_seeds.cpp ${gen}/server_input.pb.cc)
  target_include_directories(ralign_fuzz_server_seeds SYSTEM PRIVATE ${gen})
  target_link_libraries(ralign_fuzz_server_seeds PRIVATE ralign::proto ralign::io ralign::core)
endif()

if(RALIGN_BUILD_TESTS)
  add_executable(ralign_fuzz_replay_tests test_replay.cpp)
  target_link_libraries(ralign_fuzz_replay_tests PRIVATE ralign_fuzz_bodies
    GTest::gtest GTest::gtest_main)
  string(REPLACE ";" "," body_list "${bodies}")
  target_compile_definitions(ralign_fuzz_replay_tests PRIVATE
    RALIGN_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus" RALIGN_FUZZ_BODIES="${body_list}")
  gtest_discover_tests(ralign_fuzz_replay_tests TEST_PREFIX "fuzz." DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600)
endif()

if(RALIGN_BUILD_FUZZ)
  add_custom_target(ralign_fuzzers)
  foreach(body IN LISTS bodies)
    add_executable(fuzz_${body} fuzz_target.cpp)
    target_compile_definitions(fuzz_${body} PRIVATE RALIGN_FUZZ_BODY="${body}")
    target_link_libraries(fuzz_${body} PRIVATE ralign_fuzz_bodies)
    target_link_options(fuzz_${body} PRIVATE -fsanitize=fuzzer)
    add_dependencies(ralign_fuzzers fuzz_${body})
  endforeach()
  # scripts/fuzz reads the list of targets from here.
  string(REPLACE ";" "\n" body_lines "${bodies}")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bodies.txt "${body_lines}\n")
endif()

find_package(GTest REQUIRED)
include(GoogleTest)
include(${PROJECT_SOURCE_DIR}/cmake/ralign_paths.cmake)

# The shared benchmark folder (NACA0012 files, pitching stream): beside the
# repository unless -DRALIGN_SHARED_DIR or $RALIGN_SHARED_DIR says where.
# Tests that need it skip, saying so, when it is not there.
if(NOT RALIGN_SHARED_DIR)
  if(DEFINED ENV{RALIGN_SHARED_DIR})
    set(RALIGN_SHARED_DIR $ENV{RALIGN_SHARED_DIR})
  else()
    set(RALIGN_SHARED_DIR ${PROJECT_SOURCE_DIR}/../shared)
  endif()
endif()
get_filename_component(RALIGN_SHARED_DIR ${RALIGN_SHARED_DIR} ABSOLUTE)
if(EXISTS ${RALIGN_SHARED_DIR}/bench)
  message(STATUS "ralign tests: shared benchmark data in ${RALIGN_SHARED_DIR}")
else()
  message(STATUS "ralign tests: no shared benchmark data at ${RALIGN_SHARED_DIR}: "
                 "the tests on its files will skip (set RALIGN_SHARED_DIR)")
endif()

# One test binary a folder; every .cpp in it (and in its subfolders, which
# mirror the layers of core/src) is a test file.
function(ralign_test_binary name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/${dir})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  ralign_target_paths(${name}
    RALIGN_SHARED_DIR "${RALIGN_SHARED_DIR}"
    RALIGN_BINARY_DIR "${PROJECT_BINARY_DIR}"
    RALIGN_SOURCE_DIR "${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} TEST_PREFIX "${dir}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

ralign_test_binary(ralign_core_tests core ralign::cases ralign::core_internal)
ralign_test_binary(ralign_io_tests io ralign::io ralign::core)
ralign_test_binary(ralign_e2e_tests e2e ralign::cases ralign::io ralign::core_internal
  nlohmann_json::nlohmann_json)
# Pieces of the ralign command tested alone (the cut-plane picture), compiled from core/cli.
ralign_test_binary(ralign_cli_tests cli ralign::core)
target_sources(ralign_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/cli/svg_cut_picture.cpp)
target_include_directories(ralign_cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/cli)
# Debian's python3 carries grpcio, protobuf, numpy and dolfin; another python3
# first on PATH may not.
find_program(RALIGN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT RALIGN_PYTHON3)
  find_program(RALIGN_PYTHON3 python3)
endif()
# The core's layers (core/CMakeLists.txt): every include points to its own
# folder or below.
if(RALIGN_PYTHON3)
  add_test(NAME core.layers
    COMMAND ${RALIGN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.py
      ${PROJECT_SOURCE_DIR}/core)
endif()
# The 3-D cases (examples/meshes/make_tet_cases.py) and their independent checker
# (tests/tets/check_alignment.py), on body-fitted Gmsh meshes and hand-spoilt ones; exit 77
# without Gmsh's Python API.
if(RALIGN_PYTHON3)
  add_test(NAME tets.check_alignment
    COMMAND ${RALIGN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tets/test_check_alignment.py)
  set_tests_properties(tets.check_alignment PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # The cases of examples/meshes/tets that meet every target today (the torus is left with a
  # non-manifold edge, the box with flat tetrahedra on its faces, the sheet and the caps on a
  # wall are not aligned yet) through the ralign binary, by the checker and the 3-D
  # targets; skipped (77) while the binary cannot align tetrahedral meshes.
  add_test(NAME tets.align_cases
    COMMAND ${RALIGN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/tets/align_cases.py --ralign $<TARGET_FILE:ralign>
      --cases two_spheres sphere)
  set_tests_properties(tets.align_cases PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
endif()
if(RALIGN_BUILD_SERVICE)
  # The server's parts alone: the state encoding, the session database.
  ralign_test_binary(ralign_server_tests server ralign_server_parts ralign::cases)
  add_subdirectory(service)
  if(RALIGN_PYTHON3 AND RALIGN_PYTHON_DIR)
    add_subdirectory(python)
  endif()
endif()
add_subdirectory(fuzz)

# The installed package works for a downstream project (find_package(ralign)).
# In a sanitizer build the installed libraries are instrumented, so the
# consumer is built with the same -fsanitize flags (as a user would have to).
string(REPLACE ";" " " consumer_flags "${RALIGN_SANITIZE_FLAGS}")
add_test(NAME install.find_package
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DBUILD=${PROJECT_BINARY_DIR}
          -DCXX=${CMAKE_CXX_COMPILER} "-DFLAGS=${consumer_flags}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/install_consumer.cmake)
set_tests_properties(install.find_package PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE)

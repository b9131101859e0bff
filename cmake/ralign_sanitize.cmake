# Sanitizer and fuzzing builds.
#
#   -DRALIGN_SANITIZE=address,undefined   ASan + UBSan, every error fatal
#   -DRALIGN_SANITIZE=thread              TSan
#   -DRALIGN_BUILD_FUZZ=ON                libFuzzer targets (tests/fuzz); needs
#                                         clang (CXX=clang++-14) and implies
#                                         address,undefined
#
# The flags go on every target of the tree, so the static libraries are
# instrumented too; a program that links them must be built with the same
# -fsanitize flags (RALIGN_SANITIZE_FLAGS says which; the find_package
# consumer test passes them on).
set(RALIGN_SANITIZE "" CACHE STRING
    "Sanitizers for every target: address, undefined, address,undefined or thread (empty: none)")
option(RALIGN_BUILD_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

if(RALIGN_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RALIGN_BUILD_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(NOT RALIGN_SANITIZE)
    set(RALIGN_SANITIZE address,undefined)
  endif()
endif()

set(RALIGN_SANITIZE_FLAGS "")
if(RALIGN_SANITIZE)
  string(REPLACE "," ";" wanted "${RALIGN_SANITIZE}")
  foreach(s IN LISTS wanted)
    if(NOT s MATCHES "^(address|undefined|thread)$")
      message(FATAL_ERROR "RALIGN_SANITIZE: unknown sanitizer '${s}' "
                          "(use address, undefined, address,undefined or thread)")
    endif()
  endforeach()
  if("thread" IN_LIST wanted AND "address" IN_LIST wanted)
    message(FATAL_ERROR "RALIGN_SANITIZE: thread and address cannot be combined")
  endif()
  set(sanitizers ${RALIGN_SANITIZE})
  # GCC's "undefined" leaves out float-cast-overflow (clang's has it): a
  # double too large for the int it is cast to, such as a NaN quality made
  # a histogram bin, or a grid asked for 1e12 cells.
  if("undefined" IN_LIST wanted AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    string(APPEND sanitizers ",float-cast-overflow")
  endif()
  # Every finding stops the program (no recovering UBSan reports a test
  # could pass through); frame pointers give whole stack traces.
  set(RALIGN_SANITIZE_FLAGS -fsanitize=${sanitizers} -fno-sanitize-recover=all
      -fno-omit-frame-pointer)
  add_compile_options(${RALIGN_SANITIZE_FLAGS} -g)
  add_link_options(-fsanitize=${sanitizers})
  message(STATUS "ralign: sanitizers ${RALIGN_SANITIZE}")
endif()
if(RALIGN_BUILD_FUZZ)
  # Coverage instrumentation everywhere; only the fuzz targets link libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# ctest runs every test (and the servers they start, which inherit the
# environment) with the options below, unless the variable is set already:
# whole stack traces, UBSan fatal, LSan and TSan with the suppressions of
# tests/sanitizers/ (each entry says why it is not ours to fix). TSan also
# ignores the interceptors (memcpy, free, sendmsg, ...) called from modules
# built without it: Debian's gRPC, abseil and protobuf synchronise with
# abseil's locks, which TSan does not see, and without this option it
# reports some 12,000 races inside them over the service suite.
# A report in a server exits it with code 66, which fails the test.
if(RALIGN_SANITIZE)
  set(supp ${PROJECT_SOURCE_DIR}/tests/sanitizers)
  set(env_file ${PROJECT_BINARY_DIR}/ralign_sanitizer_env.cmake)
  file(WRITE ${env_file}
    "# Written by cmake/ralign_sanitize.cmake; ctest reads it before the tests.\n"
    "if(NOT DEFINED ENV{ASAN_OPTIONS})\n"
    "  set(ENV{ASAN_OPTIONS} \"detect_leaks=1:check_initialization_order=1:detect_stack_use_after_return=1\")\n"
    "endif()\n"
    "if(NOT DEFINED ENV{LSAN_OPTIONS})\n"
    "  set(ENV{LSAN_OPTIONS} \"suppressions=${supp}/lsan.supp\")\n"
    "endif()\n"
    "if(NOT DEFINED ENV{UBSAN_OPTIONS})\n"
    "  set(ENV{UBSAN_OPTIONS} \"print_stacktrace=1:halt_on_error=1\")\n"
    "endif()\n"
    "if(NOT DEFINED ENV{TSAN_OPTIONS})\n"
    "  set(ENV{TSAN_OPTIONS} \"suppressions=${supp}/tsan.supp:ignore_noninstrumented_modules=1:second_deadlock_stack=1\")\n"
    "endif()\n")
  set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY TEST_INCLUDE_FILES ${env_file})
endif()

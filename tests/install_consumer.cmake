# ctest -P script: installs the build into a scratch prefix, then configures,
# builds and runs examples/find_package against it (find_package(ralign)).
set(prefix ${BUILD}/test-install)
set(consumer ${BUILD}/test-consumer)
file(REMOVE_RECURSE ${prefix} ${consumer})
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "failed (${rc}): ${ARGV}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
# CXX: the compiler of the build; FLAGS: its -fsanitize flags, if any.
run(${CMAKE_COMMAND} -S ${SOURCE}/examples/find_package -B ${consumer} -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} "-DCMAKE_CXX_FLAGS=${FLAGS}"
    "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}")
run(${CMAKE_COMMAND} --build ${consumer} -j2)
run(${consumer}/consumer ${consumer}/aligned.vtu)

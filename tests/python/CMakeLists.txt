# The Python client (client/python, import ralign) with Python's unittest
# against the real ralign-server on loopback, its pip install, and the
# programs that use it: examples/python and examples/fenics. Exit 77 is a
# skip: a python3 without grpcio (or pip, or dolfin).
set(python_env
  "PYTHONPATH=${RALIGN_PYTHON_DIR}:${CMAKE_CURRENT_SOURCE_DIR}"
  "RALIGN_SERVER=$<TARGET_FILE:ralign-server>"
  "RALIGN_CLI=$<TARGET_FILE:ralign>"
  "RALIGN_SHARED_DIR=${RALIGN_SHARED_DIR}")

function(ralign_python_test name)
  add_test(NAME ${name} COMMAND ${RALIGN_PYTHON3} ${ARGN}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${python_env}"
    TIMEOUT 600 SKIP_RETURN_CODE 77 LABELS python)
endfunction()

foreach(module client curves wire recovery security options)
  ralign_python_test(python.${module} run.py test_${module})
endforeach()
ralign_python_test(python.pip_install pip_install.py ${RALIGN_PYTHON_DIR})

ralign_python_test(service.python_track_pitching
  ${PROJECT_SOURCE_DIR}/examples/python/track_pitching.py --start-server $<TARGET_FILE:ralign-server>)

# The FEniCS examples as CI runs them (the targets of issue 14).
set(fenics ${PROJECT_SOURCE_DIR}/examples/fenics)
ralign_python_test(examples.fenics_interface_convergence ${fenics}/interface_convergence.py
  --levels 16 32 64 128 --check --start-server $<TARGET_FILE:ralign-server>)
ralign_python_test(examples.fenics_moving_interface ${fenics}/moving_interface.py
  --check --start-server $<TARGET_FILE:ralign-server>)
# Issue 25's 3-D targets, through the ralign binary (no server); h = 0.2, 0.1, 0.05 take about
# 25 s (60 s with a cold JIT cache), h = 0.025 would add four minutes. Skipped (77) while the
# binary cannot align tetrahedral meshes.
ralign_python_test(examples.fenics_interface_convergence_3d ${fenics}/interface_convergence_3d.py
  --levels 0.2 0.1 0.05 --check --ralign $<TARGET_FILE:ralign>)

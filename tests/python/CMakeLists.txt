# Layer 9: the Python package casadyn (pytest), as setup.sh installed it into .venv. The
# functions against the CLI's eval and Pinocchio, the function options (contacts, fext_frames,
# symbolic_parameters), the API and its errors; and the package
# itself (ldd of the extension, a wheel installed into a fresh venv), apart because it builds.
add_test(NAME python
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -c ${PROJECT_SOURCE_DIR}/tests/pytest.ini
    ${CMAKE_CURRENT_SOURCE_DIR}/test_functions.py ${CMAKE_CURRENT_SOURCE_DIR}/test_options.py
    ${CMAKE_CURRENT_SOURCE_DIR}/test_api.py ${CMAKE_CURRENT_SOURCE_DIR}/test_api_doc.py
    ${CMAKE_CURRENT_SOURCE_DIR}/test_evaluate_batch.py ${CMAKE_CURRENT_SOURCE_DIR}/test_threads.py)
add_test(NAME python_package
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -c ${PROJECT_SOURCE_DIR}/tests/pytest.ini
    ${CMAKE_CURRENT_SOURCE_DIR}/test_package.py)
# The derivative symbols of generated libraries inside CasADi's AD and IPOPT (apart: it compiles
# three libraries, and runs beside the others).
add_test(NAME python_derivative_symbols
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -c ${PROJECT_SOURCE_DIR}/tests/pytest.ini
    ${CMAKE_CURRENT_SOURCE_DIR}/test_derivative_symbols.py)
# casadyn.dask on a LocalCluster of two worker processes (apart: it starts the cluster).
add_test(NAME python_dask
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -c ${PROJECT_SOURCE_DIR}/tests/pytest.ini
    ${CMAKE_CURRENT_SOURCE_DIR}/test_dask.py)
# MJCF models against MuJoCo itself (the gymnasium wheel's models and tests/models/mjcf/).
add_test(NAME python_mjcf
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -c ${PROJECT_SOURCE_DIR}/tests/pytest.ini
    ${CMAKE_CURRENT_SOURCE_DIR}/test_mjcf_mujoco.py)
set_tests_properties(python python_package python_derivative_symbols python_mjcf python_dask
  PROPERTIES TIMEOUT 900
  ENVIRONMENT "CASADYN_BIN=$<TARGET_FILE:casadyn_cli>;CASADYN_BUILD_DIR=${PROJECT_BINARY_DIR};CASADYN_ROBOT_DATA=${CASADYN_ROBOT_DATA}")
# One wheel build at a time in build/python: not beside setup.sh's (it has finished) nor another.
set_tests_properties(python_package PROPERTIES RUN_SERIAL ON)

# Included by tests/peers/CMakeLists.txt: the Python cross-checks (casadyn's CLI against
# Pinocchio and PyBullet, tests/peers/test_*_crosscheck.py) as one ctest test. They call
# build/casadyn, so the casadyn_cli target must be built first (the default `all` does it).
# Needs pytest in the project environment (setup.sh's PY_PACKAGES).
add_test(NAME peers_pytest
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(peers_pytest PROPERTIES TIMEOUT 300
  ENVIRONMENT "CASADYN_BUILD_DIR=${PROJECT_BINARY_DIR};CASADYN_CLI=$<TARGET_FILE:casadyn_cli>")

# The command-line tests (pytest, the project's Python), on the built `casadyn`.
# Included by tests/CMakeLists.txt: include(${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.cmake)
add_test(NAME cli
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_LIST_DIR})
set_tests_properties(cli PROPERTIES
  ENVIRONMENT "CASADYN_BIN=$<TARGET_FILE:casadyn_cli>" TIMEOUT 300)

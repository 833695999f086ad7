# The command line on hostile input (pytest, the project's Python), on the built `casadyn`.
# Included by tests/CMakeLists.txt.
add_test(NAME hostile
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_LIST_DIR})
set_tests_properties(hostile PROPERTIES
  ENVIRONMENT "CASADYN_BIN=$<TARGET_FILE:casadyn_cli>" TIMEOUT 600)

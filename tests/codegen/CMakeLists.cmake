# `casadyn generate` from Python (pytest, the project's Python), on the built `casadyn`.
# Included by tests/CMakeLists.txt.
add_test(NAME codegen_python
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_LIST_DIR})
set_tests_properties(codegen_python PROPERTIES
  ENVIRONMENT "CASADYN_BIN=$<TARGET_FILE:casadyn_cli>" TIMEOUT 300)

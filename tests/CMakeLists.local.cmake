# Included by tests/CMakeLists.txt. The installed package works for a separate project:
# `cmake --install` into a temporary prefix, then find_package(casadyn) from tests/install/.
add_test(NAME install_consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/run.sh ${PROJECT_BINARY_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/install_consumer ${Python3_EXECUTABLE} ${CMAKE_COMMAND})
set_tests_properties(install_consumer PROPERTIES TIMEOUT 300)

# Included by tests/CMakeLists.txt (tests/install/CMakeLists.txt is the consumer project
# itself). The installed package works for a separate project: `cmake --install` into a
# temporary prefix, then find_package(casadyn) from tests/install/.
add_test(NAME install_consumer
  COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/run.sh ${PROJECT_BINARY_DIR}
    ${CMAKE_CURRENT_BINARY_DIR}/install_consumer ${Python3_EXECUTABLE} ${CMAKE_COMMAND})
set_tests_properties(install_consumer PROPERTIES TIMEOUT 300)

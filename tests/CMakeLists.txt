find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file: tests/test_<layer or algorithm>.cpp.
file(GLOB CASADYN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${CASADYN_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE casadyn GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    CASADYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CASADYN_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/peers/CMakeLists.txt AND CASADYN_BUILD_PEER_TESTS)
  add_subdirectory(peers)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.local.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.local.cmake)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/hostile/CMakeLists.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/codegen/CMakeLists.cmake)

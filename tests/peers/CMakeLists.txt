# Cross-check executables that link peer libraries. Each peer lives in its own executable:
# Pinocchio (from the libpinocchio wheel, with its own cmeel-built boost, urdfdom and
# tinyxml2 v11) never shares a process with casadyn_core (Debian's tinyxml2 v9), and KDL
# (Debian's urdfdom, Debian's tinyxml2) may.
#
# Everything found here stays in this directory's scope: find_package() results and imported
# targets made in a subdirectory are not visible to the parent project.

include(${PROJECT_SOURCE_DIR}/cmake/CasadynPeers.cmake)  # CASADYN_CMEEL_PREFIX, CASADYN_ROBOT_DATA

function(casadyn_peer_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;RPATH" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    CASADYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CASADYN_BINARY_DIR="${PROJECT_BINARY_DIR}"
    CASADYN_ROBOT_DATA="${CASADYN_ROBOT_DATA}")
  # The wheels' libraries are not on the loader's path: record their folders in the RPATH.
  set_target_properties(${name} PROPERTIES BUILD_RPATH "${ARG_RPATH}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# --- Pinocchio: casadi::casadi + pinocchio only; never casadyn_core (two tinyxml2 ABIs). ---
casadyn_find_pinocchio()
if(TARGET pinocchio::pinocchio)
  file(GLOB CASADYN_PINOCCHIO_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_peer_pinocchio*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_pinocchio*.cpp)
  foreach(source ${CASADYN_PINOCCHIO_TESTS})
    get_filename_component(name ${source} NAME_WE)
    casadyn_peer_test(${name} SOURCES ${source}
      LIBS casadi::casadi pinocchio::pinocchio
      RPATH "${CASADI_LIBRARY_DIR};${CASADYN_CMEEL_PREFIX}/lib;${CASADYN_CMEEL_PREFIX}/lib64")
  endforeach()
else()
  message(WARNING "casadyn: Pinocchio's C++ library not found under ${CASADYN_CMEEL_PREFIX}; "
    "the Pinocchio cross-checks are not built (run ./setup.sh)")
endif()

# --- KDL: Debian's orocos-kdl and kdl_parser (Debian urdfdom, Debian tinyxml2, as casadyn_core). ---
casadyn_find_kdl()
if(TARGET casadyn_peer_kdl)
  file(GLOB CASADYN_KDL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_peer_kdl*.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/test_kdl*.cpp)
  foreach(source ${CASADYN_KDL_TESTS})
    get_filename_component(name ${source} NAME_WE)
    casadyn_peer_test(${name} SOURCES ${source} LIBS casadyn_core casadyn_peer_kdl)
  endforeach()
else()
  message(WARNING "casadyn: KDL or kdl_parser not found; the KDL cross-checks are not built "
    "(run ./setup.sh)")
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/pytest.cmake)

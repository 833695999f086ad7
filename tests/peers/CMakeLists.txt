# Cross-check executables that link peer libraries. Each peer lives in its own executable:
# Pinocchio (from the libpinocchio wheel, with its own cmeel-built boost, urdfdom and
# tinyxml2 v11) never shares a process with casadyn_core (Debian's tinyxml2 v9), and KDL
# (Debian's urdfdom, Debian's tinyxml2) may.
#
# Everything found here stays in this directory's scope: find_package() results and imported
# targets made in a subdirectory are not visible to the parent project.

# The project's site-packages: CasADi's wheel sits in <site-packages>/casadi, Pinocchio's
# (and its dependencies') C++ prefix in <site-packages>/cmeel.prefix.
get_filename_component(CASADYN_SITE_PACKAGES "${CASADI_PYTHON_DIR}" DIRECTORY)
set(CASADYN_CMEEL_PREFIX "${CASADYN_SITE_PACKAGES}/cmeel.prefix")
set(CASADYN_ROBOT_DATA "${CASADYN_CMEEL_PREFIX}/share/example-robot-data/robots")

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
# A function, so that the search paths set here end with it; the imported targets it makes
# belong to this directory (not visible to the main project).
function(casadyn_find_pinocchio)
  if(NOT EXISTS "${CASADYN_CMEEL_PREFIX}/lib/cmake/pinocchio/pinocchioConfig.cmake")
    return()
  endif()
  # The cmeel prefix first, so that Boost, urdfdom, urdfdom_headers, coal, console_bridge and
  # tinyxml2 come from the wheels Pinocchio was built against, not from Debian. Eigen (header
  # only) is Debian's unless a cmeel-eigen wheel is installed.
  list(PREPEND CMAKE_PREFIX_PATH "${CASADYN_CMEEL_PREFIX}")
  # Pinocchio asks for CMake's FindBoost module, which does not know Boost 1.90 by name.
  set(Boost_NO_WARN_NEW_VERSIONS ON)
  find_package(pinocchio CONFIG PATHS "${CASADYN_CMEEL_PREFIX}/lib/cmake/pinocchio" NO_DEFAULT_PATH)
  if(pinocchio_FOUND)
    message(STATUS "casadyn: Pinocchio ${pinocchio_VERSION} from ${CASADYN_CMEEL_PREFIX}")
  endif()
endfunction()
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
# kdl_parser's CMake config drags in ROS's urdf/pluginlib/ament (which need ROS Python
# modules), so find its header and library directly.
find_package(orocos_kdl CONFIG QUIET)
find_path(CASADYN_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
find_library(CASADYN_KDL_PARSER_LIBRARY kdl_parser)
if(orocos_kdl_FOUND AND CASADYN_KDL_PARSER_INCLUDE_DIR AND CASADYN_KDL_PARSER_LIBRARY)
  message(STATUS "casadyn: KDL ${orocos_kdl_VERSION} with ${CASADYN_KDL_PARSER_LIBRARY}")
  add_library(casadyn_peer_kdl INTERFACE)
  target_include_directories(casadyn_peer_kdl SYSTEM INTERFACE ${orocos_kdl_INCLUDE_DIRS}
    ${CASADYN_KDL_PARSER_INCLUDE_DIR})
  target_link_libraries(casadyn_peer_kdl INTERFACE ${orocos_kdl_LIBRARIES} ${CASADYN_KDL_PARSER_LIBRARY})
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

# Finding the peer libraries that tests/peers and bench/ link (never the product).
# Include it from a subdirectory: Pinocchio's imported targets belong to the directory that
# calls casadyn_find_pinocchio(), so each user calls it in its own scope.
#
#   CASADYN_CMEEL_PREFIX  <site-packages>/cmeel.prefix (Pinocchio's wheel and its dependencies)
#   CASADYN_ROBOT_DATA    example-robot-data's robots/ folder
#   casadyn_find_pinocchio()  pinocchio::pinocchio, with the cmeel prefix's Boost, urdfdom and
#                             tinyxml2 v11 (never in one process with casadyn_core)
#   casadyn_find_kdl()        the INTERFACE target casadyn_peer_kdl (Debian orocos-kdl and
#                             kdl_parser, Debian urdfdom and tinyxml2), if found

# The project's site-packages: CasADi's wheel sits in <site-packages>/casadi, Pinocchio's
# (and its dependencies') C++ prefix in <site-packages>/cmeel.prefix.
get_filename_component(CASADYN_SITE_PACKAGES "${CASADI_PYTHON_DIR}" DIRECTORY)
set(CASADYN_CMEEL_PREFIX "${CASADYN_SITE_PACKAGES}/cmeel.prefix")
set(CASADYN_ROBOT_DATA "${CASADYN_CMEEL_PREFIX}/share/example-robot-data/robots")

# A function, so that the search paths set here end with it; the imported targets it makes
# belong to the calling directory (not visible to the main project).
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
    set(CASADYN_PINOCCHIO_VERSION "${pinocchio_VERSION}" PARENT_SCOPE)
  endif()
endfunction()

# kdl_parser's CMake config drags in ROS's urdf/pluginlib/ament (which need ROS Python
# modules), so find its header and library directly. casadyn_peer_kdl is a global target:
# made once, by whichever directory asks first.
macro(casadyn_find_kdl)
  find_package(orocos_kdl CONFIG QUIET)
  find_path(CASADYN_KDL_PARSER_INCLUDE_DIR kdl_parser/kdl_parser.hpp)
  find_library(CASADYN_KDL_PARSER_LIBRARY kdl_parser)
  if(orocos_kdl_FOUND AND CASADYN_KDL_PARSER_INCLUDE_DIR AND CASADYN_KDL_PARSER_LIBRARY
     AND NOT TARGET casadyn_peer_kdl)
    message(STATUS "casadyn: KDL ${orocos_kdl_VERSION} with ${CASADYN_KDL_PARSER_LIBRARY}")
    add_library(casadyn_peer_kdl INTERFACE)
    target_include_directories(casadyn_peer_kdl SYSTEM INTERFACE ${orocos_kdl_INCLUDE_DIRS}
      ${CASADYN_KDL_PARSER_INCLUDE_DIR})
    target_link_libraries(casadyn_peer_kdl INTERFACE ${orocos_kdl_LIBRARIES} ${CASADYN_KDL_PARSER_LIBRARY})
  endif()
endmacro()

# Cross-checks against the peer libraries. Each peer lives in its own executable: Pinocchio
# (from the libpinocchio wheel, with its own cmeel-built boost, urdfdom and tinyxml2 v11) never
# shares a process with casadyn_core (Debian's tinyxml2 v9), and KDL (Debian's urdfdom,
# Debian's tinyxml2) may. The Python cross-checks (casadyn's command line against Pinocchio's
# bindings and PyBullet) are one ctest test, peers_pytest.
#
# Everything found here stays in this directory's scope: find_package() results and imported
# targets made in a subdirectory are not visible to the parent project.

include(${PROJECT_SOURCE_DIR}/cmake/CasadynPeers.cmake)  # CASADYN_CMEEL_PREFIX, CASADYN_ROBOT_DATA

# --- Pinocchio: casadi::casadi + pinocchio only; never casadyn_core (two tinyxml2 ABIs). ---
casadyn_find_pinocchio()
if(TARGET pinocchio::pinocchio)
  # The wheels' libraries are not on the loader's path: their folders go in the RPATH.
  casadyn_add_test(test_peer_pinocchio_link SOURCES test_peer_pinocchio_link.cpp
    LIBS casadi::casadi pinocchio::pinocchio OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    RPATH "${CASADI_LIBRARY_DIR};${CASADYN_CMEEL_PREFIX}/lib;${CASADYN_CMEEL_PREFIX}/lib64")
else()
  message(WARNING "casadyn: Pinocchio's C++ library not found under ${CASADYN_CMEEL_PREFIX}; "
    "the Pinocchio link test is not built (run ./setup.sh)")
endif()

# --- KDL: Debian's orocos-kdl and kdl_parser (Debian urdfdom, Debian tinyxml2, as casadyn_core). ---
casadyn_find_kdl()
if(TARGET casadyn_peer_kdl)
  casadyn_add_test(test_peer_kdl_link SOURCES test_peer_kdl_link.cpp
    LIBS casadyn_core casadyn_peer_kdl OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  casadyn_add_test(test_kdl_crosscheck SOURCES test_kdl_crosscheck.cpp
    LIBS casadyn_core casadyn_peer_kdl OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
else()
  message(WARNING "casadyn: KDL or kdl_parser not found; the KDL cross-checks are not built "
    "(run ./setup.sh)")
endif()

# --- Python: tests/peers/test_*.py against Pinocchio's bindings and PyBullet. ---
# 160 s here under load (issues 13, 14 added the legged and regressor cross-checks); the limit
# catches a hang, not a slow machine
casadyn_add_pytest(peers_pytest ${CMAKE_CURRENT_SOURCE_DIR} TIMEOUT 900)

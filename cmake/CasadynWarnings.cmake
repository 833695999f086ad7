# The warning flags of casadyn's own targets (the libraries, the CLI, the benchmark tool and
# its workers, the fuzz target; the tests call it too).
#
#   casadyn_strict_warnings(<target>...)
#       -Wall -Wextra on the target's own sources, with warnings as errors. Headers of peer
#       and third-party libraries must reach it as SYSTEM include directories (below), so that
#       their warnings, deprecations included, are never reported against casadyn.
#
# Warnings as errors use the COMPILE_WARNING_AS_ERROR target property (CMake 3.24), so that
# one build can turn them off without an edit, e.g. with a compiler newer than the ones the
# tree is checked on (GCC 12, Clang 14):
#   cmake -S . -B build --compile-no-warning-as-error
# or, for a configured build, -DCASADYN_WARNINGS_AS_ERRORS=OFF.
#
# SYSTEM include directories: every dependency comes in as an IMPORTED target (casadi::casadi
# from the Python wheel, tinyxml2::tinyxml2, nlohmann_json::nlohmann_json, CLI11::CLI11,
# GTest::*, pinocchio::pinocchio with the cmeel prefix's Boost, Eigen, urdfdom and coal), whose
# INTERFACE_INCLUDE_DIRECTORIES CMake passes with -isystem; casadyn_peer_kdl
# (cmake/CasadynPeers.cmake) is the one non-imported target and declares its directories with
# target_include_directories(SYSTEM). casadyn_system_dependencies() makes this explicit for
# imported targets, so that a package config that sets IMPORTED_NO_SYSTEM (or a SYSTEM
# property of false) cannot turn a peer's headers into casadyn's.
#
#   casadyn_system_dependencies(<imported target>...)
#       marks the given imported targets (those that exist) as SYSTEM.

include_guard(GLOBAL)

option(CASADYN_WARNINGS_AS_ERRORS "Treat warnings as errors on casadyn's own targets" ON)

function(casadyn_strict_warnings)
  foreach(target IN LISTS ARGN)
    if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
      target_compile_options(${target} PRIVATE -Wall -Wextra)
    endif()
    if(CASADYN_WARNINGS_AS_ERRORS)
      if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.24)
        # Honours `cmake --compile-no-warning-as-error`.
        set_property(TARGET ${target} PROPERTY COMPILE_WARNING_AS_ERROR ON)
      elseif(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
        target_compile_options(${target} PRIVATE -Werror)
      endif()
    endif()
  endforeach()
endfunction()

function(casadyn_system_dependencies)
  foreach(target IN LISTS ARGN)
    if(NOT TARGET ${target})
      continue()
    endif()
    get_target_property(_imported ${target} IMPORTED)
    if(NOT _imported)
      message(FATAL_ERROR "casadyn_system_dependencies: ${target} is not an imported target")
    endif()
    # An ALIAS of an imported target cannot take properties: resolve it.
    get_target_property(_aliased ${target} ALIASED_TARGET)
    if(_aliased)
      set(target ${_aliased})
    endif()
    set_property(TARGET ${target} PROPERTY IMPORTED_NO_SYSTEM OFF)
    if(CMAKE_VERSION VERSION_GREATER_EQUAL 3.25)
      set_property(TARGET ${target} PROPERTY SYSTEM ON)
    endif()
  endforeach()
endfunction()

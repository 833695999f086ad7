# The benchmark tool and its workers, outside the product (docs/design.md "Layers"):
#   casadyn-bench             links casadyn (generated code through dlopen, numeric, CasADi VM)
#                             and runs the workers below and bench/workers/*.py
#   casadyn-bench-pinocchio   links Pinocchio only (its tinyxml2 v11 never meets casadyn_core's v9)
#   casadyn-bench-kdl         links KDL and kdl_parser only
#   casadyn-bench-pinocchio-casadi  Pinocchio's algorithms on casadi::SX, saved as .casadi
#                             (Pinocchio and CasADi only; bench/workers/bench_pinocchio_casadi.py)
#   casadyn-bench-pinocchio-cppadcg  Pinocchio's code generation (CodeGen* on CppADCodeGen),
#                             compiled and timed in the worker (Pinocchio and CppADCodeGen only)
#   casadyn-bench-mujoco      MuJoCo's ID, M and FD beside casadyn's generated code for an MJCF
#                             model (libmujoco of the mujoco wheel only; mujoco/bench_mujoco.py)
# Each worker prints its results as JSON on stdout; casadyn-bench merges them.
include(${PROJECT_SOURCE_DIR}/cmake/CasadynPeers.cmake)

# A worker option's value as ON, SMOKE or OFF (any CMake false value is OFF, any true one ON):
# SMOKE is not a CMake boolean, so if() alone would read it as false.
function(casadyn_worker_mode option out)
  set(mode "${${option}}")
  if(NOT mode STREQUAL "SMOKE")
    if(mode)
      set(mode ON)
    else()
      set(mode OFF)
    endif()
  endif()
  set(${out} ${mode} PARENT_SCOPE)
endfunction()

add_executable(casadyn_bench main.cpp)
set_target_properties(casadyn_bench PROPERTIES OUTPUT_NAME casadyn-bench
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} BUILD_RPATH "${CASADI_LIBRARY_DIR}")
target_link_libraries(casadyn_bench PRIVATE casadyn nlohmann_json::nlohmann_json CLI11::CLI11 ${CMAKE_DL_LIBS})
string(TOUPPER "${CMAKE_BUILD_TYPE}" _bench_config)
target_compile_definitions(casadyn_bench PRIVATE
  CASADYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CASADYN_PYTHON="${Python3_EXECUTABLE}"
  CASADYN_CXX_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  CASADYN_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bench_config}}")
casadyn_strict_warnings(casadyn_bench)

casadyn_find_pinocchio()
if(TARGET pinocchio::pinocchio)
  add_executable(casadyn_bench_pinocchio worker_pinocchio.cpp)
  set_target_properties(casadyn_bench_pinocchio PROPERTIES OUTPUT_NAME casadyn-bench-pinocchio
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
    BUILD_RPATH "${CASADYN_CMEEL_PREFIX}/lib;${CASADYN_CMEEL_PREFIX}/lib64")
  target_link_libraries(casadyn_bench_pinocchio PRIVATE pinocchio::pinocchio)
  casadyn_system_dependencies(pinocchio::pinocchio)
  casadyn_strict_warnings(casadyn_bench_pinocchio)

  # Pinocchio's templates on casadi::SX (pinocchio_casadi/): one translation unit per algorithm,
  # compiled at -O0 (the program only builds expressions once; at -O1 the SX instantiations take
  # minutes of GCC time). The URDF parser on double comes from libpinocchio. Each algorithm's
  # unit costs 70-150 s of GCC CPU:
  #   ON (default)   all five functions (the benchmark)
  #   SMOKE          inverse_dynamics only, for its smoke test (what ./setup.sh's first configure
  #                  asks for: the CI budget); the worker reports the other four as not built
  #   OFF            no worker
  set(CASADYN_BENCH_PINOCCHIO_CASADI ON CACHE STRING
    "casadyn-bench-pinocchio-casadi (Pinocchio's algorithms on casadi::SX): ON (all five), SMOKE (inverse_dynamics only) or OFF")
  set_property(CACHE CASADYN_BENCH_PINOCCHIO_CASADI PROPERTY STRINGS ON SMOKE OFF)
  casadyn_worker_mode(CASADYN_BENCH_PINOCCHIO_CASADI _pc_mode)
  if(_pc_mode)
    set(_pc_sources main.cpp rnea.cpp)
    if(_pc_mode STREQUAL "ON")
      list(APPEND _pc_sources aba.cpp crba.cpp rnea_derivatives.cpp aba_derivatives.cpp
        offered_all.cpp)
    else()
      list(APPEND _pc_sources offered_smoke.cpp)
    endif()
    list(TRANSFORM _pc_sources PREPEND pinocchio_casadi/)
    add_executable(casadyn_bench_pinocchio_casadi ${_pc_sources})
    set_target_properties(casadyn_bench_pinocchio_casadi PROPERTIES
      OUTPUT_NAME casadyn-bench-pinocchio-casadi RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
      BUILD_RPATH "${CASADYN_CMEEL_PREFIX}/lib;${CASADYN_CMEEL_PREFIX}/lib64;${CASADI_LIBRARY_DIR}")
    target_link_libraries(casadyn_bench_pinocchio_casadi PRIVATE pinocchio::pinocchio
      casadi::casadi)
    target_compile_options(casadyn_bench_pinocchio_casadi PRIVATE -O0 -g0)
    casadyn_strict_warnings(casadyn_bench_pinocchio_casadi)
  endif()

  # Pinocchio's code generation (pinocchio_cppadcg/): the CodeGen* classes of
  # codegen/cppadcg-algo.hpp on CppADCodeGen (headers of the cmeel-cppadcodegen and cmeel-cppad
  # wheels in the cmeel prefix), one translation unit per algorithm at -O0 like the SX worker.
  # Each generator (with its reference on double) costs 110-250 s of GCC CPU and about 4 GB,
  # main.cpp about 30 s:
  #   OFF (default)  no worker (the CI budget)
  #   SMOKE          the worker with inverse_dynamics only (about 300 s of CPU): the smoke test
  #   ON             all five functions (the benchmark: CASADYN_BENCH_PINOCCHIO_CPPADCG=ON ./setup.sh)
  set(CASADYN_BENCH_PINOCCHIO_CPPADCG OFF CACHE STRING
    "casadyn-bench-pinocchio-cppadcg: SMOKE (inverse_dynamics only), ON (all five) or OFF")
  set_property(CACHE CASADYN_BENCH_PINOCCHIO_CPPADCG PROPERTY STRINGS OFF SMOKE ON)
  casadyn_worker_mode(CASADYN_BENCH_PINOCCHIO_CPPADCG _cg_mode)
  find_library(CASADYN_CPPAD_LIB cppad_lib PATHS "${CASADYN_CMEEL_PREFIX}/lib" NO_DEFAULT_PATH)
  set(_cg_found OFF)
  if(EXISTS "${CASADYN_CMEEL_PREFIX}/include/cppad/cg.hpp" AND CASADYN_CPPAD_LIB)
    set(_cg_found ON)
  endif()
  if(_cg_found AND _cg_mode)
    set(_cg_generators rnea.cpp)
    set(_cg_offered offered_smoke.cpp)
    if(_cg_mode STREQUAL "ON")
      list(APPEND _cg_generators aba.cpp crba.cpp rnea_derivatives.cpp aba_derivatives.cpp)
      set(_cg_offered offered_all.cpp)
    endif()
    list(TRANSFORM _cg_generators PREPEND pinocchio_cppadcg/)
    add_executable(casadyn_bench_pinocchio_cppadcg pinocchio_cppadcg/main.cpp
      pinocchio_cppadcg/version.cpp pinocchio_cppadcg/${_cg_offered} ${_cg_generators})
    set_target_properties(casadyn_bench_pinocchio_cppadcg PROPERTIES
      OUTPUT_NAME casadyn-bench-pinocchio-cppadcg RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}
      BUILD_RPATH "${CASADYN_CMEEL_PREFIX}/lib;${CASADYN_CMEEL_PREFIX}/lib64")
    target_link_libraries(casadyn_bench_pinocchio_cppadcg PRIVATE pinocchio::pinocchio
      ${CASADYN_CPPAD_LIB} nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
    # The generators at -O0 (they tape once); main.cpp, which times, with the build's flags.
    set_source_files_properties(${_cg_generators} PROPERTIES COMPILE_OPTIONS "-O0;-g0")
    casadyn_strict_warnings(casadyn_bench_pinocchio_cppadcg)
  elseif(_cg_mode STREQUAL "ON")
    message(FATAL_ERROR "casadyn: CASADYN_BENCH_PINOCCHIO_CPPADCG needs CppADCodeGen and CppAD "
      "in ${CASADYN_CMEEL_PREFIX} (PyPI cmeel-cppadcodegen, cmeel-cppad: ./setup.sh)")
  elseif(_cg_mode)
    message(WARNING "casadyn: no CppADCodeGen in ${CASADYN_CMEEL_PREFIX}; "
      "casadyn-bench-pinocchio-cppadcg is not built (run ./setup.sh)")
  endif()
else()
  message(WARNING "casadyn: Pinocchio's C++ library not found under ${CASADYN_CMEEL_PREFIX}; "
    "casadyn-bench-pinocchio is not built (run ./setup.sh)")
endif()

casadyn_find_kdl()
if(TARGET casadyn_peer_kdl)
  add_executable(casadyn_bench_kdl worker_kdl.cpp)
  set_target_properties(casadyn_bench_kdl PROPERTIES OUTPUT_NAME casadyn-bench-kdl
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
  target_link_libraries(casadyn_bench_kdl PRIVATE casadyn_peer_kdl)
  casadyn_strict_warnings(casadyn_bench_kdl)
else()
  message(WARNING "casadyn: KDL or kdl_parser not found; casadyn-bench-kdl is not built")
endif()

# MuJoCo's C library and headers from the mujoco wheel (no CMake config there): an imported
# target on the versioned file the wheel ships (libmujoco.so.X.Y.Z, its soname).
set(CASADYN_MUJOCO_DIR "${CASADYN_SITE_PACKAGES}/mujoco")
file(GLOB _mujoco_libraries "${CASADYN_MUJOCO_DIR}/libmujoco.so*")
set(_mujoco_found OFF)
if(_mujoco_libraries AND EXISTS "${CASADYN_MUJOCO_DIR}/include/mujoco/mujoco.h")
  set(_mujoco_found ON)
endif()
option(CASADYN_BENCH_MUJOCO "casadyn-bench-mujoco (MuJoCo's dynamics beside casadyn's, from C++)"
  ${_mujoco_found})
if(NOT _mujoco_found)
  message(STATUS "casadyn: no libmujoco and mujoco/mujoco.h in ${CASADYN_MUJOCO_DIR} (the mujoco "
    "wheel); casadyn-bench-mujoco is not built")
elseif(CASADYN_BENCH_MUJOCO)
  list(SORT _mujoco_libraries)
  list(GET _mujoco_libraries 0 _mujoco_library)
  add_library(casadyn_peer_mujoco SHARED IMPORTED)
  set_target_properties(casadyn_peer_mujoco PROPERTIES IMPORTED_LOCATION "${_mujoco_library}"
    INTERFACE_INCLUDE_DIRECTORIES "${CASADYN_MUJOCO_DIR}/include")
  casadyn_system_dependencies(casadyn_peer_mujoco)
  add_executable(casadyn_bench_mujoco mujoco/main.cpp)
  set_target_properties(casadyn_bench_mujoco PROPERTIES OUTPUT_NAME casadyn-bench-mujoco
    RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR} BUILD_RPATH "${CASADYN_MUJOCO_DIR}")
  target_include_directories(casadyn_bench_mujoco PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(casadyn_bench_mujoco PRIVATE
    CASADYN_CXX_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
    CASADYN_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_bench_config}}")
  target_link_libraries(casadyn_bench_mujoco PRIVATE casadyn_peer_mujoco
    nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
  casadyn_strict_warnings(casadyn_bench_mujoco)
  message(STATUS "casadyn: MuJoCo from ${_mujoco_library}")
endif()

if(CASADYN_BUILD_TESTS)
  include(${CMAKE_CURRENT_SOURCE_DIR}/ctest.cmake)
endif()

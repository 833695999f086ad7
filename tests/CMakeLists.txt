# The tests mirror the layers (docs/design.md "Layers"), one folder each:
#   urdf/        layer 1, the URDF reader (and corpus/, the bad and warning URDFs)
#   model/       layers 2-3, the model
#   algorithms/  layer 4, the algorithms on double
#   catalogue/   layer 5, the function catalogue and its names
#   symbolic/    layer 6, the algorithms on casadi::SX and the catalogue's functions
#   codegen/     layer 7, code generation (C++ and pytest)
#   cli/         layer 8, the command line (pytest)
#   hostile/     the command line on hostile input (pytest)
#   python/      layer 9, the Python package (pytest)
#   examples/    the examples of examples/ on short horizons
#   peers/       cross-checks against Pinocchio, KDL and PyBullet
#   install/     the installed package, used by a separate project
# Shared: support/ (C++ helpers, the sampler), conftest.py and pytest.ini (the Python tests'
# fixtures), models/ (small URDFs with closed forms).
find_package(GTest REQUIRED)
include(GoogleTest)
include(${PROJECT_SOURCE_DIR}/cmake/CasadynPeers.cmake)  # CASADYN_ROBOT_DATA

# What every C++ test includes: support/ and the paths, as compile definitions. No library:
# tests/peers' Pinocchio executable must not link casadyn_core.
add_library(casadyn_test_support INTERFACE)
target_include_directories(casadyn_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(casadyn_test_support INTERFACE
  CASADYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" CASADYN_BINARY_DIR="${PROJECT_BINARY_DIR}"
  CASADYN_ROBOT_DATA="${CASADYN_ROBOT_DATA}")

# casadyn_add_test(NAME SOURCES <files> LIBS <libraries> [RPATH <dirs>] [OUTPUT_DIRECTORY <dir>])
# One GoogleTest executable, its tests registered with ctest one by one. Warnings are errors
# in the test sources. Third-party headers (GoogleTest, CasADi, Pinocchio, Eigen, Boost,
# nlohmann_json) come from imported targets, whose include directories CMake passes as
# -isystem (NO_SYSTEM_FROM_IMPORTED is kept off here); KDL's are declared SYSTEM in
# cmake/CasadynPeers.cmake. So their warnings do not count.
function(casadyn_add_test name)
  cmake_parse_arguments(ARG "" "OUTPUT_DIRECTORY" "SOURCES;LIBS;RPATH" ${ARGN})
  if(NOT ARG_OUTPUT_DIRECTORY)
    set(ARG_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} casadyn_test_support GTest::gtest_main)
  casadyn_strict_warnings(${name})  # -Wall -Wextra, warnings as errors (cmake/CasadynWarnings.cmake)
  set_target_properties(${name} PROPERTIES NO_SYSTEM_FROM_IMPORTED OFF
    RUNTIME_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY} BUILD_RPATH "${ARG_RPATH}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# casadyn_add_pytest(NAME <folder> [TIMEOUT <s>]): pytest (the project's Python) on one
# folder, on the built `casadyn`. tests/pytest.ini makes tests/ pytest's rootdir, so that
# tests/conftest.py is loaded for every folder.
function(casadyn_add_pytest name folder)
  cmake_parse_arguments(ARG "" "TIMEOUT" "" ${ARGN})
  add_test(NAME ${name}
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -c ${PROJECT_SOURCE_DIR}/tests/pytest.ini ${folder})
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT}
    ENVIRONMENT "CASADYN_BIN=$<TARGET_FILE:casadyn_cli>;CASADYN_BUILD_DIR=${PROJECT_BINARY_DIR};CASADYN_ROBOT_DATA=${CASADYN_ROBOT_DATA}")
endfunction()

add_subdirectory(urdf)
add_subdirectory(mjcf)
add_subdirectory(model)
add_subdirectory(algorithms)
add_subdirectory(catalogue)
add_subdirectory(symbolic)
add_subdirectory(codegen)
add_subdirectory(cli)
add_subdirectory(hostile)
# The Python package is built by pip (setup.sh), never with the sanitizers: in a sanitizer build
# these tests would only re-test the same extension (and rebuild its wheel).
if(NOT CASADYN_SANITIZE)
  add_subdirectory(python)
  # casadyn.urdf2casadi beside urdf2casadi 1.0.0 and Pinocchio (pytest, the installed package)
  casadyn_add_pytest(python_urdf2casadi ${CMAKE_CURRENT_SOURCE_DIR}/python/test_urdf2casadi.py
    TIMEOUT 120)
  add_subdirectory(examples)  # examples/ on short horizons, the installed package
  add_subdirectory(docs)  # the snippets of README.md and docs/, run as written
endif()
if(CASADYN_BUILD_PEER_TESTS)
  add_subdirectory(peers)
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/install/ctest.cmake)

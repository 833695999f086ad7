cmake_minimum_required(VERSION 3.22)
project(casadyn VERSION 0.2.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The lab (tests, the peer cross-checks, the benchmarks) stays out of a project that adds
# casadyn with add_subdirectory or FetchContent; setup.sh and CI turn the peers and benchmarks on.
option(CASADYN_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(CASADYN_BUILD_PEER_TESTS "Build the cross-checks that link Pinocchio and KDL" OFF)
option(CASADYN_BUILD_BENCH "Build casadyn-bench and its peer workers" OFF)
option(CASADYN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CASADYN_BUILD_CLI "Build the casadyn command-line tool" ON)
option(CASADYN_INSTALL "Install the libraries, headers, package config and the CLI" ON)
# The Python package (python/, layer 9): pyproject.toml turns these on for scikit-build-core.
option(CASADYN_PYTHON "Build the Python extension casadyn._casadyn" OFF)
option(CASADYN_BUNDLED_TINYXML2
  "Compile the bundled tinyxml2 (third_party/tinyxml2) into a static library instead of using the system's" OFF)

if(CASADYN_PYTHON)
  # Everything linked into the extension keeps its symbols to itself.
  set(CMAKE_CXX_VISIBILITY_PRESET hidden)
  set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
endif()

if(CASADYN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(cmake/CasadynWarnings.cmake)
include(cmake/FindCasadiFromPython.cmake)

if(CASADYN_BUNDLED_TINYXML2)
  # Debian ships no static tinyxml2; the wheel must not need a shared one (third_party/tinyxml2).
  add_library(casadyn_tinyxml2 STATIC third_party/tinyxml2/tinyxml2.cpp)
  set_target_properties(casadyn_tinyxml2 PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(casadyn_tinyxml2 SYSTEM PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/third_party/tinyxml2>)
  add_library(tinyxml2::tinyxml2 ALIAS casadyn_tinyxml2)
else()
  find_package(tinyxml2 CONFIG REQUIRED)
  casadyn_system_dependencies(tinyxml2::tinyxml2)
endif()
find_package(nlohmann_json 3 REQUIRED)
if(CASADYN_BUILD_CLI)
  find_package(CLI11 CONFIG REQUIRED)
endif()
casadyn_system_dependencies(casadi::casadi nlohmann_json::nlohmann_json CLI11::CLI11)

# casadyn/version.hpp (casadyn::version and its parts), from project(VERSION).
configure_file(include/casadyn/version.hpp.in
  ${PROJECT_BINARY_DIR}/include/casadyn/version.hpp @ONLY)

# Layers 1-5: the URDF reader, spatial algebra, model, algorithms and catalogue on double. No CasADi.
# Source lists are explicit (no file(GLOB)): a new file is added to its target's list. The
# core's is in cmake/CasadynSources.cmake, shared with the fuzz build (fuzz/CMakeLists.txt).
include(cmake/CasadynSources.cmake)
add_library(casadyn_core ${CASADYN_CORE_SOURCES})
add_library(casadyn::core ALIAS casadyn_core)
set_target_properties(casadyn_core PROPERTIES EXPORT_NAME core POSITION_INDEPENDENT_CODE ON)
target_compile_features(casadyn_core PUBLIC cxx_std_17)
target_include_directories(casadyn_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(casadyn_core PRIVATE tinyxml2::tinyxml2)
casadyn_strict_warnings(casadyn_core)

# The MJCF reader's mesh libraries: tinyobjloader (OBJ files) is header-only, compiled in
# src/mjcf/mesh_file.cpp; qhull is compiled into casadyn_core itself (cmake/CasadynQhull.cmake).
include(cmake/CasadynQhull.cmake)
casadyn_add_qhull(casadyn_core)

# Layers 6-7: the symbolic functions and code generation, on CasADi.
add_library(casadyn
  src/codegen/cache.cpp
  src/codegen/compile_policy.cpp
  src/codegen/estimate.cpp
  src/codegen/generate.cpp
  src/codegen/manifest.cpp
  src/codegen/process.cpp
  src/codegen/sha256.cpp
  src/symbolic/dynamics.cpp
  src/symbolic/code_size.cpp
  src/symbolic/derivative_symbols.cpp
  src/symbolic/instantiate_sx.cpp
  src/symbolic/version.cpp)
add_library(casadyn::casadyn ALIAS casadyn)
set_target_properties(casadyn PROPERTIES EXPORT_NAME casadyn POSITION_INDEPENDENT_CODE ON)
target_link_libraries(casadyn PUBLIC casadyn_core casadi::casadi)
# nlohmann_json (header-only): the manifest in codegen/manifest.hpp.
target_link_libraries(casadyn PUBLIC $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
casadyn_strict_warnings(casadyn)

# Layer 8: the command-line tool.
if(CASADYN_BUILD_CLI)
add_executable(casadyn_cli
  cli/eval.cpp
  cli/generate.cpp
  cli/info.cpp
  cli/main.cpp)
set_target_properties(casadyn_cli PROPERTIES OUTPUT_NAME casadyn
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  INSTALL_RPATH "${CASADI_LIBRARY_DIR}" BUILD_RPATH "${CASADI_LIBRARY_DIR}")
target_link_libraries(casadyn_cli PRIVATE casadyn nlohmann_json::nlohmann_json CLI11::CLI11)
casadyn_strict_warnings(casadyn_cli)
endif()

# Layer 9: the Python extension.
if(CASADYN_PYTHON)
  add_subdirectory(python)
endif()

if(CASADYN_INSTALL)
install(TARGETS casadyn_core casadyn EXPORT casadynTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
if(CASADYN_BUILD_CLI)
  install(TARGETS casadyn_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY include/casadyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN "*.in" EXCLUDE)
install(FILES ${PROJECT_BINARY_DIR}/include/casadyn/version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/casadyn)
install(EXPORT casadynTargets NAMESPACE casadyn:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/casadyn)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/casadynConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/casadynConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/casadyn)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/casadynConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/casadynConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/casadynConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/casadyn)
endif()

if(CASADYN_BUILD_TESTS)
  # The generated mixed-axis chains and trees of the tests and benchmarks (not kept in git).
  execute_process(COMMAND "${Python3_EXECUTABLE}" "${PROJECT_SOURCE_DIR}/tools/generate_chains.py"
    --out "${PROJECT_BINARY_DIR}/models/chains" --trees COMMAND_ERROR_IS_FATAL ANY)
  enable_testing()
  add_subdirectory(tests)
endif()

if(CASADYN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

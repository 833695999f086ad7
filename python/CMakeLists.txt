# Layer 9: the Python extension casadyn._casadyn (nanobind), built where CASADYN_PYTHON is on
# (pyproject.toml turns it on for scikit-build-core). It links casadyn statically and finds
# libcasadi at run time beside it in site-packages, through $ORIGIN/../casadi: no copy of
# libcasadi goes into the wheel. The pure-Python files (python/casadyn/) are copied into the
# wheel by scikit-build-core (wheel.packages); this installs only the extension and
# _build_info.py (component "python").
find_package(Python 3.8 COMPONENTS Interpreter Development.Module REQUIRED)
execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
  OUTPUT_VARIABLE _nanobind_dir OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
find_package(nanobind CONFIG REQUIRED PATHS "${_nanobind_dir}" NO_DEFAULT_PATH)

nanobind_add_module(_casadyn NB_STATIC
  ${CMAKE_CURRENT_SOURCE_DIR}/src/batch.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/module.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/robot.cpp)
target_link_libraries(_casadyn PRIVATE casadyn)
# The static libraries' symbols (casadyn, tinyxml2) stay inside the extension: another copy of
# tinyxml2 in the process (Pinocchio's) must not bind to ours, nor ours to it.
target_link_options(_casadyn PRIVATE "LINKER:--exclude-libs,ALL")
set_target_properties(_casadyn PROPERTIES
  INSTALL_RPATH "$ORIGIN/../casadi" BUILD_RPATH "${CASADI_LIBRARY_DIR}")
casadyn_strict_warnings(_casadyn)

# The versions the extension was built with; `import casadyn` checks casadi's before loading it.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/_build_info.py.in
  ${CMAKE_CURRENT_BINARY_DIR}/_build_info.py @ONLY)
install(TARGETS _casadyn LIBRARY DESTINATION casadyn COMPONENT python)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/_build_info.py DESTINATION casadyn COMPONENT python)

# CasADi's C++ library comes from the PyPI wheel in the project's Python environment:
# ask that Python where the wheel lives and load the CMake package config it ships.
if(NOT Python3_EXECUTABLE)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/.venv/bin/python")
    set(Python3_EXECUTABLE "${CMAKE_CURRENT_SOURCE_DIR}/.venv/bin/python")
  else()
    find_program(Python3_EXECUTABLE python3 REQUIRED)
  endif()
endif()
execute_process(
  COMMAND "${Python3_EXECUTABLE}" -c "import casadi, os; print(os.path.dirname(casadi.__file__))"
  OUTPUT_VARIABLE CASADI_PYTHON_DIR OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _casadi_rc)
if(NOT _casadi_rc EQUAL 0)
  message(FATAL_ERROR "casadyn: CasADi not found in ${Python3_EXECUTABLE}; run ./setup.sh")
endif()
find_package(casadi CONFIG REQUIRED PATHS "${CASADI_PYTHON_DIR}/cmake" NO_DEFAULT_PATH)
set(CASADI_LIBRARY_DIR "${CASADI_PYTHON_DIR}")
message(STATUS "casadyn: CasADi ${casadi_VERSION} from ${CASADI_PYTHON_DIR}")

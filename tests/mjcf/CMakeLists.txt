# Layer 1: the MJCF reader (casadyn_core only). casadyn_mjcf_dump prints its compiled
# description as JSON; test_mjcf_reader.py compares that with MuJoCo's own compiler (the mujoco
# package) on gymnasium's models and on tests/models/mjcf/, and checks the errors and warnings
# the reader gives on bad input.
add_executable(casadyn_mjcf_dump mjcf_dump.cpp)
target_link_libraries(casadyn_mjcf_dump PRIVATE casadyn_core nlohmann_json::nlohmann_json)
set_target_properties(casadyn_mjcf_dump PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
casadyn_strict_warnings(casadyn_mjcf_dump)
add_test(NAME mjcf_reader
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -c ${PROJECT_SOURCE_DIR}/tests/pytest.ini
    ${CMAKE_CURRENT_SOURCE_DIR}/test_mjcf_reader.py)
set_tests_properties(mjcf_reader PROPERTIES TIMEOUT 300
  ENVIRONMENT "CASADYN_MJCF_DUMP=$<TARGET_FILE:casadyn_mjcf_dump>")

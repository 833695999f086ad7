# Included by bench/CMakeLists.txt. A smoke run, not a benchmark: casadyn-bench on the
# pan-tilt with a few samples and every library, asserting that it runs and writes its JSON
# (no timing is checked).
add_test(NAME bench_smoke
  COMMAND $<TARGET_FILE:casadyn_bench> ${PROJECT_SOURCE_DIR}/models/paper/pantilt.urdf
    --samples 5 --repeats 2 --max-seconds 0.5 --no-derivatives
    --cache ${CMAKE_CURRENT_BINARY_DIR}/smoke-cache --json ${CMAKE_CURRENT_BINARY_DIR}/smoke.json)
set_tests_properties(bench_smoke PROPERTIES TIMEOUT 300
  PASS_REGULAR_EXPRESSION "casadyn-compiled")

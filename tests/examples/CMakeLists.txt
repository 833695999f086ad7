# The examples of examples/ (docs/examples.md) on short horizons, with the project's Python and
# the installed casadyn package; each must solve and save its plot.
foreach(example IN ITEMS cartpole_swingup quadruped_stand)
  add_test(NAME example_${example}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/${example}.py --quick
            --plot ${CMAKE_CURRENT_BINARY_DIR}/${example}.png)
  set_tests_properties(example_${example} PROPERTIES TIMEOUT 300
    PASS_REGULAR_EXPRESSION "Solve_Succeeded.*plot: ")
endforeach()
# The UR5 example on casadyn and on urdf2casadi's functions: each solves and saves its plot, and
# both reach the same optimum (pytest).
casadyn_add_pytest(example_ur5_min_torque
  ${CMAKE_CURRENT_SOURCE_DIR}/test_ur5_backends.py TIMEOUT 240)
# The identification example on a short trajectory (--quick): it asserts its claims (the
# noise-free base parameters to 1e-8, the consistent NLP solved, its pseudo-inertias positive
# definite); pi and K from the CLI's manifest, the torques from Pinocchio's RNEA (independent).
add_test(NAME example_identify_ur5
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/identify_ur5.py --quick
          --simulator pinocchio --casadyn $<TARGET_FILE:casadyn_cli>
          --plot ${CMAKE_CURRENT_BINARY_DIR}/identify_ur5.png)
set_tests_properties(example_identify_ur5 PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION "Solve_Succeeded.*plot: " FAIL_REGULAR_EXPRESSION "Traceback|error:")
# The Dask dataset example, small: on a LocalCluster of two worker processes, and on a
# scheduler and two workers started as docs/examples.md says (pytest); it checks its samples
# against the single-process paths itself.
casadyn_add_pytest(example_dataset_dask
  ${CMAKE_CURRENT_SOURCE_DIR}/test_dataset_dask.py TIMEOUT 120)

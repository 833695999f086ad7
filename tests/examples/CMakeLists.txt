# The examples of examples/ (docs/examples.md) on short horizons, with the project's Python and
# the installed casadyn package; each must solve and save its plot.
foreach(example IN ITEMS ur5_min_torque cartpole_swingup quadruped_stand)
  add_test(NAME example_${example}
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/${example}.py --quick
            --plot ${CMAKE_CURRENT_BINARY_DIR}/${example}.png)
  set_tests_properties(example_${example} PROPERTIES TIMEOUT 120
    PASS_REGULAR_EXPRESSION "Solve_Succeeded.*plot: ")
endforeach()
# The same UR5 problem on urdf2casadi's own functions (the comparison of docs/examples.md).
add_test(NAME example_ur5_min_torque_urdf2casadi
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/ur5_min_torque.py --quick
          --backend urdf2casadi --plot ${CMAKE_CURRENT_BINARY_DIR}/ur5_min_torque_urdf2casadi.png)
set_tests_properties(example_ur5_min_torque_urdf2casadi PROPERTIES TIMEOUT 120
  PASS_REGULAR_EXPRESSION "Solve_Succeeded.*plot: ")

# Included by bench/CMakeLists.txt. A smoke run, not a benchmark: casadyn-bench on the
# pan-tilt with a few samples and every library built here, through bench/runners/bench_smoke.py,
# which checks its exit status and the JSON it writes (--json): a result for each function
# asked (the casadyn libraries: all of them; every peer: those all peers offer), finite
# positive times, nothing skipped. No timing is compared.
set(_smoke_libraries casadyn-compiled casadyn-numeric casadyn-casadi-vm pybullet
  casadyn-compiled-python urdf2casadi-compiled)
if(TARGET casadyn_bench_pinocchio)
  list(APPEND _smoke_libraries pinocchio)
endif()
if(TARGET casadyn_bench_kdl)
  list(APPEND _smoke_libraries kdl)
endif()
string(REPLACE ";" "," _smoke_libraries "${_smoke_libraries}")
add_test(NAME bench_smoke
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/runners/bench_smoke.py
    --bench $<TARGET_FILE:casadyn_bench> --urdf ${PROJECT_SOURCE_DIR}/models/paper/pantilt.urdf
    --robot pan_tilt --out ${CMAKE_CURRENT_BINARY_DIR}/smoke --samples 5 --repeats 2
    --functions inverse_dynamics,forward_dynamics,forward_dynamics_crba,mass_matrix,gravity,coriolis,coriolis_matrix,kinetic_energy,potential_energy,center_of_mass
    --libraries ${_smoke_libraries})
set_tests_properties(bench_smoke PROPERTIES TIMEOUT 300)

# adam's worker (bench/workers/bench_adam.py in .venv-adam) on a floating Solo12, which adam builds:
# every function adam offers is checked against Pinocchio, compiled and timed.
set(_solo ${CASADYN_ROBOT_DATA}/solo_description/robots/solo12.urdf)
add_test(NAME bench_smoke_adam
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/runners/bench_smoke.py
    --bench $<TARGET_FILE:casadyn_bench> --urdf ${_solo} --floating
    --robot solo --out ${CMAKE_CURRENT_BINARY_DIR}/smoke-adam --samples 5 --repeats 2
    --functions mass_matrix,coriolis,gravity,forward_dynamics,center_of_mass
    --peer-functions mass_matrix,coriolis,gravity,forward_dynamics,center_of_mass
    --libraries casadyn-compiled,adam-compiled)
set_tests_properties(bench_smoke_adam PROPERTIES TIMEOUT 300)

# Pinocchio's own algorithms on casadi::SX (casadyn-bench-pinocchio-casadi and
# bench/workers/bench_pinocchio_casadi.py) on the pan-tilt with a free flyer: each function it has
# (CASADYN_BENCH_PINOCCHIO_CASADI=ON: all five; SMOKE, what setup.sh configures: inverse_dynamics)
# is checked against Pinocchio's numeric values (a difference is a skip, which fails the test),
# compiled with casadyn's flags and timed.
set(_peer_functions
  inverse_dynamics,forward_dynamics,mass_matrix,inverse_dynamics_derivatives,forward_dynamics_derivatives)
if(TARGET casadyn_bench_pinocchio_casadi)
  set(_pinocchio_casadi_functions inverse_dynamics)
  if(_pc_mode STREQUAL "ON")
    set(_pinocchio_casadi_functions ${_peer_functions})
  endif()
  add_test(NAME bench_smoke_pinocchio_casadi
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/runners/bench_smoke.py
      --bench $<TARGET_FILE:casadyn_bench> --urdf ${PROJECT_SOURCE_DIR}/models/paper/pantilt.urdf
      --floating --robot pan_tilt --out ${CMAKE_CURRENT_BINARY_DIR}/smoke-pinocchio-casadi
      --samples 5 --repeats 2 --functions ${_pinocchio_casadi_functions}
      --peer-functions ${_pinocchio_casadi_functions} --libraries pinocchio-casadi)
  set_tests_properties(bench_smoke_pinocchio_casadi PROPERTIES TIMEOUT 300)
endif()

# Pinocchio's CppADCodeGen code (casadyn-bench-pinocchio-cppadcg), with casadyn's flags and with
# -Ofast, on the pan-tilt with a free flyer: generated, compiled, checked against Pinocchio's
# numeric values (a difference is a skip, which fails the test) and timed. Registered only where
# the worker is built (CASADYN_BENCH_PINOCCHIO_CPPADCG=SMOKE: inverse_dynamics; ON: all five;
# the default OFF builds none, bench/CMakeLists.txt).
if(TARGET casadyn_bench_pinocchio_cppadcg)
  set(_cppadcg_functions inverse_dynamics)
  if(_cg_mode STREQUAL "ON")
    set(_cppadcg_functions ${_peer_functions})
  endif()
  add_test(NAME bench_smoke_pinocchio_cppadcg
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/bench/runners/bench_smoke.py
      --bench $<TARGET_FILE:casadyn_bench> --urdf ${PROJECT_SOURCE_DIR}/models/paper/pantilt.urdf
      --floating --robot pan_tilt --out ${CMAKE_CURRENT_BINARY_DIR}/smoke-pinocchio-cppadcg
      --samples 5 --repeats 2 --functions ${_cppadcg_functions}
      --peer-functions ${_cppadcg_functions}
      --libraries pinocchio-cppadcg,pinocchio-cppadcg-ofast)
  set_tests_properties(bench_smoke_pinocchio_cppadcg PROPERTIES TIMEOUT 300)
endif()

# casadyn-bench-mujoco through bench/mujoco/bench_mujoco.py on gymnasium's inverted pendulum, a
# few samples, no callgrind and no --march build: casadyn generate, the check of ID, M and FD
# against MuJoCo at every sample (a difference fails the test), and a time for each. About 2 s.
set(_inverted_pendulum ${CASADYN_SITE_PACKAGES}/gymnasium/envs/mujoco/assets/inverted_pendulum.xml)
if(TARGET casadyn_bench_mujoco AND TARGET casadyn_cli AND EXISTS ${_inverted_pendulum})
  add_test(NAME bench_smoke_mujoco
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/mujoco/bench_mujoco.py
      --casadyn $<TARGET_FILE:casadyn_cli> --bench $<TARGET_FILE:casadyn_bench_mujoco>
      --models ${_inverted_pendulum} --samples 5 --repeats 2 --no-callgrind --march=
      --work ${CMAKE_CURRENT_BINARY_DIR}/smoke-mujoco
      --out ${CMAKE_CURRENT_BINARY_DIR}/smoke-mujoco/mujoco.json)
  set_tests_properties(bench_smoke_mujoco PROPERTIES TIMEOUT 20)
endif()

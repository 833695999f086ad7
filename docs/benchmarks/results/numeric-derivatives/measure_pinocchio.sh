#!/bin/bash
# usage: measure_pinocchio.sh [casadyn-bench-pinocchio]: the same count for Pinocchio 4.1.0 (computeRNEADerivatives, computeABADerivatives)
B=${1:-build/casadyn-bench-pinocchio}; R=${ROBOTS:-.venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots}
ir() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 | grep Collected | awk '{print $4}'; }
for spec in "ur5 ur_description/urdf/ur5_robot.urdf" "panda panda_description/urdf/panda.urdf" "anymal anymal_b_simple_description/robots/anymal.urdf --floating" "talos talos_data/robots/talos_reduced.urdf --floating"; do
  set -- $spec; name=$1; urdf=$R/$2; shift 2
  for f in inverse_dynamics_derivatives forward_dynamics_derivatives; do
    a=$(ir $B $urdf "$@" --functions $f --samples 20 --repeats 1 --max-seconds 1e9)
    b=$(ir $B $urdf "$@" --functions $f --samples 20 --repeats 6 --max-seconds 1e9)
    echo "$name $f $(( (b-a)/100 ))"
  done
done

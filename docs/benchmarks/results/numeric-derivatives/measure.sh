#!/bin/bash
# usage: measure.sh BENCH_BINARY (casadyn-bench, or a copy of an older one): callgrind instructions per call of
# casadyn-numeric ∇ID and ∇FD on four robots, as bench/runners/bench_callgrind.py --numeric (20 samples, 1 and 6 passes)
B=$1; R=${ROBOTS:-.venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots}
ir() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 | grep Collected | awk '{print $4}'; }
for spec in "ur5 ur_description/urdf/ur5_robot.urdf" "panda panda_description/urdf/panda.urdf" "anymal anymal_b_simple_description/robots/anymal.urdf --floating" "talos talos_data/robots/talos_reduced.urdf --floating"; do
  set -- $spec; name=$1; urdf=$R/$2; shift 2
  for f in inverse_dynamics_derivatives forward_dynamics_derivatives; do
    a=$(ir $B $urdf "$@" --quiet --only $f --libraries casadyn-numeric --samples 20 --repeats 1 --max-seconds 1e9)
    b=$(ir $B $urdf "$@" --quiet --only $f --libraries casadyn-numeric --samples 20 --repeats 6 --max-seconds 1e9)
    echo "$name $f $(( (b-a)/100 ))"
  done
done

#!/bin/bash
# Callgrind instructions per call of casadyn's compiled inverse_dynamics_derivatives and
# forward_dynamics_derivatives beside Pinocchio 4.1.0's numeric computeRNEADerivatives /
# computeABADerivatives, on the four robots of issue 9 (after the SX inertia-variation change).
set -euo pipefail
cd "$(dirname "$0")/../../../.."
R=.venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots
F=inverse_dynamics_derivatives,forward_dynamics_derivatives
for spec in "ur5 ur_description/urdf/ur5_robot.urdf" "panda panda_description/urdf/panda.urdf" \
            "anymal anymal_b_simple_description/robots/anymal.urdf --floating" \
            "talos talos_data/robots/talos_reduced.urdf --floating"; do
  set -- $spec; tag=$1; urdf=$R/$2; shift 2
  .venv/bin/python bench/runners/bench_callgrind.py "$urdf" "$@" --functions $F --generated $F \
    --per-instruction --markdown --json docs/benchmarks/results/inertia-variation-sx/$tag.json \
    > docs/benchmarks/results/inertia-variation-sx/$tag.txt 2>&1
done

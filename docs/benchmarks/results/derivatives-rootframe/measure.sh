#!/bin/bash
# Callgrind instructions per call of casadyn's inverse_dynamics_derivatives and
# forward_dynamics_derivatives, compiled and numeric (the templated derivatives on double),
# beside Pinocchio 4.1.0's numeric computeRNEADerivatives / computeABADerivatives, on issue 9's
# four robots and Solo12 (harness of results/inertia-variation-sx/measure.sh).
# usage: measure.sh OUTDIR [TAG...]   (run from any checkout: its build/ is measured; TAG: ur5,
# panda, anymal, talos, solo12, default all)
set -euo pipefail
cd "$(dirname "$0")/../../../.."
O=$1; shift; mkdir -p "$O"; only=" $* "
R=.venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots
F=inverse_dynamics_derivatives,forward_dynamics_derivatives
for spec in "ur5 ur_description/urdf/ur5_robot.urdf" "panda panda_description/urdf/panda.urdf" \
            "anymal anymal_b_simple_description/robots/anymal.urdf --floating" \
            "talos talos_data/robots/talos_reduced.urdf --floating" \
            "solo12 solo_description/robots/solo12.urdf --floating"; do
  set -- $spec; tag=$1; urdf=$R/$2; shift 2
  [ "$only" = "  " ] || [[ "$only" == *" $tag "* ]] || continue
  .venv/bin/python bench/runners/bench_callgrind.py "$urdf" "$@" --functions $F --generated $F \
    --per-instruction --markdown --json $O/$tag.json > $O/$tag.txt 2>&1
  .venv/bin/python bench/runners/bench_callgrind.py "$urdf" "$@" --functions $F --numeric \
    --json $O/$tag-numeric.json > $O/$tag-numeric.txt 2>&1
done

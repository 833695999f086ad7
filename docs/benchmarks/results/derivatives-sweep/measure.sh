#!/bin/bash
# Callgrind instructions per call of casadyn's compiled inverse_dynamics (ID),
# inverse_dynamics_derivatives (∇ID) and forward_dynamics_derivatives (∇FD) beside Pinocchio
# 4.1.0's numeric rnea / computeRNEADerivatives / computeABADerivatives, with each function's
# n_nodes from the bench cache's manifest: Solo12 (floating) and the sweep chains of issue 9
# (build/models/chains, made by CMake's configure from tools/generate_chains.py).
# Same harness as results/inertia-variation-sx/measure.sh (20 samples, 1 and 6 passes).
# usage: measure.sh [TAG...]   (default: all; TAG = solo12 or chain_<N>dof)
set -euo pipefail
cd "$(dirname "$0")/../../../.."
R=.venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots
D=${OUT:-docs/benchmarks/results/derivatives-sweep}  # OUT=DIR: write there instead
F=inverse_dynamics,inverse_dynamics_derivatives,forward_dynamics_derivatives
tags=("$@")
[ ${#tags[@]} -eq 0 ] && tags=(solo12 chain_6dof chain_12dof chain_24dof chain_36dof chain_48dof chain_60dof)
for tag in "${tags[@]}"; do
  if [ "$tag" = solo12 ]; then set -- $R/solo_description/robots/solo12.urdf --floating
  else set -- build/models/chains/$tag.urdf; fi
  { echo "start $(date -Is) load $(cat /proc/loadavg)"
    .venv/bin/python bench/runners/bench_callgrind.py "$@" --functions $F --generated $F \
      --per-instruction --markdown --json $D/$tag.json
    echo "end $(date -Is) load $(cat /proc/loadavg)"; } > $D/$tag.txt 2>&1
done

#!/bin/bash
# usage: run_cg.sh PHASE TAG URDF [--floating]   (PHASE: before | after; run from the repo root)
# Generates ∇ID and ∇FD into the bench cache under /usr/bin/time (CPU time of generate and the
# compiler, peak memory), copies the manifest (summarised into sizes.json: n_nodes, n_instructions, estimate, cflags, method), then counts instructions per call with
# bench/runners/bench_callgrind.py against Pinocchio's computeRNEADerivatives / computeABADerivatives.
set -u
PHASE=$1; TAG=$2; URDF=$(readlink -f $3); FL=${4:-}
FUNCS=inverse_dynamics_derivatives,forward_dynamics_derivatives
OUT=docs/benchmarks/results/derivatives-kernel/$PHASE
mkdir -p $OUT
STEM=$(basename $URDF .urdf); [ -n "$FL" ] && STEM=$STEM-floating
rm -rf build/bench-cache/$STEM
{
  echo "== $PHASE $TAG $URDF $FL commit $(git rev-parse --short HEAD)"
  echo "loadavg_before: $(cat /proc/loadavg)"
  /usr/bin/time -v build/casadyn-bench $URDF $FL --quiet --samples 1 --repeats 1 \
    --libraries casadyn-compiled --functions $FUNCS 2>&1 | grep -E "Elapsed|User time|System time|Maximum resident"
  cp build/bench-cache/$STEM/manifest.json $OUT/$TAG.manifest.json
  timeout 1800 .venv/bin/python bench/runners/bench_callgrind.py $URDF $FL --functions $FUNCS --generated $FUNCS
  echo "callgrind_rc: $?"
  echo "loadavg_after: $(cat /proc/loadavg)"
} > $OUT/$TAG.txt 2>&1

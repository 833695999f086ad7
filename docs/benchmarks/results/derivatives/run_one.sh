#!/bin/bash
# usage: run_one.sh TAG URDF [--floating] [FUNCTIONS]
set -u
cd /work/main
TAG=$1; URDF=$(readlink -f $2); FL=${3:-}; FUNCS=${4:-inverse_dynamics_derivatives,forward_dynamics_derivatives}
OUT=docs/benchmarks/results/derivatives
mkdir -p $OUT /tmp/dv/log
LOG=/tmp/dv/log/$TAG.log
{
echo "== $TAG $URDF $FL $FUNCS"
echo "loadavg_before_bench: $(cat /proc/loadavg)"
echo "start: $(date -Is)"
S=$(date +%s)
timeout 600 build/casadyn-bench $URDF $FL --functions $FUNCS --libraries casadyn-compiled,pinocchio --json $OUT/$TAG.json
echo "bench_rc: $?"
E=$(date +%s)
echo "bench_wall_s: $((E-S))"
echo "loadavg_after_bench: $(cat /proc/loadavg)"
} > $LOG 2>&1
STEM=$(basename $URDF .urdf); [ -n "$FL" ] && STEM=$STEM-floating
cp build/bench-cache/$STEM/manifest.json /tmp/dv/log/$TAG.manifest.json 2>/dev/null
{
echo "loadavg_before_callgrind: $(cat /proc/loadavg)"
S=$(date +%s)
timeout 1800 .venv/bin/python bench/runners/bench_callgrind.py $URDF $FL --functions $FUNCS --generated $FUNCS
echo "callgrind_rc: $?"
E=$(date +%s)
echo "callgrind_wall_s: $((E-S))"
echo "loadavg_after_callgrind: $(cat /proc/loadavg)"
} > /tmp/dv/log/$TAG.callgrind.txt 2>&1

#!/bin/bash
# cg.sh FILE.c SYMBOL FLAGS...: callgrind instructions per call of the CasADi-generated function
# SYMBOL of FILE.c compiled with ${CC:-gcc} -c -fPIC FLAGS, called by harness.c (fixed inputs,
# every output given), 30 calls minus 10 calls over 20.
here=$(cd "$(dirname "$0")" && pwd)
c=$1; sym=$2; shift 2
b=$(mktemp -d)/bin
${CC:-gcc} -c -fPIC "$@" -o $b.o "$c" || exit 1
gcc -O1 -DFN=$sym -DFN_work=${sym}_work -DFN_n_in=${sym}_n_in -DFN_n_out=${sym}_n_out \
  -o $b "$here/harness.c" $b.o -lm || exit 1
run() { valgrind --tool=callgrind --callgrind-out-file=/dev/null $b $1 2>&1 |
  sed -n 's/.*Collected : \([0-9]*\).*/\1/p'; }
a=$(run 10); z=$(run 30)
echo "$(( (z - a) / 20 )) Ir/call  $c $*"
rm -rf "$(dirname $b)"

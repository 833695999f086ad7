#!/usr/bin/env bash
# Installs the main build into a fresh prefix, then configures, builds and runs the consumer
# project in this folder against it with find_package(casadyn).
#   run.sh BUILD_DIR WORK_DIR [PYTHON [CMAKE]]
set -euo pipefail
build=$1
work=$2
python=${3:-}
cmake=${4:-cmake}
here=$(cd "$(dirname "$0")" && pwd)

rm -rf "$work"
mkdir -p "$work"
"$cmake" --install "$build" --prefix "$work/prefix" >"$work/install.log"
args=(-DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release)
if [ -n "$python" ]; then args+=(-DPython3_EXECUTABLE="$python"); fi
"$cmake" -S "$here" -B "$work/build" "${args[@]}"
"$cmake" --build "$work/build"
"$work/build/consumer_core"
"$work/build/consumer"

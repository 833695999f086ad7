#!/usr/bin/env bash
# Fuzzes with libFuzzer for SECONDS in all, half each: the URDF reader and model builder
# (fuzz/fuzz_urdf.cpp), then the MJCF reader (fuzz/fuzz_mjcf.cpp).
#   scripts/fuzz.sh SECONDS   build into build-fuzz/, run one job per target from its seeds
#                             and its found inputs (fuzz/corpus/, fuzz/corpus_mjcf/)
#   scripts/fuzz.sh --merge   minimise each target's found inputs and what the runs found into
#                             them: the inputs that add coverage beyond the seeds, cut to 4 KB
# The seeds are real and malformed models kept as they are, copied at each run into
# build-fuzz/seeds/ (URDF: models/paper/*.urdf, tests/models/*.urdf and the URDF reader's
# corpus tests/urdf/corpus/{bad,warn}/*.urdf) and build-fuzz/seeds_mjcf/ (tests/models/mjcf/,
# with its included files).
# Exits non-zero on any crash, leak, timeout (10 s per input) or sanitizer report; the input
# that did it is left in build-fuzz/artifacts/. New inputs collect in build-fuzz/corpus/ and
# build-fuzz/corpus_mjcf/.
set -euo pipefail
cd "$(dirname "$0")/.."

usage() { echo "usage: scripts/fuzz.sh SECONDS | --merge" >&2; exit 2; }
[ $# -eq 1 ] || usage
mode=run
if [ "$1" = "--merge" ]; then
  mode=merge
elif ! [[ "$1" =~ ^[0-9]+$ ]]; then
  usage
fi

build=build-fuzz
mkdir -p "$build"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S fuzz -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE= >"$build/build.log" 2>&1 ||
    { tail -n 30 "$build/build.log" >&2; exit 1; }
fi
cmake --build "$build" -j "$(nproc)" >"$build/build.log" 2>&1 || { tail -n 30 "$build/build.log" >&2; exit 1; }

mkdir -p "$build/artifacts"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

# fuzz TARGET FOUND DICT SECONDS SEEDS...: one target, from SEEDS (copied into a folder of their
# own) and the found inputs FOUND (fuzz/...), new inputs into build-fuzz/<basename of FOUND>.
fuzz() {
  local target=$1 found=$2 dict=$3 seconds=$4
  shift 4
  local seeds="$build/seeds"
  [ "$target" = fuzz_urdf ] || seeds="$build/seeds_mjcf"
  local corpus="$build/$(basename "$found")"
  mkdir -p "$corpus" "$found"
  rm -rf "$seeds" && mkdir "$seeds"
  cp "$@" "$seeds/"
  if [ "$(ls "$seeds" | wc -l)" -ne "$#" ]; then
    echo "fuzz: two seeds of $target share a file name: $*" >&2
    exit 1
  fi
  if [ "$mode" = merge ]; then
    # The seeds go into the output first, so only what adds to them is kept.
    rm -rf "$build/merged" && mkdir "$build/merged" && cp "$seeds"/* "$build/merged/"
    "$build/$target" -merge=1 -max_len=4096 "$build/merged" "$found" "$corpus"
    for f in "$seeds"/*; do rm "$build/merged/$(basename "$f")"; done
    rm -f "$found"/* && cp "$build/merged"/* "$found"/ 2>/dev/null || true
    echo "fuzz: $found/ now has $(ls "$found" | wc -l) inputs, $(du -sh "$found" | cut -f1)" >&2
    return 0
  fi
  # -max_len: the seeds go up to ~20 KB; 64 KB leaves room to grow them without slowing runs.
  "$build/$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
    -dict="$dict" -print_final_stats=1 \
    -artifact_prefix="$build/artifacts/" "$corpus" "$seeds" "$found"
}

total=0
[ "$mode" = run ] && total=$1
mjcf_seconds=$((total / 2))
urdf_seconds=$((total - mjcf_seconds))
[ "$mjcf_seconds" -ge 1 ] || mjcf_seconds=1
fuzz fuzz_urdf fuzz/corpus fuzz/urdf.dict "$urdf_seconds" \
  models/paper/*.urdf tests/models/*.urdf tests/urdf/corpus/bad/*.urdf tests/urdf/corpus/warn/*.urdf
fuzz fuzz_mjcf fuzz/corpus_mjcf fuzz/mjcf.dict "$mjcf_seconds" \
  tests/models/mjcf/*.xml tests/models/mjcf/include/*.xml tests/models/mjcf/include/more/*.xml

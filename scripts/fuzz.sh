#!/usr/bin/env bash
# Fuzzes the URDF reader and model builder (fuzz/fuzz_urdf.cpp) with libFuzzer for SECONDS.
#   scripts/fuzz.sh SECONDS   build into build-fuzz/, run one job from the seeds and
#                             fuzz/corpus/ (found inputs)
#   scripts/fuzz.sh --merge   minimise fuzz/corpus/ and what the runs found into fuzz/corpus/:
#                             the inputs that add coverage beyond the seeds, cut to 4 KB each
# The seeds are real and malformed URDFs kept as they are, copied at each run into
# build-fuzz/seeds/ from where they live: models/paper/*.urdf, tests/models/*.urdf and the
# URDF reader's corpus tests/urdf/corpus/{bad,warn}/*.urdf.
# Exits non-zero on any crash, leak, timeout (10 s per input) or sanitizer report; the input
# that did it is left in build-fuzz/artifacts/. New inputs collect in build-fuzz/corpus/.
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

mkdir -p "$build/corpus" "$build/artifacts"
seeds="$build/seeds"
rm -rf "$seeds" && mkdir "$seeds"
sources=(models/paper/*.urdf tests/models/*.urdf tests/urdf/corpus/bad/*.urdf tests/urdf/corpus/warn/*.urdf)
cp "${sources[@]}" "$seeds/"
if [ "$(ls "$seeds" | wc -l)" -ne "${#sources[@]}" ]; then
  echo "fuzz: two seeds share a file name: ${sources[*]}" >&2
  exit 1
fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
if [ "$mode" = merge ]; then
  # The seeds go into the output first, so only what adds to them is kept.
  rm -rf "$build/merged" && mkdir "$build/merged" && cp "$seeds"/* "$build/merged/"
  "$build/fuzz_urdf" -merge=1 -max_len=4096 "$build/merged" fuzz/corpus "$build/corpus"
  for f in "$seeds"/*; do rm "$build/merged/$(basename "$f")"; done
  rm -f fuzz/corpus/* && cp "$build/merged"/* fuzz/corpus/
  echo "fuzz: fuzz/corpus/ now has $(ls fuzz/corpus | wc -l) inputs, $(du -sh fuzz/corpus | cut -f1)" >&2
  exit 0
fi
# -max_len: the seeds go up to ~20 KB; 64 KB leaves room to grow them without slowing runs.
"$build/fuzz_urdf" -max_total_time="$1" -timeout=10 -rss_limit_mb=2048 -max_len=65536 \
  -dict=fuzz/urdf.dict -print_final_stats=1 \
  -artifact_prefix="$build/artifacts/" "$build/corpus" "$seeds" fuzz/corpus

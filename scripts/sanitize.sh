#!/usr/bin/env bash
# The whole test suite under AddressSanitizer and UndefinedBehaviorSanitizer: configures
# build-asan/ with CASADYN_SANITIZE=ON (after ./setup.sh, which installs what it needs),
# builds it and runs its ctest. Any sanitizer report fails the test it happens in.
#   scripts/sanitize.sh [CTEST ARGS...]   e.g. scripts/sanitize.sh -R urdf
# What is left out, and why (README "Reliability"):
# - the peer cross-checks (CASADYN_BUILD_PEER_TESTS=OFF): they link Debian's KDL and the
#   Pinocchio wheel, built without ASan, whose inline Eigen code then disagrees with the
#   instrumented one on how aligned blocks are freed (false heap-buffer-overflow reports);
#   they compare numbers with other libraries and run in build/.
# - the benchmarks (CASADYN_BUILD_BENCH=OFF): not tests.
# - install_consumer: the consumer project links the installed static libraries without
#   -fsanitize, so it cannot link ASan-instrumented ones; packaging is tested in build/.
# - the Python package's tests (tests/python, not registered with CASADYN_SANITIZE): pip builds
#   the extension without sanitizers (setup.sh), so they would re-test the same extension.
# CasADi dlopen()s its plugins and compiled libraries with RTLD_DEEPBIND, which the ASan
# runtime refuses: every test process gets scripts/sanitize/no_deepbind.c preloaded, which
# drops the flag (verify_asan_link_order=0 lets it come before the ASan runtime).
set -euo pipefail
cd "$(dirname "$0")/.."

build=build-asan
mkdir -p "$build"
# -O1 -g1 (line tables: sanitizer stack traces keep their file:line): the library's templated
# algorithms compile about 3x faster than at RelWithDebInfo's -O2 -g (src/algorithms/
# instantiate.cpp: 50 s -> 15 s of GCC CPU); AddressSanitizer's documentation asks for -O1 or
# higher.
cmake -S . -B "$build" -DCASADYN_SANITIZE=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DCASADYN_BUILD_PEER_TESTS=OFF -DCASADYN_BUILD_BENCH=OFF \
  -DPython3_EXECUTABLE="$PWD/.venv/bin/python" >"$build/configure.log" 2>&1 ||
  { tail -n 30 "$build/configure.log" >&2; exit 1; }
echo "sanitize: building $build/ (log: $build/build.log)" >&2
cmake --build "$build" -j "$(nproc)" >"$build/build.log" 2>&1 || { tail -n 40 "$build/build.log" >&2; exit 1; }
cc -shared -fPIC -O2 -o "$build/no_deepbind.so" scripts/sanitize/no_deepbind.c -ldl

# halt_on_error / abort_on_error: the first report ends the process, with a non-zero status.
# UBSan recovers by default; print_stacktrace + halt_on_error make every report fatal.
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:verify_asan_link_order=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
export LD_PRELOAD="$PWD/$build/no_deepbind.so${LD_PRELOAD:+:$LD_PRELOAD}"
# Left out: the install test, and the tests that run only the Python package (.venv's, not
# built with the sanitizers): the derivative symbols' and the optimisation examples'.
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" \
  -E '^(install_consumer|python_derivative_symbols|example_(cartpole_swingup|quadruped_stand|ur5_min_torque))$' "$@"

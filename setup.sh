#!/usr/bin/env bash
# Installs every dependency of casadyn (Debian packages, a project Python environment in .venv/
# with CasADi and the peer libraries from PyPI), then configures and builds into build/.
# Idempotent: a rerun with nothing to do takes seconds. Works as root (CI) or with sudo.
#   CMAKE_BUILD_TYPE  build type of a first configure (default Release)
#   PYTHON            interpreter that creates .venv (default python3)
#   CASADYN_BENCH_PINOCCHIO_CPPADCG  ON: the benchmark's Pinocchio CppADCodeGen worker with all
#                     five functions (bench/CMakeLists.txt; about 15 min of compiler CPU, 4 GB per
#                     compile); SMOKE (the default of a first configure): inverse_dynamics only
#                     (about 2.5 min of compiler CPU), with its ctest; OFF: none; unset on a later
#                     run: build/'s setting stays
#   CASADYN_BENCH_PINOCCHIO_CASADI  the same for the Pinocchio-on-casadi::SX worker: ON, all
#                     five functions (about 8 min of compiler CPU); SMOKE (the default of a first
#                     configure): inverse_dynamics only (1.5 min), with its ctest; OFF: none
set -euo pipefail
cd "$(dirname "$0")"

# libqhull-dev, libtinyobjloader-dev: the MJCF reader's mesh inertia (qhull's static library,
# compiled into casadyn_core by CMakeLists.txt; tinyobjloader header-only), as MuJoCo reads meshes.
DEB_PACKAGES=(build-essential cmake pkg-config python3-venv ca-certificates
  libtinyxml2-dev nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  libeigen3-dev liborocos-kdl-dev libkdl-parser-dev libtinyxml-dev liburdfdom-dev
  libqhull-dev libtinyobjloader-dev
  clang libclang-rt-14-dev clang-format locales)
# cmeel-urdfdom-headers: the headers Pinocchio's C++ API needs (the pin wheel does not bring
# them); its version matches the urdfdom_headers libpinocchio was built against.
# scikit-build-core and nanobind: the build of the Python package (pyproject.toml), below.
# mujoco, gymnasium: the MJCF oracle and the MuJoCo models its tests read (gymnasium/envs/
# mujoco/assets/).
# cmeel-cppadcodegen, cmeel-cppad: the headers of the benchmark's Pinocchio CppADCodeGen
# worker (Pinocchio 4.1's codegen/cppadcg-algo.hpp compiles with these two).
# dask[distributed], zarr, pyarrow: casadyn.dask, its tests and examples/dataset_dask.py.
PY_PACKAGES=(casadi==3.8.2 pin==4.1.0 cmeel-urdfdom-headers==3.0.0 example-robot-data==6.0.0
  pybullet==3.2.7 urdf2casadi==1.0.0 mujoco==4.0.0 gymnasium==1.4.0 numpy matplotlib pytest
  scikit-build-core==1.2.0 nanobind==3.1.0 cmeel-cppadcodegen==2.4.3 cmeel-cppad==20250000.2
  "dask[distributed]==2026.11.0" zarr==3.1.6 pyarrow==26.0.1)

log=build/setup.log
mkdir -p build
: >"$log"
run_logged() {  # runs "$@" with its output in $log; shows the end of it if it fails
  if ! "$@" >>"$log" 2>&1; then
    echo "setup: failed: $*" >&2
    tail -n 30 "$log" >&2
    exit 1
  fi
}

missing=()
for p in "${DEB_PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]} (log: $log)" >&2
  SUDO=()
  if [ "$(id -u)" -ne 0 ]; then SUDO=(sudo); fi
  run_logged "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -q
  run_logged "${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# A decimal-comma locale, for the test that numbers parse the same in every locale.
if ! locale -a 2>/dev/null | grep -qi '^de_DE\.utf-\?8$'; then
  echo "setup: generating the de_DE.UTF-8 locale" >&2
  SUDO=()
  if [ "$(id -u)" -ne 0 ]; then SUDO=(sudo); fi
  run_logged "${SUDO[@]}" localedef -i de_DE -f UTF-8 de_DE.UTF-8
fi

PY=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  echo "setup: creating .venv" >&2
  run_logged "$PY" -m venv .venv
fi
stamp=.venv/.casadyn-packages
want="${PY_PACKAGES[*]}"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  echo "setup: installing Python packages: $want (log: $log)" >&2
  run_logged .venv/bin/python -m pip install --disable-pip-version-check -q --upgrade pip
  run_logged .venv/bin/python -m pip install --disable-pip-version-check -q "${PY_PACKAGES[@]}"
  echo "$want" > "$stamp"
fi

# adam (the benchmark's adam worker, bench/workers/bench_adam.py) in its own environment: its
# urdfdom-py would replace urdf2casadi's urdf_parser_py in .venv. Pinocchio there checks adam's
# values before they are timed.
ADAM_PACKAGES=(adam-robotics[casadi]==0.5.0 casadi==3.8.2 pin==4.1.0 numpy)
if [ ! -x .venv-adam/bin/python ]; then
  echo "setup: creating .venv-adam" >&2
  run_logged "$PY" -m venv .venv-adam
fi
stamp=.venv-adam/.casadyn-packages
want="${ADAM_PACKAGES[*]}"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  echo "setup: installing .venv-adam packages: $want (log: $log)" >&2
  run_logged .venv-adam/bin/python -m pip install --disable-pip-version-check -q "${ADAM_PACKAGES[@]}"
  echo "$want" > "$stamp"
fi

# Configure once; later builds re-run CMake themselves when a CMakeLists or a globbed folder
# changes. A configure that failed (cache but no build system) is redone.
if [ ! -f build/CMakeCache.txt ] || { [ ! -f build/Makefile ] && [ ! -f build/build.ninja ]; }; then
  echo "setup: configuring build/" >&2
  cmake -S . -B build -DCMAKE_BUILD_TYPE="${CMAKE_BUILD_TYPE:-Release}" \
    -DPython3_EXECUTABLE="$PWD/.venv/bin/python" \
    -DCASADYN_BUILD_PEER_TESTS=ON -DCASADYN_BUILD_BENCH=ON \
    -DCASADYN_BENCH_PINOCCHIO_CPPADCG="${CASADYN_BENCH_PINOCCHIO_CPPADCG:-SMOKE}" \
    -DCASADYN_BENCH_PINOCCHIO_CASADI="${CASADYN_BENCH_PINOCCHIO_CASADI:-SMOKE}" >>"$log"
fi
for worker in CASADYN_BENCH_PINOCCHIO_CPPADCG CASADYN_BENCH_PINOCCHIO_CASADI; do
  if [ -n "${!worker:-}" ]; then
    echo "setup: $worker=${!worker}" >&2
    cmake -S . -B build -D"$worker=${!worker}" >>"$log"
  fi
done
echo "setup: building build/" >&2
cmake --build build -j "$(nproc)" >&2

# The Python package casadyn (pyproject.toml), installed into .venv once for the Python tests
# (tests/python/): pip without build isolation, building incrementally in build/python, and
# only where its sources changed since the last install (their hash is the stamp).
py_stamp=.venv/.casadyn-python
py_key=$(find pyproject.toml CMakeLists.txt cmake python src include third_party -type f \
  ! -name '*.pyc' -print0 | sort -z | xargs -0 sha256sum | sha256sum | cut -d' ' -f1)
if [ ! -f "$py_stamp" ] || [ "$(cat "$py_stamp")" != "$py_key" ] ||
  ! .venv/bin/python -c "import casadyn" >/dev/null 2>&1; then
  echo "setup: building and installing the Python package into .venv (log: $log)" >&2
  start=$(date +%s)
  run_logged env CMAKE_BUILD_PARALLEL_LEVEL="$(nproc)" .venv/bin/python -m pip install \
    --disable-pip-version-check --no-build-isolation --no-deps -C build-dir=build/python .
  echo "$py_key" > "$py_stamp"
  echo "setup: Python package installed in $(( $(date +%s) - start )) s" >&2
fi
echo "setup: done; the tool is build/casadyn, the Python package casadyn is in .venv" >&2

#!/usr/bin/env bash
# Talos (example-robot-data talos_reduced.urdf) with a floating base, every function and
# derivative: `casadyn generate` wall time, the peak RSS of its largest process
# (/usr/bin/time -v) and the peak of the summed RSS of its whole process tree (casadyn and the
# compilers it runs at once), sampled every 0.2 s. The budget (issue 3): 3 minutes, 6 GB, 2 cores.
# Usage: bench/runners/bench_generate_talos.sh [OUT_DIR [GENERATE_OPTION...]]   (e.g. --cflags "-O2";
# the results go in docs/generate.md)
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
urdf="${TALOS_URDF:-$("$root/.venv/bin/python" "$root/tests/oracles/robot_data.py" talos_data/robots/talos_reduced.urdf)}"
out="${1:-$(mktemp -d /tmp/casadyn-talos-XXXXXX)}"
shift || true
rm -rf "$out"
log="$(mktemp)"
echo "cores: $(nproc), load before: $(cut -d' ' -f1-3 /proc/loadavg)"
/usr/bin/time -v "$root/build/casadyn" generate "$urdf" --floating --derivatives --out "$out" "$@" \
  >"$out.table" 2>"$log" &
pid=$!
peak=0
tree_rss() {  # summed RSS (kB) of $1 and its descendants
  local total=0 p
  for p in $(pstree -p "$1" 2>/dev/null | grep -o '([0-9]*)' | tr -d '()'); do
    r=$(awk '/VmRSS/{print $2}' /proc/"$p"/status 2>/dev/null || true)
    total=$((total + ${r:-0}))
  done
  echo "$total"
}
while kill -0 "$pid" 2>/dev/null; do
  t=$(tree_rss "$pid"); if ((t > peak)); then peak=$t; fi
  sleep 0.2
done
wait "$pid" && status=0 || status=$?
grep '^casadyn:' "$log" || true
grep -E 'Elapsed|Maximum resident|User time|System time|Percent of CPU' "$log"
echo "peak summed RSS of the process tree: $((peak / 1024)) MB"
echo "load after: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "functions: $(($(wc -l <"$out.table") - 2)), sizes in $out.table; status $status"
exit "$status"

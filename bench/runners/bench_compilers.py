#!/usr/bin/env python3
"""C compilers and optimisation levels on casadyn's generated functions, one function at a time:
the compile's CPU time and peak memory (/usr/bin/time) and the compiled function's time per
call (the fastest of several batches in 3 processes; a small C harness calls it on random inputs).

  casadyn generate URDF --out DIR [--floating] --derivatives --no-compile
  bench/runners/bench_compilers.py DIR --functions inverse_dynamics,mass_matrix \\
      --configs clang:-O1,clang:-O2,clang:-O3,cc:-O1 [--json FILE]

Each function's C is the translation unit `casadyn generate` compiles it in (CasADi's
CodeGenerator on the .casadi file, `with_header` false). The config `manifest` compiles each
function with the compiler command and flags DIR/manifest.json records for it (the generate run's
own policy): `--configs manifest` compares two generate runs, before and after a change. CPU-heavy: run it alone, outside the
tests. Results: docs/benchmarks/compilers.md."""
import argparse
import json
import pathlib
import re
import subprocess
import sys
import tempfile

import casadi as ca

HARNESS = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#define CAT(a, b) a##b
#define API(f, suffix) CAT(f, suffix)
typedef long long int casadi_int;
int FN(const double** arg, double** res, casadi_int* iw, double* w, int mem);
int API(FN, _work)(casadi_int*, casadi_int*, casadi_int*, casadi_int*);
const casadi_int* API(FN, _sparsity_in)(casadi_int);
const casadi_int* API(FN, _sparsity_out)(casadi_int);
casadi_int API(FN, _n_in)(void);
casadi_int API(FN, _n_out)(void);
static casadi_int nnz(const casadi_int* sp) { return sp[2] == 1 ? sp[0] * sp[1] : sp[2 + sp[1]]; }
static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}
int main(int argc, char** argv) {
  const int batches = argc > 1 ? atoi(argv[1]) : 20;
  casadi_int sz_arg, sz_res, sz_iw, sz_w;
  API(FN, _work)(&sz_arg, &sz_res, &sz_iw, &sz_w);
  const double** arg = calloc(sz_arg + 1, sizeof(double*));
  double** res = calloc(sz_res + 1, sizeof(double*));
  casadi_int* iw = calloc(sz_iw + 1, sizeof(casadi_int));
  double* w = calloc(sz_w + 1, sizeof(double));
  srand(3);
  for (casadi_int i = 0; i < API(FN, _n_in)(); ++i) {
    casadi_int n = nnz(API(FN, _sparsity_in)(i));
    double* x = malloc((n + 1) * sizeof(double));
    for (casadi_int k = 0; k < n; ++k) x[k] = 2.0 * rand() / RAND_MAX - 1.0;
    arg[i] = x;
  }
  for (casadi_int o = 0; o < API(FN, _n_out)(); ++o)
    res[o] = malloc((nnz(API(FN, _sparsity_out)(o)) + 1) * sizeof(double));
  FN(arg, res, iw, w, 0);
  if (argc > 2) { /* "count K": K more calls, no timing (callgrind counts them) */
    for (int c = 0; c < atoi(argv[2]); ++c) FN(arg, res, iw, w, 0);
    return 0;
  }
  int calls = 1;  /* a batch: about 20 ms */
  for (double t0 = now(); now() - t0 < 0.02; calls *= 2)
    for (int c = 0; c < calls; ++c) FN(arg, res, iw, w, 0);
  double best = 1e30;
  for (int b = 0; b < batches; ++b) {
    const double t0 = now();
    for (int c = 0; c < calls; ++c) FN(arg, res, iw, w, 0);
    const double t = (now() - t0) / calls;
    if (t < best) best = t;
  }
  printf("%.6g\n", best * 1e6);
  return 0;
}
"""


def timed(command: list[str], timeout: float | None = None) -> dict | None:
    """Runs command under /usr/bin/time: CPU seconds (user + sys), wall seconds, peak RSS MB;
    None where it ran past `timeout` wall seconds."""
    limit = ["timeout", str(timeout)] if timeout else []
    out = subprocess.run([*limit, "/usr/bin/time", "-f", "%U %S %e %M", *command],
                         capture_output=True, text=True)
    if timeout and out.returncode == 124:
        return None
    if out.returncode != 0:
        sys.exit(f"failed: {' '.join(command)}\n{out.stderr}")
    user, system, wall, rss = out.stderr.strip().splitlines()[-1].split()
    return {"cpu_s": float(user) + float(system), "wall_s": float(wall),
            "rss_mb": int(rss) / 1024}


def instructions_per_call(exe: pathlib.Path, symbol: str) -> int:
    """Instructions executed in FN per call: callgrind over 1 + 1 and 1 + 11 calls."""
    counts = []
    for k in (1, 11):
        out = subprocess.run(["valgrind", "--tool=callgrind", f"--toggle-collect={symbol}",
                              "--callgrind-out-file=/dev/null", str(exe), "1", str(k)],
                             capture_output=True, text=True)
        counts.append(int(re.search(r"Collected : (\d+)", out.stderr).group(1)))
    return (counts[1] - counts[0]) // 10


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("dir", type=pathlib.Path, help="casadyn generate's output (.casadi files)")
    p.add_argument("--functions", required=True, help="comma-separated symbols")
    p.add_argument("--configs", default="clang:-O1,clang:-O2,clang:-O3,cc:-O1",
                   help="comma-separated COMPILER:FLAGS, or manifest (DIR/manifest.json's)")
    p.add_argument("--batches", type=int, default=20)
    p.add_argument("--json", type=pathlib.Path)
    p.add_argument("--callgrind", action="store_true",
                   help="also the instructions per call (valgrind's callgrind; load-independent)")
    args = p.parse_args()
    results = []
    recorded = {}
    if "manifest" in args.configs.split(","):
        manifest = json.loads((args.dir / "manifest.json").read_text())
        recorded = {f["symbol"]: (manifest["compiler_command"] if "compiler_command" in manifest
                                  else "cc", f["cflags"]) for f in manifest["functions"]}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        (tmp / "harness.c").write_text(HARNESS)
        for symbol in args.functions.split(","):
            f = ca.Function.load(str(args.dir / f"{symbol}.casadi"))
            cg = ca.CodeGenerator(symbol, {"with_header": False})
            cg.add(f)
            cg.generate(str(tmp) + "/")
            for config in args.configs.split(","):
                compiler, flags = recorded[symbol] if config == "manifest" else config.split(":", 1)
                obj = tmp / f"{symbol}.o"
                r = timed([compiler, "-c", "-fPIC", *flags.split(), "-o", str(obj),
                           str(tmp / f"{symbol}.c")])
                exe = tmp / "harness"
                subprocess.run(["cc", "-O2", f"-DFN={symbol}", "-o", str(exe), str(tmp / "harness.c"),
                                str(obj), "-lm"], check=True)
                # the fastest of 3 processes: under load one process in several runs far
                # slower throughout (placement, a busy sibling core)
                us = min(float(subprocess.run([str(exe), str(args.batches)], check=True,
                                              capture_output=True, text=True).stdout)
                         for _ in range(3))
                ir = instructions_per_call(exe, symbol) if args.callgrind else None
                row = {"function": symbol, "compiler": compiler, "flags": flags,
                       "n_instructions": f.n_instructions(), "n_nodes": f.n_nodes(),
                       "nnz_out": sum(f.nnz_out(i) for i in range(f.n_out())), **r, "us": us, "instructions_per_call": ir}
                results.append(row)
                print(f"| `{symbol}` | {row['n_instructions']} | {compiler} {flags} | "
                      f"{r['cpu_s']:.1f} | {r['rss_mb']:.0f} | {us:.3g} | {ir if ir else '-'} |", flush=True)
    if args.json:
        args.json.write_text(json.dumps(results, indent=1) + "\n")


if __name__ == "__main__":
    main()

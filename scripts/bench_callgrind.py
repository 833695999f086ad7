#!/usr/bin/env python3
"""Instructions per call (valgrind --tool=callgrind), stable where wall time is noisy: casadyn
compiled (casadyn-bench) beside Pinocchio (casadyn-bench-pinocchio) on one robot.

Each program runs twice under callgrind with the same samples and 1 and 1 + K timed passes;
the difference of the two totals over K * samples calls is the per-call count (set-up, URDF
parsing and sampling cancel out).

    .venv/bin/python scripts/bench_callgrind.py URDF [--floating] [--functions LIST]
        [--generated LIST] [--samples 20] [--extra 5] [--markdown]
"""
import argparse
import os
import re
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BUILD = os.path.join(ROOT, "build")
DEFAULT = ("inverse_dynamics,forward_dynamics,mass_matrix,gravity,coriolis,"
           "inverse_dynamics_derivatives,forward_dynamics_derivatives")


def total_ir(cmd):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "cg.out")
        r = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out] + cmd,
                           capture_output=True, text=True)
        m = re.search(r"Collected : (\d+)", r.stderr)
        if r.returncode != 0 or not m:
            raise RuntimeError("callgrind failed: %s\n%s" % (" ".join(cmd), r.stderr[-2000:]))
        return int(m.group(1))


def per_call(cmd, samples, extra):
    base = ["--samples", str(samples), "--max-seconds", "1e9"]
    a = total_ir(cmd + base + ["--repeats", "1"])
    b = total_ir(cmd + base + ["--repeats", str(1 + extra)])
    return (b - a) / (samples * extra)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("urdf")
    ap.add_argument("--floating", action="store_true")
    ap.add_argument("--functions", default=DEFAULT)
    ap.add_argument("--generated", default="",
                    help="casadyn-bench --functions: the generated set (its cache), default its own")
    ap.add_argument("--samples", type=int, default=20)
    ap.add_argument("--extra", type=int, default=5)
    ap.add_argument("--markdown", action="store_true")
    args = ap.parse_args()
    fl = ["--floating"] if args.floating else []
    args.urdf = os.path.abspath(args.urdf)  # the path is part of casadyn-bench's cache key
    gen = ["--functions", args.generated] if args.generated else []
    # Generate (or find in the cache) once, outside valgrind.
    subprocess.run([os.path.join(BUILD, "casadyn-bench"), args.urdf, "--quiet", "--samples", "1",
                    "--repeats", "1", "--libraries", "casadyn-compiled"] + gen + fl, check=True,
                   capture_output=True)
    rows = []
    for f in args.functions.split(","):
        c = per_call([os.path.join(BUILD, "casadyn-bench"), args.urdf, "--quiet", "--only", f,
                      "--libraries", "casadyn-compiled"] + gen + fl, args.samples, args.extra)
        p = per_call([os.path.join(BUILD, "casadyn-bench-pinocchio"), args.urdf, "--functions", f]
                     + fl, args.samples, args.extra)
        rows.append((f, c, p))
        if not args.markdown:
            print("%-32s casadyn-compiled %10.0f  pinocchio %10.0f  ratio %.2f" % (f, c, p, p / c),
                  flush=True)
    if args.markdown:
        print("| function | casadyn compiled (instructions/call) | Pinocchio | Pinocchio / casadyn |")
        print("|---|---:|---:|---:|")
        for f, c, p in rows:
            print("| `%s` | %.0f | %.0f | %.2f |" % (f, c, p, p / c))


if __name__ == "__main__":
    main()

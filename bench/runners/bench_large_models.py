#!/usr/bin/env python3
"""The large-model report (issue 11 part 4): how the generated code's cost per expression node
grows with the robot, over serial chains of 1..60 DOF and Talos floating.

For each robot and function: n_nodes and n_instructions (manifest), instructions executed per
call (callgrind, as bench/runners/bench_callgrind.py: two runs, 1 and 1 + K passes, the difference per
call), Pinocchio's instructions per call beside it, and with --cache-sim the simulated L1
instruction-cache misses per call (callgrind --cache-sim=yes: a load-independent view of
whether the code still fits the instruction cache). Wall time per call: casadyn-bench's median,
noisy on a shared machine unless --realtime (SCHED_FIFO on one CPU, as root), which keeps it
within a few per cent at a load average of 13; --retime JSON re-times an earlier run that way.

    .venv/bin/python bench/runners/bench_large_models.py --out DIR [--dofs 1,6,12,...] [--talos]
        [--functions inverse_dynamics,forward_dynamics,coriolis] [--cache-sim] [--realtime] [--label NAME]
    .venv/bin/python bench/runners/bench_large_models.py --out DIR --talos --retime JSON --realtime

Writes DIR/large_models.json and prints a markdown table. CPU-heavy: run alone, not in CI.
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# tests/ for the package `oracles` (tests/oracles/robot_data.py: example-robot-data's paths)
sys.path.insert(0, os.path.join(ROOT, "tests"))
from oracles import robot_data  # noqa: E402
BUILD = os.path.join(ROOT, "build")
PYTHON = os.path.join(ROOT, ".venv", "bin", "python")


def callgrind(cmd, cache_sim):
    """Total instructions (and L1 instruction misses with cache_sim) of one run."""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "cg.out")
        extra = ["--cache-sim=yes"] if cache_sim else []
        r = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out] + extra
                           + cmd, capture_output=True, text=True)
        m = re.search(r"Collected : ([\d ]+)", r.stderr)
        if r.returncode != 0 or not m:
            raise RuntimeError("callgrind failed: %s\n%s" % (" ".join(cmd), r.stderr[-2000:]))
        counts = [int(x) for x in m.group(1).split()]
        # With --cache-sim the events are Ir Dr Dw I1mr D1mr D1mw ILmr DLmr DLmw.
        return counts[0], (counts[3] if cache_sim and len(counts) > 3 else None)


def per_call(cmd, samples, extra, cache_sim):
    base = ["--samples", str(samples), "--max-seconds", "1e9"]
    a = callgrind(cmd + base + ["--repeats", "1"], cache_sim)
    b = callgrind(cmd + base + ["--repeats", str(1 + extra)], cache_sim)
    calls = samples * extra
    ir = (b[0] - a[0]) / calls
    i1 = None if a[1] is None else (b[1] - a[1]) / calls
    return ir, i1


def code_bytes(cache, function):
    """Machine code of the function in the cache's library (nm): its CasADi body `<f>_f0...`, or
    the entry point where the compiler inlined the body into it."""
    lib = [f for f in os.listdir(cache) if f.endswith(".so")][0]
    out = subprocess.run(["nm", "-S", os.path.join(cache, lib)], capture_output=True, text=True,
                         check=True).stdout
    sizes = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 4:
            sizes[parts[3]] = int(parts[1], 16)
    body = [v for k, v in sizes.items() if k.startswith(function + "_f0")]
    return body[0] if body else sizes.get(function)


def print_table(rows):
    print("| robot | function | n_nodes | cflags | machine code, kB | bytes/node | instr./call "
          "| instr./node | I1 misses/call | ns/call (noisy) | ns/node | Pinocchio instr./call "
          "| ratio |")
    print("|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        n = r["n_nodes"]
        ns = r["median_ns"]
        pin = r["pinocchio_instructions_per_call"]
        code = r.get("code_bytes")
        print("| %s | `%s` | %d | `%s` | %s | %s | %.0f | %.2f | %s | %s | %s | %s | %s |" % (
            r["robot"], r["function"], n, r["cflags"],
            "-" if code is None else "%.0f" % (code / 1000),
            "-" if code is None else "%.1f" % (code / n), r["instructions_per_call"],
            r["instructions_per_call"] / n,
            "-" if r["i1_misses_per_call"] is None else "%.0f" % r["i1_misses_per_call"],
            "-" if ns is None else "%.0f" % ns, "-" if ns is None else "%.3f" % (ns / n),
            "-" if pin is None else "%.0f" % pin,
            "-" if pin is None else "%.2f" % (pin / r["instructions_per_call"])))


def robots(args):
    chains = os.path.join(args.out, "chains")
    dofs = [int(x) for x in args.dofs.split(",") if x]
    if dofs:
        subprocess.run([PYTHON, os.path.join(ROOT, "tools", "generate_chains.py"), "--out",
                        chains, "--max", str(max(dofs))], check=True)
    out = [("chain %d DOF" % n, os.path.join(chains, "chain_%ddof.urdf" % n), [], n) for n in dofs]
    if args.talos:
        out.append(("Talos (floating)", str(robot_data.robot_data("talos_data/robots/talos_reduced.urdf")), ["--floating"], 38))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", required=True)
    ap.add_argument("--dofs", default="1,3,6,9,12,15,18,24,30,36,42,48,54,60")
    ap.add_argument("--talos", action="store_true")
    ap.add_argument("--functions", default="inverse_dynamics,forward_dynamics,coriolis")
    ap.add_argument("--samples", type=int, default=20)
    ap.add_argument("--extra", type=int, default=5)
    ap.add_argument("--cache-sim", action="store_true")
    ap.add_argument("--no-pinocchio", action="store_true")
    ap.add_argument("--label", default="")
    ap.add_argument("--table", metavar="JSON", help="only print the table of an earlier run")
    ap.add_argument("--retime", metavar="JSON",
                    help="only time again (no callgrind): the wall times of this earlier run's rows "
                         "are replaced in place")
    ap.add_argument("--realtime", action="store_true",
                    help="time under SCHED_FIFO on CPU 1 (chrt -f 50 taskset -c 1; needs root): "
                         "stable wall times on a loaded machine")
    args = ap.parse_args()
    if args.table:
        print_table(json.load(open(args.table))["rows"])
        return
    earlier = json.load(open(args.retime)) if args.retime else None
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for name, urdf, fl, nv in robots(args):
        urdf = os.path.abspath(urdf)
        cache = os.path.join(os.path.abspath(args.out), "cache", os.path.basename(urdf) + "".join(fl))
        gen = ["--functions", args.functions, "--cache", cache]
        timing = os.path.join(cache, "timing.json")
        bench = [os.path.join(BUILD, "casadyn-bench"), urdf, "--quiet", "--libraries",
                 "casadyn-compiled"] + gen + fl
        # Generate and compile first (not under the real-time policy), then time.
        subprocess.run(bench + ["--samples", "1", "--repeats", "1"], check=True,
                       capture_output=True)
        rt = ["chrt", "-f", "50", "taskset", "-c", "1"] if args.realtime else []
        subprocess.run(rt + bench + ["--json", timing], check=True, capture_output=True)
        manifest = json.load(open(os.path.join(cache, "manifest.json")))
        sizes = {f["name"]: f for f in manifest["functions"]}
        median = {r["function"]: r["median_s"] * 1e9 for r in json.load(open(timing))["results"]
                  if r.get("library") == "casadyn-compiled"}
        if earlier:
            for row in earlier["rows"]:
                if row["robot"] == name:
                    row["median_ns"] = median.get(row["function"], row["median_ns"])
            continue
        for f in args.functions.split(","):
            ir, i1 = per_call([os.path.join(BUILD, "casadyn-bench"), urdf, "--quiet", "--only", f,
                               "--libraries", "casadyn-compiled"] + gen + fl, args.samples,
                              args.extra, args.cache_sim)
            pin = None
            if not args.no_pinocchio:
                pin = per_call([os.path.join(BUILD, "casadyn-bench-pinocchio"), urdf,
                                "--functions", f] + fl, args.samples, args.extra, False)[0]
            s = sizes[f]
            row = {"robot": name, "nv": nv, "function": f, "n_nodes": s.get("n_nodes"),
                   "n_instructions": s.get("n_instructions"), "cflags": s.get("cflags"),
                   "instructions_per_call": ir, "i1_misses_per_call": i1,
                   "pinocchio_instructions_per_call": pin, "median_ns": median.get(f),
                   "code_bytes": code_bytes(cache, f)}
            rows.append(row)
            print(json.dumps(row), file=sys.stderr, flush=True)
    if earlier:
        earlier["timing"] = "realtime" if args.realtime else "plain"
        json.dump(earlier, open(args.retime, "w"), indent=1)
        print_table(earlier["rows"])
        return
    path = os.path.join(args.out, "large_models.json")
    json.dump({"label": args.label, "timing": "realtime" if args.realtime else "plain",
               "rows": rows}, open(path, "w"), indent=1)
    print_table(rows)


if __name__ == "__main__":
    main()

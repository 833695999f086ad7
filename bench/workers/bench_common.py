"""Shared by casadyn-bench's Python workers (bench/workers/bench_pybullet.py, bench_urdf2casadi.py,
bench_adam.py, bench_pinocchio_casadi.py): their arguments (the worker arguments of
casadyn-bench-pinocchio), the timing loop of bench/timing.hpp, the JSON they print on stdout,
and the compile-and-time call of casadyn-bench --time-casadi."""
import argparse
import json
import math
import subprocess
import sys
import time


def worker_args(description, extra=()):
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("urdf")
    ap.add_argument("--floating", action="store_true")
    ap.add_argument("--samples", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=20)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--max-seconds", type=float, default=4.0)
    ap.add_argument("--functions", default="")
    for args, kwargs in extra:
        ap.add_argument(*args, **kwargs)
    a = ap.parse_args()
    a.functions = [f for f in a.functions.split(",") if f]
    return a


def wants(args, name):
    return not args.functions or name in args.functions


def measure(function, library, args, call, inputs):
    """A warm-up pass over the samples, then `repeats` timed passes (fewer, at least 3, where
    that would take over max_seconds); the median per-call time of the passes."""
    n = len(inputs)
    t0 = time.perf_counter()
    for x in inputs:
        call(*x)
    warm = time.perf_counter() - t0
    repeats = args.repeats
    if warm * repeats > args.max_seconds:
        repeats = max(min(3, args.repeats), int(args.max_seconds / max(warm, 1e-12)))
    per_call = []
    for _ in range(repeats):
        t = time.perf_counter()
        for x in inputs:
            call(*x)
        per_call.append((time.perf_counter() - t) / n)
    per_call.sort()
    m = len(per_call)
    median = per_call[m // 2] if m % 2 else 0.5 * (per_call[m // 2 - 1] + per_call[m // 2])
    return {"function": function, "library": library, "median_s": median, "min_s": per_call[0], "samples": n,
            "repeats": repeats}


def chain_of(robot):
    """(root, tip, moving joints root -> tip) of a urdf_parser_py robot whose moving joints all
    lie on one root-to-leaf path, else None."""
    children = {}
    for j in robot.joints:
        children.setdefault(j.parent, []).append(j)
    root = robot.get_root()
    moving = [j for j in robot.joints if j.type != "fixed"]
    best = None

    def walk(link, path):
        nonlocal best
        kids = children.get(link, [])
        if not kids:
            if best is None or len(path) > len(best[1]):
                best = (link, path)
        for j in kids:
            walk(j.child, path + ([j] if j.type != "fixed" else []))

    walk(root, [])
    if best is None or len(best[1]) != len(moving) or not moving:
        return None
    return root, best[0], best[1]


def limits_q(joints, rng):
    """q within the joint limits (angles clipped to [-pi, pi], translations to [-1, 1])."""
    q = []
    for j in joints:
        r = math.pi if j.type in ("revolute", "continuous") else 1.0
        lo, hi = -r, r
        if j.limit is not None and j.type != "continuous":
            if j.limit.lower is not None:
                lo = max(lo, j.limit.lower)
            if j.limit.upper is not None:
                hi = min(hi, j.limit.upper)
        q.append(rng.uniform(lo, hi) if lo < hi else lo)
    return q


def emit(library, versions, results, skipped=None):
    out = {"library": library, "versions": versions, "results": results}
    if skipped:
        out["skipped"] = skipped
    print(json.dumps(out), flush=True)


def time_casadi(args, library, versions, cflags_key, skipped=None):
    """Has `casadyn-bench --time-casadi` compile every .casadi under args.work with casadyn's
    flags and time it, then emits its results (versions[cflags_key]: the flags it used)."""
    cmd = [args.bench, "--time-casadi", args.work, "--library", library, args.urdf,
           "--samples", str(args.samples), "--repeats", str(args.repeats), "--seed",
           str(args.seed), "--max-seconds", str(args.max_seconds)]
    if args.floating:
        cmd.append("--floating")
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stderr)
        emit(library, versions, [], "casadyn-bench --time-casadi failed")
        return
    out = json.loads(r.stdout[r.stdout.index("{"):])
    versions[cflags_key] = out.get("cflags", {})
    emit(library, versions, out["results"], skipped)

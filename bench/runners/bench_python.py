#!/usr/bin/env python3
"""Batch throughput of the Python package (docs/benchmarks/python.md), one core against two:

- numeric: robot.forward_dynamics / inverse_dynamics / mass_matrix on (N, n) arrays, the
  library's double path with the loop in C++ (GIL released): one call on all N samples, and two
  Python threads each on half of them;
- generated: the compiled function of robot.generate (casadi.external) through
  Function.map(N, "serial") and Function.map(N, "thread", 2), on (n, N) matrices;
- symbolic: robot.function(...) (an SX function on CasADi's virtual machine) through the same
  maps, for comparison.

Each figure is the best of --repeat runs, in samples per second.

    .venv/bin/python bench/runners/bench_python.py [--urdf models/paper/ur5_mod.urdf] [--n 20000]
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import casadi
import numpy as np

import casadyn

ROOT = Path(__file__).resolve().parents[2]
# tests/ for the package `oracles`: q from the tests' shared sampler (crosscheck.random_q)
sys.path.insert(0, str(ROOT / "tests"))
from oracles import crosscheck  # noqa: E402

FUNCTIONS = ["inverse_dynamics", "forward_dynamics", "mass_matrix"]


def best(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--urdf", default=str(ROOT / "models/paper/ur5_mod.urdf"))
    p.add_argument("--floating", action="store_true")
    p.add_argument("--n", type=int, default=20000)
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--out", help="generate's folder (default: a temporary one)")
    args = p.parse_args()

    robot = casadyn.Robot(args.urdf, floating_base=args.floating)
    n = args.n
    rng = np.random.default_rng(1)
    q = crosscheck.random_q({"nq": robot.nq, "joints": robot.joints}, rng, n)
    v, x = rng.uniform(-1, 1, (2, n, robot.nv))
    inputs = {"inverse_dynamics": (q, v, x), "forward_dynamics": (q, v, x), "mass_matrix": (q,)}
    out = args.out or tempfile.mkdtemp(prefix="casadyn-bench-python-")
    lib = robot.generate(out, functions=FUNCTIONS)

    print(f"{robot.name}: nq {robot.nq}, nv {robot.nv}; N = {n}; best of {args.repeat}; "
          f"{os.cpu_count()} CPUs; samples per second")
    print("| function | path | 1 core | 2 cores | speed-up |")
    print("|---|---|---:|---:|---:|")
    pool = ThreadPoolExecutor(2)
    for name in FUNCTIONS:
        ins = inputs[name]
        half = n // 2

        def numeric_one():
            robot.evaluate(name, *ins)

        def numeric_two():
            parts = [pool.submit(robot.evaluate, name, *[a[:half] for a in ins]),
                     pool.submit(robot.evaluate, name, *[a[half:] for a in ins])]
            for f in parts:
                f.result()

        # the single-sample check: both paths agree
        ref = robot.evaluate(name, *[a[0] for a in ins])
        got = np.asarray(lib[name](*[a[0] for a in ins]))
        assert np.allclose(got.reshape(np.shape(ref)), ref, atol=1e-9), name
        rows = [("numeric (C++ loop)", best(numeric_one, args.repeat),
                 best(numeric_two, args.repeat))]
        cols = [casadi.DM(a.T) for a in ins]  # (n_in, N): one column per sample
        for label, f in [("generated, Function.map", lib[name]),
                         ("symbolic SX, Function.map", robot.function(name))]:
            serial, threads = f.map(n, "serial"), f.map(n, "thread", 2)
            rows.append((label, best(lambda: serial.call(cols), args.repeat),
                         best(lambda: threads.call(cols), args.repeat)))
        for label, t1, t2 in rows:
            print(f"| {name} | {label} | {n / t1:,.0f} | {n / t2:,.0f} | {t1 / t2:.2f}x |")
    pool.shutdown()


if __name__ == "__main__":
    main()

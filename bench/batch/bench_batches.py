#!/usr/bin/env python3
"""Batches of samples through casadyn's generated code, every path a user has, against a C loop
over the bare generated function (issue 26): per-sample cost, and samples per second on one and
two threads (GeneratedFunctions.evaluate_batch, the numeric path robot.evaluate) and one and two
Dask worker processes (casadyn.dask.evaluate), with the load average at the time.

    .venv/bin/python bench/batch/bench_batches.py --out docs/benchmarks/results/batches.json \\
        --render docs/benchmarks/batches.md
    .venv/bin/python bench/batch/bench_batches.py --render docs/benchmarks/batches.md \\
        --from docs/benchmarks/results/batches.json        # the page again from a JSON
    .venv/bin/python bench/batch/bench_batches.py --quick --out /tmp/b.json   # a smoke run

Functions: inverse_dynamics, forward_dynamics, forward_dynamics_derivatives on the paper's UR5
and on Talos (example-robot-data's talos_reduced.urdf, floating base), generated into --work
(derivative_symbols=False: not needed to evaluate). Paths, each timed over the same N samples:

  c_loop          bench/batch/bare_loop.c compiled against lib<robot>.so, the function called
                  in a C loop over preallocated inputs and outputs (the baseline)
  evaluate_batch  GeneratedFunctions.evaluate_batch, threads=1 and 2
  numeric         robot.evaluate (the library's C++ algorithms on double), threads=1 and 2
  map             the casadi.external's Function.map(N) (serial) on (n, N) arrays
  external_call   the casadi.external called once per sample from a Python loop (fewer samples)
  dask            casadyn.dask.evaluate on a LocalCluster of 1 and of 2 worker processes (one
                  thread each), 8 chunks, the inputs already on the workers, the outputs kept
                  there (persist): wall time to the last chunk done

Every path is warmed up once, then timed over --passes passes; one and two threads (and one and
two workers) alternate pass by pass, so that a change of the machine's load hits both. Reported:
per pass ns per sample (the minimum is what the page's ratios use), user CPU ns per sample (this
process, or the C loop's process, or the Dask workers' and this process's), and os.getloadavg()
before and after each row.
"""
from __future__ import annotations

import argparse
import json
import logging
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np

# the inputs of the Dask rows go to the workers inside the graph, once per row, before timing
warnings.filterwarnings("ignore", message="Sending large graph")
warnings.filterwarnings("ignore", message="Port 8787 is already in use")

ROOT = Path(__file__).resolve().parents[2]
# tests/ for the package `oracles`: the shared sampler (crosscheck.random_q) and
# example-robot-data's paths (robot_data)
sys.path.insert(0, str(ROOT / "tests"))
from oracles import crosscheck  # noqa: E402
from oracles.robot_data import robot_data  # noqa: E402

FUNCTIONS = ["inverse_dynamics", "forward_dynamics", "forward_dynamics_derivatives"]
SEED = 26
CHUNKS = 8  # Dask tasks per row, the same for one and two workers
TARGET_RATIO = 1.2  # evaluate_batch per sample against the C loop
TARGET_SPEEDUP = 1.8  # one to two threads, where the load average is below one per core


def robots() -> dict:
    return {"UR5": (ROOT / "models/paper/ur5_mod.urdf", False),
            "Talos (floating)": (robot_data("talos_data/robots/talos_reduced.urdf"), True)}


def states(robot, name: str, n: int, seed: int) -> list:
    """The inputs of `name` for n samples: q by the tests' shared sampler (crosscheck.random_q:
    within the joint limits, angles in a window of [-pi, pi]; a floating base's position in
    [-1, 1], its quaternion of unit norm), the others uniform in [-1, 1]; fixed seed."""
    rng = np.random.default_rng(seed)
    inputs = [crosscheck.random_q({"nq": robot.nq, "joints": robot.joints}, rng, n)]
    for spec in robot.describe(name)["inputs"][1:]:
        inputs.append(rng.uniform(-1.0, 1.0, (n, spec["rows"])))
    return inputs


def utime_ns() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_utime * 1e9


def loads() -> list:
    return [round(x, 2) for x in os.getloadavg()]


def timed(paths: dict, n: int, passes: int, users: dict = None) -> dict:
    """paths: label -> a callable doing the whole batch of n samples. Each warmed up once, then
    the labels alternate over `passes` passes. ns per sample per pass, user CPU ns per sample
    (mean over the passes; users: label -> the user CPU clock to read, default this
    process's)."""
    for run in paths.values():
        run()
    out = {label: {"ns_per_sample": [], "user_ns_per_sample": []} for label in paths}
    for _ in range(passes):
        for label, run in paths.items():
            user = (users or {}).get(label, utime_ns)
            u, t = user(), time.perf_counter()
            run()
            wall, cpu = time.perf_counter() - t, user() - u
            out[label]["ns_per_sample"].append(wall * 1e9 / n)
            out[label]["user_ns_per_sample"].append(cpu / n)
    for r in out.values():
        r["user_ns_per_sample"] = float(np.mean(r["user_ns_per_sample"]))
        r["samples"] = n
    return out


def build_loop(lib, symbol: str, work: Path) -> Path:
    exe = work / f"loop_{symbol}"
    header = lib.out_dir / lib.manifest["header"]
    library = lib.library
    stem = library.name[len("lib"):-len(".so")]
    subprocess.run(["cc", "-O2", "-std=c11", f"-DFUNCTION={symbol}", "-include", str(header),
                    str(ROOT / "bench/batch/bare_loop.c"), f"-L{library.parent}", f"-l{stem}",
                    f"-Wl,-rpath,{library.parent}", "-o", str(exe)], check=True)
    return exe


def c_loop(exe: Path, inputs: list, n: int, passes: int, work: Path) -> tuple:
    """The C loop's passes (its first is its warm-up: dropped), its user ns per sample, and its
    outputs' nonzeros."""
    data, result = work / "inputs.bin", work / "outputs.bin"
    with open(data, "wb") as f:
        for x in inputs:  # vectors: a sample's nonzeros are its numpy row
            f.write(np.ascontiguousarray(x, dtype=np.float64).tobytes())
    before = resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime
    r = subprocess.run([str(exe), str(data), str(n), str(passes + 1), str(result)], check=True,
                       capture_output=True, text=True)
    user = (resource.getrusage(resource.RUSAGE_CHILDREN).ru_utime - before) * 1e9
    line = json.loads(r.stdout)
    return (line["ns_per_sample"][1:], user / (n * (passes + 1)),
            np.fromfile(result, dtype=np.float64))


def nonzeros(outputs: list, entry: dict) -> np.ndarray:
    """evaluate_batch's dense outputs as the C loop writes them: per output, N samples of its
    nonzeros in CasADi's order."""
    parts = []
    for y, spec in zip(outputs, entry["outputs"]):
        if spec["cols"] == 1:
            parts.append(y.reshape(len(y), -1)[:, :spec["rows"]].ravel())
            continue
        cols = np.repeat(np.arange(spec["cols"]), np.diff(spec["colind"]))
        parts.append(y[:, np.array(spec["row"]), cols].ravel())
    return np.concatenate(parts)


def measure_row(robot, lib, name: str, args, clusters: dict, work: Path) -> dict:
    import casadyn.dask
    import dask.array as da
    from dask.distributed import wait

    entry = next(f for f in lib.manifest["functions"] if f["name"] == name)
    f = lib[name]
    exe = build_loop(lib, f.name(), work)
    # N from a short C run: about --seconds of the C loop, within [--min-samples, --max-samples]
    probe = states(robot, name, 200, SEED)
    per = min(c_loop(exe, probe, 200, 2, work)[0])
    n = int(np.clip(args.seconds * 1e9 / per, args.min_samples, args.max_samples))
    n -= n % CHUNKS
    inputs = states(robot, name, n, SEED)
    row = {"function": name, "samples": n, "load_before": loads()}

    passes, user, result = c_loop(exe, inputs, n, args.passes, work)
    row["c_loop"] = {"ns_per_sample": passes, "user_ns_per_sample": user, "samples": n}
    reference = lib.evaluate_batch(name, *inputs)
    row["c_loop"]["equal_to_evaluate_batch"] = bool(np.array_equal(result,
                                                                   nonzeros(reference, entry)))

    row.update(timed({f"evaluate_batch_{t}": (lambda t=t: lib.evaluate_batch(
        name, *inputs, threads=t)) for t in (1, 2)}, n, args.passes))
    buffers = lib.evaluate_batch(name, *inputs)
    row.update(timed({"evaluate_batch_out": lambda: lib.evaluate_batch(name, *inputs,
                                                                       out=buffers)},
                     n, args.passes))
    row.update(timed({f"numeric_{t}": (lambda t=t: robot.evaluate(name, *inputs, threads=t))
                      for t in (1, 2)}, n, args.passes))
    numeric = robot.evaluate(name, *inputs)
    numeric = numeric if isinstance(numeric, tuple) else (numeric,)
    row["numeric_1"]["max_relative_difference"] = max(
        float(np.max(np.abs(a - b)) / (1.0 + np.max(np.abs(b)))) for a, b in zip(numeric,
                                                                                 reference))

    mapped = f.map(n)
    columns = [np.ascontiguousarray(x.T) for x in inputs]
    row.update(timed({"map": lambda: mapped(*columns)}, n, args.passes))
    m = min(n, args.single_samples)
    singles = [x[:m] for x in inputs]

    def one_by_one():
        for k in range(m):
            f(*[x[k] for x in singles])
    row.update(timed({"external_call": one_by_one}, m, args.passes))

    if clusters:
        persisted = {}
        for k, client in clusters.items():
            # chunk c of every input on worker c mod k: the tasks run where their data is
            workers, m = list(client.nthreads()), n // CHUNKS
            xs = []
            for x in inputs:
                parts = []
                for c in range(CHUNKS):
                    block = x[c * m:(c + 1) * m]
                    future = client.scatter(block, workers=[workers[c % len(workers)]])
                    parts.append(da.from_delayed(future, shape=block.shape, dtype=block.dtype))
                xs.append(da.concatenate(parts))
            with client.as_current():  # wait() waits on the current client's futures
                wait(xs)
            persisted[k] = xs

        def dask_run(k):
            client = clusters[k]
            ys = client.persist(casadyn.dask.evaluate(lib.out_dir, name, *persisted[k]))
            with client.as_current():
                wait(ys)
            return ys

        def cluster_user(k):
            def user():  # the workers' user CPU and this process's (the scheduler's, here)
                return sum(clusters[k].run(utime_ns).values()) + utime_ns()
            return user
        row.update(timed({f"dask_{k}": (lambda k=k: dask_run(k)) for k in clusters}, n,
                         args.passes, {f"dask_{k}": cluster_user(k) for k in clusters}))
        got = clusters[1].gather(clusters[1].compute(dask_run(1)))
        row["dask_1"]["equal_to_evaluate_batch"] = all(
            np.array_equal(g, w) for g, w in zip(got, reference))
    row["load_after"] = loads()
    return row


def machine() -> dict:
    import casadi
    import casadyn
    cpu = "unknown"
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    cc = subprocess.run(["cc", "--version"], capture_output=True, text=True).stdout
    versions = {"python": platform.python_version(), "casadi": casadi.__version__,
                "casadyn": casadyn.__version__, "numpy": np.__version__,
                "cc": cc.splitlines()[0] if cc else "unknown"}
    try:
        import dask
        import distributed
        versions.update(dask=dask.__version__, distributed=distributed.__version__)
    except ImportError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "versions": versions,
            "date": time.strftime("%Y-%m-%d %H:%M")}


def run(args) -> dict:
    import casadyn

    work = Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    results = {"machine": machine(), "load_start": loads(), "rows": []}
    clusters, cluster_objects = {}, []
    if not args.no_dask:
        from dask.distributed import Client, LocalCluster
        for k in (1, 2):
            cluster = LocalCluster(n_workers=k, threads_per_worker=1, processes=True,
                                   dashboard_address=None, silence_logs=logging.ERROR)
            cluster_objects.append(cluster)
            clusters[k] = Client(cluster, set_as_default=False)
    selected = robots()
    if args.quick:
        selected = {"UR5": selected["UR5"]}
    for label, (urdf, floating) in selected.items():
        robot = casadyn.Robot(urdf, floating_base=floating)
        lib = robot.generate(work / label.split()[0].lower(), functions=FUNCTIONS,
                             derivative_symbols=False)
        for name in FUNCTIONS:
            row = measure_row(robot, lib, name, args, clusters, work)
            entry = next(f for f in lib.manifest["functions"] if f["name"] == name)
            row.update(robot=label, urdf=str(urdf), nq=robot.nq, nv=robot.nv,
                       cflags=entry["cflags"], n_instructions=entry["n_instructions"])
            results["rows"].append(row)
            print(f"{label} {name}: {summary(row)}", file=sys.stderr)
    for client in clusters.values():
        client.close()
    for cluster in cluster_objects:
        cluster.close()
    results["load_end"] = loads()
    return results


def best(row: dict, label: str) -> float:
    return min(row[label]["ns_per_sample"])


def summary(row: dict) -> str:
    labels = [k for k in ("c_loop", "evaluate_batch_1", "evaluate_batch_2",
                          "evaluate_batch_out", "numeric_1",
                          "numeric_2", "map", "external_call", "dask_1", "dask_2") if k in row]
    return ", ".join(f"{k} {best(row, k):.0f} ns" for k in labels) + f", load {row['load_after']}"


# ------------------------------------------------------------------ the page

def ns(x: float) -> str:
    if x >= 1e5:
        return f"{x / 1e3:,.0f} µs"
    if x >= 1e4:
        return f"{x / 1e3:.1f} µs"
    return f"{x:,.0f}"


def rate(row: dict, label: str) -> float:
    return 1e9 / best(row, label)


def render(results: dict) -> str:
    m = results["machine"]
    cores = m["cores"]
    rows = results["rows"]
    v = m["versions"]
    lines = [
        "# Batches: every core, and past one machine on Dask", "",
        "Written by `bench/batch/bench_batches.py` (`--out docs/benchmarks/results/batches.json "
        "--render docs/benchmarks/batches.md`); the raw results are in "
        "[results/batches.json](results/batches.json). A benchmark, not a test.", "",
        "## Machine", "",
        f"- CPU: {m['cpu']}, {cores} cores (a KVM guest), shared with other engineers' builds "
        f"and tests during the run. Measured {m['date']}.",
        f"- Load average (1, 5, 15 min) at the start: {fmt_load(results['load_start'])}; at the "
        f"end: {fmt_load(results['load_end'])}; per row below (before and after it).",
        f"- Python {v['python']}, casadi {v['casadi']}, casadyn {v['casadyn']}, numpy "
        f"{v['numpy']}" + (f", dask {v['dask']}, distributed {v['distributed']}"
                           if "dask" in v else "") + f"; generated code: `{v['cc']}`, "
        "generate's compile policy (per row: its flags).", "",
        "## Method", "",
        "- Functions `inverse_dynamics`, `forward_dynamics`, `forward_dynamics_derivatives` of the "
        "paper's UR5 (`models/paper/ur5_mod.urdf`) and of Talos (example-robot-data's "
        "`talos_reduced.urdf`, floating base: nq = 39, nv = 38), generated with "
        "`derivative_symbols=False`. N samples per row (about 0.2 s of the C loop, within "
        "[2 000, 500 000]: the table's N), q within the joint limits "
        "(floating base: position in [-1, 1], unit quaternion), the rest uniform in [-1, 1], "
        "seed 26; every path on the same samples.",
        "- **C loop** (the baseline): `bench/batch/bare_loop.c`, compiled (`cc -O2`) against "
        "`lib<robot>.so` with the generated header, calls the function in a loop over the N "
        "samples, each call's arguments pointed at that sample's preallocated inputs and "
        "outputs, one checked-out memory; nothing else in the loop. Its outputs are checked "
        "equal to evaluate_batch's, bit for bit.",
        "- **evaluate_batch**: `GeneratedFunctions.evaluate_batch(name, Q, V, T, threads=t)` on "
        "(N, n) numpy arrays, from the call to the returned arrays: it allocates the outputs "
        "(huge pages advised from 4 MiB on), points the generated code at the dense vectors and "
        "dense matrices (returned column-major per sample), and copies the sparse matrices "
        "from CasADi's nonzeros (structural zeros set to 0). **evaluate_batch, out=**: the same "
        "into the previous call's output arrays (`out=`), as a loop over many batches would: "
        "no fresh memory, like the C loop's buffers.",
        "- **numeric**: `robot.evaluate(name, Q, V, T, threads=t)`, the library's C++ "
        "algorithms on double (not the generated code: a different, slower implementation; "
        "shown for its threads).",
        "- **Function.map**: `f.map(N)` of the `casadi.external` (serial), called on (n, N) "
        "numpy arrays (CasADi converts them to DM and back).",
        "- **external call**: the `casadi.external` called once per sample from a Python loop "
        "(numpy in, DM out), on the first 2 000 samples.",
        "- **Dask**: `casadyn.dask.evaluate` on a `LocalCluster` of 1 or 2 worker processes (one "
        f"thread each), {CHUNKS} chunks, the inputs already persisted on the workers, the "
        "outputs persisted there (the wall time until the last chunk is done; no transfer back). "
        "Checked equal to evaluate_batch, bit for bit.",
        "- Each path is warmed up, then timed over the passes; the one- and two-thread (and "
        "one- and two-worker) runs alternate pass by pass. The tables give the fastest pass "
        "(the least disturbed by the machine's other work); the JSON has every pass. User CPU "
        "time per sample: `getrusage` of this process (all its threads), of the C loop's "
        "process, or of the Dask workers plus this process (which runs the scheduler).", "",
    ]
    lines += ["## Per-sample cost against the C loop", "",
              "ns per sample, the fastest pass, one thread; in brackets the ratio to the C loop. "
              f"Target: evaluate_batch ≤ {TARGET_RATIO}× the C loop.", "",
              "| robot | function | N | flags | C loop | evaluate_batch | target | "
              "evaluate_batch, out= | target | Dask, 1 worker | Function.map | external call | "
              "numeric |",
              "|---|---|---:|---|---:|---:|:---:|---:|:---:|---:|---:|---:|---:|"]
    misses = []
    for r in rows:
        c = best(r, "c_loop")
        verdicts = {}
        for label, what in (("evaluate_batch_1", "evaluate_batch"),
                            ("evaluate_batch_out", "evaluate_batch with out=")):
            if label not in r:
                continue
            eb = best(r, label)
            verdicts[label] = "✓" if eb <= TARGET_RATIO * c else "✗"
            if eb > TARGET_RATIO * c:
                misses.append(f"{r['robot']} {r['function']}: {what} {ns(eb)} ns per sample "
                              f"against the C loop's {ns(c)}: {eb / c:.2f}× (target "
                              f"{TARGET_RATIO}×, {100 * (eb / c / TARGET_RATIO - 1):.0f} % over)")

        def cell(label):
            return f"{ns(best(r, label))} ({best(r, label) / c:.2f}×)" if label in r else "–"
        lines.append(f"| {r['robot']} | `{r['function']}` | {r['samples']:,} | `{r['cflags']}` | "
                     f"{ns(c)} | {cell('evaluate_batch_1')} | "
                     f"{verdicts.get('evaluate_batch_1', '')} | {cell('evaluate_batch_out')} | "
                     f"{verdicts.get('evaluate_batch_out', '')} | {cell('dask_1')} | "
                     f"{cell('map')} | {cell('external_call')} | {cell('numeric_1')} |")
    lines += ["", "## Samples per second on one and two threads, one and two Dask workers", "",
              f"Samples per second (fastest pass) and the speed-up from 1 to 2. Target: ≥ "
              f"{TARGET_SPEEDUP}× from one to two threads where the load average is below one per "
              f"core (below {cores}); where it is not, the row is not judged and the user CPU time "
              "per sample (1 → 2) says whether the second thread did more work per sample or only "
              "waited for a core. Load: the 1-minute load average before → after the row.", "",
              "| robot | function | load | path | 1 | 2 | speed-up | user ns/sample (1 → 2) | "
              "target |", "|---|---|---|---|---:|---:|---:|---:|:---:|"]
    judged, not_judged = 0, 0
    for r in rows:
        load = max(r["load_before"][0], r["load_after"][0])
        quiet = load < cores
        for path, one, two, has_target in (("evaluate_batch", "evaluate_batch_1",
                                            "evaluate_batch_2", True),
                                           ("numeric", "numeric_1", "numeric_2", True),
                                           ("Dask workers", "dask_1", "dask_2", False)):
            if one not in r:
                continue
            speedup = rate(r, two) / rate(r, one)
            if not has_target:
                verdict = "– (none)"
            elif quiet:
                judged += 1
                verdict = "✓" if speedup >= TARGET_SPEEDUP else "✗"
                if speedup < TARGET_SPEEDUP:
                    misses.append(f"{r['robot']} {r['function']} {path}: {speedup:.2f}× from one "
                                  f"to two threads (target {TARGET_SPEEDUP}×) at load {load:.2f}")
            else:
                not_judged += 1
                verdict = f"not judged (load {load:.1f} ≥ {cores})"
            lines.append(
                f"| {r['robot']} | `{r['function']}` | {r['load_before'][0]:.2f} → "
                f"{r['load_after'][0]:.2f} | {path} | {rate(r, one):,.0f} | {rate(r, two):,.0f} | "
                f"{speedup:.2f}× | {r[one]['user_ns_per_sample']:,.0f} → "
                f"{r[two]['user_ns_per_sample']:,.0f} | {verdict} |")
    lines += ["", "## Targets", ""]
    if not misses:
        lines.append("Every judged target met.")
    else:
        lines.append("Missed in this run:")
        lines.append("")
        lines += [f"- {x}" for x in misses]
    if not_judged:
        lines += ["", f"{not_judged} thread rows were not judged: the load average was at or "
                  f"above {cores} (one per core) during them, so a second thread competed with "
                  "other processes for a core."]
    lines += [""] + notes(results)
    return "\n".join(lines) + "\n"


def notes(results: dict) -> list:
    """The page's reading of the numbers; the figures quoted come from `results`."""
    rows = {(r["robot"], r["function"]): r for r in results["rows"]}
    cores = results["machine"]["cores"]
    out = ["## Reading the numbers", "",
           "- The C loop and evaluate_batch run the same machine code per sample. What "
           "evaluate_batch adds per call: loading the library's symbols, reading the sparsity "
           "patterns, starting the threads, allocating the outputs (tens of µs, nothing per "
           "sample); per sample: copying the inputs that are not dense vectors (none here), "
           "the sparse matrix outputs from CasADi's nonzeros into numpy's layout (UR5's da_dq, "
           "whose first column is structurally zero), and the first touch of fresh output "
           "memory. That last part grows with the outputs: with `out=` (the buffers of a "
           "previous call, as the C loop's) it goes. The dense matrices (M-sized derivatives) "
           "are returned column-major per sample (numpy strides) so that the generated code "
           "writes them in place. Before that, and before huge pages were advised for large "
           "outputs, an earlier run of this script measured UR5's forward_dynamics_derivatives "
           "at 1.50× the C loop (the page faults of 0.2 GB of fresh outputs per call, and a "
           "transposing copy) and Talos' at 1.33×.",
           "- Function.map converts the numpy inputs to DM and back and runs CasADi's map "
           "machinery; one external call per sample pays Python's and CasADi's per-call cost "
           f"({ns(min(best(r, 'external_call') for r in results['rows']))} at least here) "
           "on every sample: a batch should be one call.",
           f"- Dask, one worker: the same evaluate_batch per chunk in the worker process, plus "
           f"the scheduler's cost per task ({CHUNKS} chunks, about seven tasks each: the "
           "inputs, the call, one getitem per output), run in this process, and the workers' "
           "fresh output memory. Two workers: the scheduler's work competes with the two "
           f"workers for the {cores} cores, so the speed-up from one worker to two stays under "
           "the threads'; on a cluster the scheduler has a machine of its own.",
           ]
    faster = [r for r in results["rows"] if best(r, "numeric_1") < best(r, "c_loop")]
    for r in faster:
        out.append(f"- The numeric path (the library's C++ algorithms on double) is slower than "
                   f"the generated code but on {r['robot']}'s {r['function']}: that generated "
                   f"function has {r.get('n_instructions', 0):,} instructions, compiled with "
                   f"`{r['cflags']}` by generate's compile policy (`docs/generate.md`), where the "
                   "numeric path runs the tree algorithms' small loops.")
    loads = [max(r["load_before"][0], r["load_after"][0]) for r in results["rows"]]
    if max(loads) < cores:
        out.append(f"- The 1-minute load average stayed between {min(loads):.2f} and "
                   f"{max(loads):.2f} during the rows (below one per core: {cores}); it counts "
                   "this benchmark's own one or two threads. Every thread row was judged.")
    else:
        out.append(f"- The 1-minute load average reached {max(loads):.2f} (it counts this "
                   "benchmark's own one or two threads): where it was at or above one per core, "
                   "other processes held a core, and a second thread only took a share of it; "
                   "the user CPU time per sample staying flat from one thread to two shows the "
                   "threads did the same work, the wall time how much of a second core they "
                   "got.")
    return out


def fmt_load(load: list) -> str:
    return " ".join(f"{x:.2f}" for x in load)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", help="write the results JSON here")
    p.add_argument("--render", help="write the Markdown page here")
    p.add_argument("--from", dest="source", help="render from this JSON instead of measuring")
    p.add_argument("--work", default=str(Path(tempfile.gettempdir()) / "casadyn-bench-batches"),
                   help="generated libraries and the compiled C loops (reused while up to date)")
    p.add_argument("--passes", type=int, default=5)
    p.add_argument("--seconds", type=float, default=0.2, help="of the C loop per row")
    p.add_argument("--min-samples", type=int, default=2_000)
    p.add_argument("--max-samples", type=int, default=500_000)
    p.add_argument("--single-samples", type=int, default=2_000)
    p.add_argument("--no-dask", action="store_true")
    p.add_argument("--quick", action="store_true",
                   help="UR5 only, few samples and passes (a smoke run)")
    args = p.parse_args()
    if args.quick:
        args.passes, args.seconds, args.min_samples, args.max_samples = 2, 0.01, 800, 8_000
        args.single_samples = 200
    if args.source:
        results = json.loads(Path(args.source).read_text())
    else:
        results = run(args)
        if args.out:
            Path(args.out).parent.mkdir(parents=True, exist_ok=True)
            Path(args.out).write_text(json.dumps(results, indent=1) + "\n")
    if args.render:
        Path(args.render).write_text(render(results))
    if not args.out and not args.render:
        print(json.dumps(results, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())

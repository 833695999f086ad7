#!/usr/bin/env python3
"""The paper's evaluation, reproduced and extended: runs build/casadyn-bench on the paper's
robots, Panda, Talos (fixed and floating) and ANYmal (floating), and on the 1..60 DOF chains,
and writes docs/benchmarks/ (README.md with the tables, PNG plots, results/*.json as measured).

    .venv/bin/python bench/runners/run_benchmarks.py [--out docs/benchmarks] [--samples 1000]
        [--repeats 20] [--only robots|sweep] [--render-only] [--quick]

--render-only rebuilds README.md and the plots from the JSON files already in results/.
--quick: few samples, the key chain sizes only (a check of the script, not a benchmark).
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import time

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# tests/ for the package `oracles` (tests/oracles/robot_data.py: example-robot-data's paths)
sys.path.insert(0, os.path.join(ROOT, "tests"))
from oracles.robot_data import robot_data_dir  # noqa: E402  (example-robot-data of this Python)

ROBOT_DATA = str(robot_data_dir())
BENCH = os.path.join(ROOT, "build", "casadyn-bench")
CHAINS = os.path.join(ROOT, "build", "models", "chains")

# Derivatives that Pinocchio offers (the others are generated for the small robots only: the
# large ones take minutes to compile on two cores).
PEER_DERIVATIVES = ["inverse_dynamics_derivatives", "forward_dynamics_derivatives"]
DYNAMICS = ["inverse_dynamics", "forward_dynamics", "forward_dynamics_crba", "mass_matrix",
            "gravity", "coriolis", "coriolis_matrix", "kinetic_energy", "potential_energy",
            "center_of_mass"]
ROBOTS = [  # (tag, label, URDF, floating, functions: None = casadyn-bench's default set)
    ("pantilt", "pan-tilt", "models/paper/pantilt.urdf", False, None),
    ("ur5", "UR5", "models/paper/ur5_mod.urdf", False, None),
    ("snake", "snake", "models/paper/snake_robot.urdf", False, None),
    ("panda", "Panda", os.path.join(ROBOT_DATA, "panda_description/urdf/panda.urdf"), False, None),
    ("talos", "Talos", os.path.join(ROBOT_DATA, "talos_data/robots/talos_reduced.urdf"), False,
     DYNAMICS + PEER_DERIVATIVES),
    ("talos-floating", "Talos (floating)",
     os.path.join(ROBOT_DATA, "talos_data/robots/talos_reduced.urdf"), True, DYNAMICS + PEER_DERIVATIVES),
    ("anymal-floating", "ANYmal (floating)",
     os.path.join(ROBOT_DATA, "anymal_b_simple_description/robots/anymal.urdf"), True,
     DYNAMICS + PEER_DERIVATIVES),
]
TARGET_ROBOTS = ["ur5", "panda", "talos-floating"]
PAPER_ROBOTS = ["pantilt", "ur5", "snake"]
SWEEP_FUNCTIONS = ["gravity", "coriolis", "mass_matrix", "inverse_dynamics", "forward_dynamics"]
SWEEP_LABELS = {"gravity": "G", "coriolis": "C", "mass_matrix": "M", "inverse_dynamics": "ID",
                "forward_dynamics": "FD (ABA)"}
KEY_N = [1, 2, 4, 8, 15, 30, 60]
LIBRARIES = ["casadyn-compiled", "casadyn-numeric", "casadyn-casadi-vm", "pinocchio", "kdl",
             "pybullet", "casadyn-compiled-python", "urdf2casadi-compiled", "adam-compiled",
             "pinocchio-casadi", "pinocchio-cppadcg", "pinocchio-cppadcg-ofast"]
COLORS = {"casadyn-compiled": "#1f77b4", "casadyn-numeric": "#aec7e8",
          "casadyn-casadi-vm": "#9edae5", "pinocchio": "#d62728", "kdl": "#2ca02c",
          "pybullet": "#ff7f0e", "casadyn-compiled-python": "#17becf",
          "urdf2casadi-compiled": "#9467bd", "adam-compiled": "#8c564b",
          "pinocchio-casadi": "#e377c2", "pinocchio-cppadcg": "#7f7f7f",
          "pinocchio-cppadcg-ofast": "#bcbd22"}
SHORT = {"inverse_dynamics": "ID", "forward_dynamics": "FD (ABA)", "forward_dynamics_crba": "FD (CRBA)",
         "mass_matrix": "M", "gravity": "G", "coriolis": "C", "coriolis_matrix": "C matrix"}


def run_bench(urdf, floating, out_json, args, functions=None, libraries=None, samples=None,
              repeats=None):
    cmd = [BENCH, urdf, "--json", out_json, "--samples", str(samples or args.samples),
           "--repeats", str(repeats or args.repeats), "--max-seconds", str(args.max_seconds),
           "--quiet"]
    if floating:
        cmd.append("--floating")
    if functions:
        cmd += ["--functions", ",".join(functions)]
    if libraries:
        cmd += ["--libraries", ",".join(libraries)]
    t = time.time()
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    status = "ok" if r.returncode == 0 else "FAILED (%d)" % r.returncode
    print("%-70s %s %.0f s" % (os.path.basename(out_json), status, time.time() - t), flush=True)
    if r.returncode != 0:
        sys.stderr.write(r.stderr[-3000:])


def load(path):
    with open(path) as fh:
        return json.load(fh)


def times(doc, key="median_s"):
    """{(function, library): median_s (or min_s: the fastest pass)}"""
    return {(r["function"], r["library"]): r.get(key, r["median_s"]) for r in doc["results"]}


def fmt_ns(s):
    ns = s * 1e9
    return "%.0f" % ns if ns < 1e5 else "%.3g" % ns


# ----------------------------------------------------------------------------- markdown

def robot_table(doc):
    t = times(doc)
    functions = []
    for r in doc["results"]:
        if r["function"] not in functions:
            functions.append(r["function"])
    libs = [l for l in LIBRARIES if any(k[1] == l for k in t)]
    lines = ["| function | " + " | ".join(libs) + " |", "|---|" + "---:|" * len(libs)]
    for f in functions:
        pin = t.get((f, "pinocchio"))
        cells = []
        for l in libs:
            v = t.get((f, l))
            if v is None:
                cells.append("–")
            elif pin and l != "pinocchio":
                cells.append("%s (%.2f×)" % (fmt_ns(v), pin / v))
            else:
                cells.append(fmt_ns(v))
        lines.append("| `%s` | %s |" % (f, " | ".join(cells)))
    return "\n".join(lines)


def targets_section(docs):
    lines = ["| robot | " + " | ".join(SHORT.get(f, f) for f in
                                        ["inverse_dynamics", "mass_matrix", "forward_dynamics",
                                         "gravity", "coriolis"]) + " | ∇ID | ∇FD |",
             "|---|" + "---:|" * 7]
    misses = []
    for tag in TARGET_ROBOTS:
        if tag not in docs:
            continue
        t, tmin = times(docs[tag]), times(docs[tag], "min_s")
        cells = []
        for f, goal in [("inverse_dynamics", 3), ("mass_matrix", 3), ("forward_dynamics", 3),
                        ("gravity", 3), ("coriolis", 3), ("inverse_dynamics_derivatives", 2),
                        ("forward_dynamics_derivatives", 2)]:
            c, p = t.get((f, "casadyn-compiled")), t.get((f, "pinocchio"))
            if c is None or p is None:
                cells.append("–")
                continue
            ratio = p / c
            ok = ratio >= goal
            min_ratio = tmin[(f, "pinocchio")] / tmin[(f, "casadyn-compiled")]
            cells.append("%.2f× %s (%.2f×)" % (ratio, "✓" if ok else "✗", min_ratio))
            if not ok:
                misses.append("%s %s: %.2f× (goal %d×)" % (label_of(tag), f, ratio, goal))
        lines.append("| %s | %s |" % (label_of(tag), " | ".join(cells)))
    lines.append("")
    lines.append("urdf2casadi (compiled with casadyn's flags) against casadyn compiled, "
                 "urdf2casadi time / casadyn time (> 1: casadyn faster):")
    lines.append("")
    fs = ["gravity", "coriolis", "inverse_dynamics", "mass_matrix", "forward_dynamics_crba",
          "forward_dynamics"]
    header = fs + [f + "_derivatives" for f in fs]
    lines.append("| robot | " + " | ".join(SHORT.get(f, f.replace("_derivatives", "")) +
                                           (" ∇" if f.endswith("_derivatives") else "")
                                           for f in header) + " |")
    lines.append("|---|" + "---:|" * len(header))
    for tag in PAPER_ROBOTS:
        if tag not in docs:
            continue
        t = times(docs[tag])
        cells = []
        for f in header:
            c, u = t.get((f, "casadyn-compiled")), t.get((f, "urdf2casadi-compiled"))
            if c is None or u is None:
                cells.append("–")
                continue
            ok = u > c
            cells.append("%.2f%s" % (u / c, "" if ok else " ✗"))
            if not ok:
                misses.append("%s %s: urdf2casadi %.0f ns, casadyn %.0f ns" % (
                    label_of(tag), f, u * 1e9, c * 1e9))
        lines.append("| %s | %s |" % (label_of(tag), " | ".join(cells)))
    return "\n".join(lines), misses


def label_of(tag):
    for t, label, *_ in ROBOTS:
        if t == tag:
            return label
    return tag


def fit(ns, ts):
    """Least-squares t = a + b N: (slope b [s/DOF], intercept a, R^2)."""
    ns, ts = np.asarray(ns, float), np.asarray(ts, float)
    A = np.vstack([np.ones_like(ns), ns]).T
    (a, b), *_ = np.linalg.lstsq(A, ts, rcond=None)
    pred = a + b * ns
    ss_res = float(np.sum((ts - pred) ** 2))
    ss_tot = float(np.sum((ts - ts.mean()) ** 2))
    return b, a, (1 - ss_res / ss_tot) if ss_tot > 0 else 1.0


def sweep_data(results_dir):
    """{library: {function: [(N, median_s)]}}"""
    data = {}
    for path in glob.glob(os.path.join(results_dir, "chain_*dof.json")):
        doc = load(path)
        n = doc["nv"]
        for r in doc["results"]:
            data.setdefault(r["library"], {}).setdefault(r["function"], []).append((n, r["median_s"]))
    for lib in data.values():
        for f in lib:
            lib[f].sort()
    return data


def sweep_section(data):
    lines = ["| library | function | N points | slope (ns/DOF) | intercept (ns) | R² | t(60)/t(1) |",
             "|---|---|---:|---:|---:|---:|---:|"]
    for lib in LIBRARIES:
        for f in SWEEP_FUNCTIONS:
            pts = data.get(lib, {}).get(f, [])
            if len(pts) < 3:
                continue
            ns, ts = zip(*pts)
            b, a, r2 = fit(ns, ts)
            growth = "%.0f" % (ts[-1] / ts[0]) if ns[0] == 1 and ns[-1] == 60 else "–"
            lines.append("| %s | %s | %d | %.1f | %.0f | %.4f | %s |" % (
                lib, SWEEP_LABELS[f], len(pts), b * 1e9, a * 1e9, r2, growth))
    return "\n".join(lines)


def code_size_section():
    """Expression size, machine code size (bytes of the function's body in lib<robot>.so) and
    optimisation level of the sweep's generated functions, from casadyn-bench's cache."""
    cache = os.path.join(ROOT, "build", "bench-cache")
    lines = ["Generated code of the sweep (casadyn-bench's cache): n_nodes / bytes of machine "
             "code / -O level.\n", "| N | " + " | ".join(SWEEP_LABELS[f] for f in SWEEP_FUNCTIONS)
             + " |", "|---:|" + "---|" * len(SWEEP_FUNCTIONS)]
    for n in KEY_N:
        d = os.path.join(cache, "chain_%ddof" % n)
        man = os.path.join(d, "manifest.json")
        if not os.path.exists(man):
            continue
        m = load(man)
        sizes = {}
        r = subprocess.run(["nm", "-S", os.path.join(d, m["library"])], capture_output=True, text=True)
        for line in r.stdout.splitlines():
            parts = line.split()
            if len(parts) == 4 and parts[2] in ("t", "T"):
                base = parts[3].split("_f0")[0] if "_f0" in parts[3] else parts[3]
                sizes[base] = max(sizes.get(base, 0), int(parts[1], 16))
        fs = {f["name"]: f for f in m["functions"]}
        cells = []
        for f in SWEEP_FUNCTIONS:
            e = fs.get(f)
            cells.append("%d / %d / %s" % (e["n_nodes"], sizes.get(f, 0), e.get("cflags", "?"))
                         if e else "–")
        lines.append("| %d | %s |" % (n, " | ".join(cells)))
    return "\n".join(lines)


def derivative_section(docs):
    lines = ["| robot | library | ID | ∇ID | ∇ID / ID | FD | ∇FD | ∇FD / FD |",
             "|---|---|---:|---:|---:|---:|---:|---:|"]
    for tag, label, *_ in ROBOTS:
        if tag not in docs:
            continue
        t = times(docs[tag])
        for lib in ["casadyn-compiled", "pinocchio", "urdf2casadi-compiled"]:
            vals = [t.get((f, lib)) for f in ["inverse_dynamics", "inverse_dynamics_derivatives",
                                              "forward_dynamics", "forward_dynamics_derivatives"]]
            if all(v is None for v in vals):
                continue
            cell = lambda v: fmt_ns(v) if v else "–"  # noqa: E731
            ratio = lambda d, v: "%.1f" % (d / v) if d and v else "–"  # noqa: E731
            lines.append("| %s | %s | %s | %s | %s | %s | %s | %s |" % (
                label, lib, cell(vals[0]), cell(vals[1]), ratio(vals[1], vals[0]),
                cell(vals[2]), cell(vals[3]), ratio(vals[3], vals[2])))
    return "\n".join(lines)


# ----------------------------------------------------------------------------- plots

def plot_timing(docs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fs = ["inverse_dynamics", "forward_dynamics", "mass_matrix", "gravity", "coriolis",
          "inverse_dynamics_derivatives", "forward_dynamics_derivatives"]
    tags = [t for t, *_ in ROBOTS if t in docs]
    fig, axes = plt.subplots(1, len(fs), figsize=(3.2 * len(fs), 4.2), sharey=False)
    libs = [l for l in LIBRARIES if any(times(docs[t]).get((f, l)) for t in tags for f in fs)]
    width = 0.8 / max(1, len(libs))
    for ax, f in zip(axes, fs):
        for k, lib in enumerate(libs):
            ys = [times(docs[t]).get((f, lib), np.nan) * 1e6 for t in tags]
            ax.bar(np.arange(len(tags)) + k * width, ys, width, label=lib, color=COLORS.get(lib))
        ax.set_yscale("log")
        ax.set_title(SHORT.get(f, "∇" + SHORT.get(f.replace("_derivatives", ""), f)))
        ax.set_xticks(np.arange(len(tags)) + 0.4 - width / 2)
        ax.set_xticklabels([label_of(t) for t in tags], rotation=60, ha="right", fontsize=8)
        ax.grid(axis="y", which="both", alpha=0.3)
    axes[0].set_ylabel("median time per call (µs)")
    axes[-1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_scaling(data, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(SWEEP_FUNCTIONS), figsize=(4 * len(SWEEP_FUNCTIONS), 4))
    for ax, f in zip(axes, SWEEP_FUNCTIONS):
        for lib in LIBRARIES:
            pts = data.get(lib, {}).get(f, [])
            if not pts:
                continue
            ns, ts = zip(*pts)
            ax.plot(ns, np.array(ts) * 1e6, "o-" if len(pts) < 15 else ".-", ms=3,
                    label=lib, color=COLORS.get(lib))
        ax.set_title(SWEEP_LABELS[f])
        ax.set_xlabel("DOF")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("median time per call (µs)")
    axes[-1].legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_derivatives(docs, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    tags = [t for t, *_ in ROBOTS if t in docs]
    fs = ["inverse_dynamics", "inverse_dynamics_derivatives", "forward_dynamics",
          "forward_dynamics_derivatives"]
    libs = ["casadyn-compiled", "pinocchio", "urdf2casadi-compiled"]
    fig, axes = plt.subplots(1, len(fs), figsize=(14, 4))
    width = 0.27
    for ax, f in zip(axes, fs):
        for k, lib in enumerate(libs):
            ys = [times(docs[t]).get((f, lib), np.nan) * 1e6 for t in tags]
            ax.bar(np.arange(len(tags)) + k * width, ys, width, label=lib, color=COLORS[lib])
        ax.set_yscale("log")
        ax.set_title(SHORT.get(f, "∇" + SHORT.get(f.replace("_derivatives", ""), f)))
        ax.set_xticks(np.arange(len(tags)) + width)
        ax.set_xticklabels([label_of(t) for t in tags], rotation=60, ha="right", fontsize=8)
        ax.grid(axis="y", which="both", alpha=0.3)
    axes[0].set_ylabel("median time per call (µs)")
    axes[-1].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


# ----------------------------------------------------------------------------- main

def render(out, command):
    results = os.path.join(out, "results")
    docs = {}
    for tag, *_ in ROBOTS:
        p = os.path.join(results, tag + ".json")
        if os.path.exists(p):
            docs[tag] = load(p)
    data = sweep_data(results)
    if docs:
        plot_timing(docs, os.path.join(out, "timing.png"))
        plot_derivatives(docs, os.path.join(out, "derivatives.png"))
    if data:
        plot_scaling(data, os.path.join(out, "scaling.png"))
    any_doc = next(iter(docs.values()), None)
    m = any_doc["machine"] if any_doc else {}
    loads = ["%s: %s" % (label_of(t), d["machine"].get("load_average_at_end", "?"))
             for t, d in docs.items()]
    targets, misses = targets_section(docs)
    has_analysis = os.path.exists(os.path.join(out, "analysis.md"))
    md = []
    md.append("# Benchmarks: casadyn beside Pinocchio, KDL, PyBullet and urdf2casadi\n")
    md.append("Written by `%s` from `build/casadyn-bench` runs; the raw results (the "
              "`casadyn-bench --json` format) are in [results/](results/). A benchmark is not a "
              "test: CI runs only `bench_smoke`.\n" % command)
    md.append(NEWER)
    md.append("## Machine\n")
    md.append("- CPU: %s, %s cores (a KVM guest), shared with other engineers' builds and "
              "tests during the run: **timings are noisy** (load averages at the end of each "
              "robot's run: %s). Ratios within one run are what to read; absolute times are "
              "context only." % (m.get("cpu_model", "?"), m.get("cores", "?"), "; ".join(loads)))
    md.append("- casadyn and the workers: %s, flags `%s`; generated code: `%s`, casadyn "
              "generate's default flags (`-O3`; `-O1` above 10 000 instructions, `-O0` above "
              "400 000 (150 000 before issue 9); per function in the JSON's `generated_code_cflags`)." % (
                  m.get("compiler", "?"), m.get("cxx_flags", "?").strip(),
                  m.get("generated_code_compiler", "?")))
    versions = dict(m.get("library_versions", {}))
    versions.pop("urdf2casadi_cflags", None)
    md.append("- Libraries: " + ", ".join("%s %s" % (k, v) for k, v in sorted(versions.items())) + ".\n")
    md.append("## Method\n")
    md.append(
        "- Inputs: q within the joint limits (angles clipped to [-π, π], floating-base position in "
        "[-1, 1], unit quaternions), v, a, τ uniform in [-1, 1], fixed seed; %s distinct samples "
        "cycled; one warm-up pass, then timed passes over all samples (20, or fewer — at least 3 — "
        "where a measurement would exceed %s s: the CasADi VM on large derivatives); the median "
        "per-call time over the passes. Each library draws its own samples from the same "
        "distribution (timings do not depend on the values)." % (
            any_doc["results"][0]["samples"] if any_doc else "?", "--max-seconds"))
    md.append("- `casadyn-compiled`: `lib<robot>.so` from `casadyn::generate`, called through "
              "dlopen/dlsym with CasADi's C API and preallocated work arrays (one checkout). "
              "`casadyn-casadi-vm`: the same `casadi::Function` (from its `.casadi` file) on "
              "CasADi's virtual machine through its low-level call with preallocated work. "
              "`casadyn-numeric`: the templated algorithms on `double`.")
    md.append("- `pinocchio` (worker `casadyn-bench-pinocchio`, Pinocchio only in that process): "
              "`rnea`, `aba`, `crba` (upper triangle), `computeGeneralizedGravity`, "
              "`nonLinearEffects` as `coriolis` (C v + g: one RNEA pass, as casadyn's C v), "
              "`computeCoriolisMatrix`, `computeRNEADerivatives`, `computeABADerivatives`. "
              "Pinocchio's derivatives are with respect to the tangent space (nv columns), and so "
              "are casadyn's `_derivatives` (analytical where smaller: "
              "[derivatives.md](derivatives.md)).")
    md.append("- `kdl` (worker `casadyn-bench-kdl`): `ChainIdSolver_RNE`, `ChainDynParam` (M, "
              "C v, g); serial chains only, no floating base.")
    md.append("- `pybullet` and `casadyn-compiled-python`: PyBullet's `calculateInverseDynamics` "
              "and `calculateMassMatrix` through Python as in the paper, beside casadyn's compiled "
              "functions through `casadi.external` (Python call cost on both sides; CasADi's "
              "Python call costs several µs by itself). Fixed base only.")
    md.append("- `urdf2casadi-compiled`: urdf2casadi's SX functions (`jit` off), saved as "
              "`.casadi`, compiled by `casadyn-bench --time-casadi` with casadyn's generate flags "
              "(same optimisation levels by instruction count) and called like ours. Serial chains, "
              "fixed base. Derivatives: one dense `jacobian` per input.")
    md.append("- `adam-compiled` (worker `bench/workers/bench_adam.py` in `.venv-adam`): adam's CasADi "
              "functions (BODY_FIXED representation, Pinocchio's free-flyer convention) wrapped to "
              "casadyn's inputs (H built from q's quaternion), checked against Pinocchio, compiled "
              "and called like urdf2casadi's: M, C v, g, ABA (floating base only), CoM (floating "
              "base only). Where adam fails on a robot, the error is in `skipped`. Instruction "
              "counts and sizes: [peers.md](peers.md).")
    md.append("- `pinocchio-casadi` (worker `bench/workers/bench_pinocchio_casadi.py` with "
              "`build/casadyn-bench-pinocchio-casadi`): Pinocchio's own `rnea`, `aba`, `crba`, "
              "`computeRNEADerivatives`, `computeABADerivatives` instantiated on `casadi::SX` "
              "(Pinocchio's free flyer: casadyn's q and v), CSE on, checked against Pinocchio's "
              "numeric values, compiled and called like urdf2casadi's. A function that differs "
              "from Pinocchio is in `skipped`, untimed. Sizes: [peers.md](peers.md).")
    md.append("- `pinocchio-cppadcg`, `pinocchio-cppadcg-ofast` (worker "
              "`build/casadyn-bench-pinocchio-cppadcg`): Pinocchio's code generation, "
              "`CodeGenRNEA`, `CodeGenABA`, `CodeGenCRBA` (upper triangle), "
              "`CodeGenRNEADerivatives`, `CodeGenABADerivatives` on CppADCodeGen, compiled by gcc "
              "with the flags casadyn compiled the same function with (`pinocchio-cppadcg`) or "
              "with Pinocchio's own default `-Ofast` (`-ofast`), checked against Pinocchio's "
              "numeric values and called through CppADCodeGen's `ForwardZero`. A function that "
              "differs is in `skipped`, untimed; built only when asked "
              "(`CASADYN_BENCH_PINOCCHIO_CPPADCG=ON ./setup.sh`: all five functions). Instruction "
              "counts: [peers.md](peers.md).\n")
    md.append("Accuracy against the peers (the paper's Table I) is in "
              "[../accuracy.md](../accuracy.md); operation counts beside urdf2casadi (Tables II "
              "and IV) in [../expression_size.md](../expression_size.md).\n")
    md.append("## Targets, ratios from this run\n")
    md.append("Pinocchio time / casadyn compiled time from the medians (✓: at least the goal: 3× "
              "for the dynamics, 2× for the derivatives); in brackets the same ratio from the "
              "fastest pass of each, less sensitive to the load of the machine:\n")
    md.append(targets)
    md.append("")
    if misses:
        md.append("Missed in this run:\n")
        md.extend("- " + s for s in misses)
        md.append("")
    if has_analysis:
        md.append("Why each miss happens, with profiles and expression sizes: "
                  "[analysis.md](analysis.md).\n")
    md.append("## Evaluation times (Fig. 1, Table III)\n")
    md.append("![timing](timing.png)\n")
    md.append("Median ns per call; in brackets the speed-up over Pinocchio (Pinocchio time / "
              "this time).\n")
    for tag, label, urdf, floating, _ in ROBOTS:
        if tag in docs:
            d = docs[tag]
            md.append("### %s\n" % label)
            md.append("`%s`%s, nq = %d, nv = %d.\n" % (os.path.relpath(d["urdf"], ROOT) if
                                                     os.path.isabs(d["urdf"]) else d["urdf"],
                                                     " with `--floating`" if floating else "",
                                                     d["nq"], d["nv"]))
            md.append(robot_table(d) + "\n")
            skipped = d["machine"].get("skipped", {})
            if skipped:
                md.append("Not timed: " + "; ".join("%s (%s)" % kv for kv in skipped.items()) + ".\n")
    md.append("## Dynamics against derivatives (Fig. 3)\n")
    md.append("![derivatives](derivatives.png)\n")
    md.append(derivative_section(docs) + "\n")
    if data:
        md.append("## Scaling over 1..60 DOF chains (Fig. 2)\n")
        md.append("`build/models/chains/chain_<N>dof.urdf` (tools/generate_chains.py: mixed "
                  "axes). casadyn compiled at every N, every library at N ∈ {%s}. Least-squares "
                  "line t = intercept + slope · N over the measured points:\n" %
                  ", ".join(map(str, KEY_N)))
        md.append("![scaling](scaling.png)\n")
        md.append(sweep_section(data) + "\n")
        md.append("M has N² entries (CRBA is O(N²) on a chain): it is not expected to be "
                  "linear. A linear fit with R² near 1 for ID, FD (ABA), G and C is the "
                  "linear-growth target; [analysis.md](analysis.md) says why casadyn compiled "
                  "falls short of it (code size past the instruction cache, and the optimisation "
                  "level dropping to -O1 above 10 000 instructions).\n")
        md.append(code_size_section() + "\n")
    with open(os.path.join(out, "README.md"), "w") as fh:
        fh.write("\n".join(md))
    print("wrote", os.path.join(out, "README.md"))


# The pages measured after the last full run, by topic (kept in the page when it is rewritten).
NEWER = ("Measured on their own pages: the tangent-space analytical derivatives "
         "([derivatives.md](derivatives.md)) and the solve kernels "
         "([derivatives-kernel.md](derivatives-kernel.md)); the peers Pinocchio on CasADi, "
         "Pinocchio's CppADCodeGen and adam ([peers.md](peers.md)); the C compilers "
         "([compilers.md](compilers.md)); the cost per node from 1 to 60 DOF "
         "([large_models.md](large_models.md)); optimal control through IPOPT on every "
         "route ([ocp.md](ocp.md)) and the sizes of the derivative symbols "
         "([derivative_symbols.md](derivative_symbols.md)). Where this page's tables (the casadyn "
         "version under Machine) disagree with those, those pages hold.\n\n"
         "The dynamics and derivatives against Pinocchio by instructions per call on 28 robots "
         "of example-robot-data and on the sweep's trees and chains ([robots.md](robots.md), "
         "`bench/runners/bench_robots.py`), and the generated code's target clones against its "
         "generic body ([target_clones.md](target_clones.md)).\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "benchmarks"))
    ap.add_argument("--samples", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=20)
    ap.add_argument("--max-seconds", type=float, default=3.0)
    ap.add_argument("--only", choices=["robots", "sweep"])
    ap.add_argument("--robots", default="", help="comma-separated tags (default: all)")
    ap.add_argument("--render-only", action="store_true")
    ap.add_argument("--quick", action="store_true")
    args = ap.parse_args()
    if args.quick:
        args.samples, args.repeats, args.max_seconds = 50, 3, 0.5
    results = os.path.join(args.out, "results")
    os.makedirs(results, exist_ok=True)
    command = "bench/runners/run_benchmarks.py"
    if not args.render_only:
        wanted = [t for t in args.robots.split(",") if t]
        if args.only in (None, "robots"):
            for tag, label, urdf, floating, functions in ROBOTS:
                if wanted and tag not in wanted:
                    continue
                run_bench(os.path.join(ROOT, urdf), floating, os.path.join(results, tag + ".json"),
                          args, functions)
        if args.only in (None, "sweep"):
            ns = KEY_N if args.quick else range(1, 61)
            for n in ns:
                urdf = os.path.join(CHAINS, "chain_%ddof.urdf" % n)
                key = n in KEY_N
                run_bench(urdf, False, os.path.join(results, "chain_%ddof.json" % n), args,
                          SWEEP_FUNCTIONS, None if key else ["casadyn-compiled"],
                          repeats=None if key else min(args.repeats, 10))
    render(args.out, command)


if __name__ == "__main__":
    main()

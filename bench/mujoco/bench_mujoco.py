#!/usr/bin/env python3
"""casadyn's compiled inverse dynamics, mass matrix and forward dynamics beside MuJoCo's, both
from C++ (casadyn-bench-mujoco), on gymnasium's humanoid, ant and half_cheetah: median ns per
call, instructions per call (valgrind's callgrind, as bench/runners/bench_callgrind.py counts them),
written as JSON and as a markdown page.

    .venv/bin/python bench/mujoco/bench_mujoco.py [--out docs/benchmarks/results/mujoco.json]
        [--render docs/benchmarks/mujoco.md] [--models LIST] [--march LIST] [--samples 1000]
        [--repeats 20] [--runs 5] [--callgrind-samples 20] [--extra 5] [--no-callgrind]
        [--render-only] [--casadyn BIN] [--bench BIN] [--work DIR]

Each model is generated (casadyn generate --dense: the mass matrix with every entry, as
mj_fullM writes it) into a scratch folder, once with casadyn generate's default flags and once
per --march (default x86-64-v3, context only: the targets are read on the default build, which
runs on any x86-64); casadyn-bench-mujoco checks every function against MuJoCo at every sample
(relative error <= 1e-9, else it is not timed and this script exits 1) and times both sides in
one process, --runs times (the median of the runs' medians). Instruction counts:
bench_callgrind.per_call_by_function (per_call's two runs under callgrind with 1 and 1 + extra
timed passes, the difference over extra * samples calls, per function) of casadyn-bench-mujoco
with one function and one library; the harness alone is its "empty" library (the same timing
loop and input pointers, no call), counted the same way and subtracted from both sides. Code
size and floating-point share of each generated function: objdump of the library.
"""
import argparse
import datetime
import json
import os
import re
import shlex
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "bench", "runners"))
# the callgrind method of the other peers, per function
from bench_callgrind import per_call_by_function  # noqa: E402

FUNCTIONS = ["inverse_dynamics", "mass_matrix", "forward_dynamics"]
LABEL = {"inverse_dynamics": "ID", "mass_matrix": "M", "forward_dynamics": "FD"}
TARGET = 3.0


def default_models():
    import gymnasium
    assets = os.path.join(os.path.dirname(gymnasium.__file__), "envs", "mujoco", "assets")
    return [os.path.join(assets, n + ".xml") for n in ("humanoid", "ant", "half_cheetah")]


def cpu_model():
    with open("/proc/cpuinfo") as fh:
        for line in fh:
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    return "unknown"


def libmujoco_uses_avx():
    """Whether the wheel's libmujoco has 256-bit (ymm) instructions: how it was compiled."""
    import mujoco
    d = os.path.dirname(mujoco.__file__)
    libs = [os.path.join(d, n) for n in os.listdir(d) if n.startswith("libmujoco.so")]
    try:
        out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", libs[0]],
                             capture_output=True, text=True, check=True).stdout
    except (OSError, IndexError, subprocess.CalledProcessError):
        return None
    return "%ymm" in out


def l1_instruction_cache():
    """The L1 instruction cache of CPU 0 in bytes (sysfs), or None."""
    base = "/sys/devices/system/cpu/cpu0/cache"
    for index in sorted(os.listdir(base)) if os.path.isdir(base) else []:
        try:
            with open(os.path.join(base, index, "level")) as fh:
                level = fh.read().strip()
            with open(os.path.join(base, index, "type")) as fh:
                kind = fh.read().strip()
            with open(os.path.join(base, index, "size")) as fh:
                size = fh.read().strip()
        except OSError:
            continue
        if level == "1" and kind == "Instruction":
            return int(size.rstrip("K")) * 1024 if size.endswith("K") else int(size)
    return None


def is_floating_point(mnemonic):
    """An SSE/AVX floating-point instruction: scalar or packed double/single, moves included."""
    return mnemonic.endswith(("sd", "pd", "ss", "ps")) or mnemonic in ("movq", "pxor", "vpxor") \
        or mnemonic.startswith(("vfm", "vfnm"))


def code_stats(library, names):
    """Per generated function, its machine code (the exported symbol and the local <name>_f<N>
    body GCC may have split off, objdump -d): {name: {"code_bytes", "code_instructions",
    "fp_share" (the floating-point instructions' share)}}."""
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", library], capture_output=True,
                         text=True).stdout
    stats = {n: {"code_bytes": 0, "code_instructions": 0, "fp": 0} for n in names}
    current, start, last = None, 0, 0

    def close():
        if current:
            stats[current]["code_bytes"] += last - start
    for line in out.splitlines():
        head = re.match(r"^([0-9a-f]+) <([^>]+)>:$", line)
        if head:
            close()
            symbol = head.group(2)
            current = next((n for n in names if re.match(re.escape(n) + r"(_f\d|$)", symbol)),
                           None)
            start = last = int(head.group(1), 16)
            continue
        insn = re.match(r"^\s+([0-9a-f]+):\s+(\S+)", line)
        if current and insn:
            last = int(insn.group(1), 16) + 1  # (the last instruction's length is not shown)
            stats[current]["code_instructions"] += 1
            stats[current]["fp"] += is_floating_point(insn.group(2))
    close()
    for s in stats.values():
        s["fp_share"] = s.pop("fp") / s["code_instructions"] if s["code_instructions"] else None
    return stats


def json_lines(text):
    return [json.loads(line) for line in text.splitlines() if line.startswith("{")]


def generate(args, mjcf, march):
    tag = os.path.splitext(os.path.basename(mjcf))[0] + ("-" + march if march else "")
    out = os.path.join(args.work, tag)
    cmd = [args.casadyn, "generate", mjcf, "--out", out, "--functions", ",".join(FUNCTIONS),
           "--no-derivative-symbols", "--dense"] + (["--march", march] if march else [])
    t0 = time.time()
    subprocess.run(cmd, check=True, capture_output=True, text=True)
    with open(os.path.join(out, "manifest.json")) as fh:
        manifest = json.load(fh)
    return out, manifest, time.time() - t0


def run_bench(args, mjcf, folder):
    cmd = [args.bench, mjcf, folder, "--samples", str(args.samples), "--repeats",
           str(args.repeats)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    return r.returncode, json_lines(r.stdout), r.stderr


def measure_model(args, mjcf):
    """Everything of one model: the checks, times, instruction counts and sizes."""
    doc = {"mjcf": mjcf, "variants": {}}
    failed = False
    for march in [""] + args.march:
        folder, manifest, generate_s = generate(args, mjcf, march)
        load = os.getloadavg()
        runs = [run_bench(args, mjcf, folder) for _ in range(args.runs)]
        rc, lines, stderr = max(runs, key=lambda r: r[0])  # a failed run if there is one
        header = lines[0] if lines else {}
        doc.update({k: header.get(k) for k in ("model", "nq", "nv", "mujoco_version", "note",
                                               "bench_compiler", "bench_flags")})
        doc["casadyn_version"] = manifest.get("casadyn_version")
        checks = {x["function"]: x for x in lines if "check" in x}
        times = {}  # the median of the runs' medians, the fastest pass of all
        for _, run, _ in runs:
            for x in run:
                if "median_ns" in x:
                    times.setdefault((x["function"], x["library"]), []).append(x)
        times = {k: dict(v[0], median_ns=statistics.median(y["median_ns"] for y in v),
                         min_ns=min(y["min_ns"] for y in v), runs=len(v))
                 for k, v in times.items()}
        if rc != 0:
            failed = True
            print("casadyn-bench-mujoco failed (%d) on %s: %s" % (rc, folder, stderr[-2000:]),
                  file=sys.stderr)
        variant = {"march": march, "generate_s": generate_s, "load_average": load,
                   "load_average_after": os.getloadavg(), "compiler": manifest.get("compiler"),
                   "checks": checks, "results": list(times.values()), "functions": {}}
        code = code_stats(os.path.join(folder, manifest["library"]),
                          [f["symbol"] for f in manifest["functions"]])
        for f in manifest["functions"]:
            variant["functions"][f["name"]] = {k: f.get(k) for k in
                                               ("n_instructions", "n_nodes", "cflags")}
            variant["functions"][f["name"]].update(code[f["symbol"]])
        if not args.no_callgrind:
            cg, profiles = {}, {}
            base = [args.bench, mjcf, folder]
            for f in FUNCTIONS:
                if checks.get(f, {}).get("check") != "passed":
                    continue
                libs = ["casadyn-compiled"]
                if not march:  # MuJoCo's counts do not depend on casadyn's flags
                    libs += ["mujoco"] + (["mujoco-minimal"] if f == "forward_dynamics" else [])
                for lib in libs:
                    key = "%s/%s" % (f, lib)
                    cg[key], profiles[key] = count(base + ["--functions", f, "--libraries", lib],
                                                   args.callgrind_samples, args.extra)
                    print("  %s %s %s: %.0f instructions per call" % (
                        doc.get("model"), f, lib + (" -march=" + march if march else ""),
                        cg[key]), flush=True)
            if not march:  # 20 times the passes: a run's total varies by a few thousand
                cg["empty"], profiles["empty"] = count(
                    base + ["--functions", "empty", "--libraries", "empty"],
                    args.callgrind_samples, 20 * args.extra)
            variant["instructions"] = cg
            variant["profiles"] = profiles
        doc["variants"][march or "default"] = variant
    return doc, failed


def short_name(entry):
    """callgrind_annotate's "file:function [object]" as "function (object)", without the
    argument list and the object's path and version."""
    m = re.match(r"^(?:\?\?\?|[^: ]*\.[A-Za-z]+):(.*?)(?: \[(.*)\])?$", entry)
    function, obj = (m.group(1), m.group(2) or "") if m else (entry, "")
    function = function.replace("(anonymous namespace)::", "")
    while re.search(r"<[^<>]*>", function):  # template arguments, innermost first
        function = re.sub(r"<[^<>]*>", "", function)
    words = function.split("(")[0].split()  # no arguments, no return type
    function = words[-1] if words else function  # ("(below main)" stays)
    function = re.sub(r"\.(constprop|isra|part|cold)\.\d+", "", function)
    obj = os.path.basename(obj).split(".so")[0]
    if not obj and function.startswith("__") and "_fma" in function:
        obj = "libm"  # inlined fenv helpers callgrind names by their header
    return "%s (%s)" % (function, obj) if obj else function


def count(cmd, samples, extra, keep=8):
    """Instructions per call of cmd and the `keep` functions with the most of them."""
    per = {}
    for entry, x in per_call_by_function(cmd, samples, extra).items():
        name = short_name(entry)
        per[name] = per.get(name, 0) + x
    top = sorted(per.items(), key=lambda kv: -kv[1])[:keep]
    return sum(per.values()), [[name, x] for name, x in top]


def rows(doc):
    """Per function: times, ratio, instruction counts (the harness subtracted) and sizes."""
    d = doc["variants"]["default"]
    t = {(x["function"], x["library"]): x["median_ns"] for x in d["results"]}
    tmin = {(x["function"], x["library"]): x["min_ns"] for x in d["results"]}
    cg = d.get("instructions", {})
    harness = cg.get("empty")
    out = []
    for f in FUNCTIONS:
        r = {"function": f, "check": d["checks"].get(f, {}).get("check"),
             "max_relative_error": d["checks"].get(f, {}).get("max_relative_error"),
             **d["functions"].get(f, {})}
        c, m = t.get((f, "casadyn-compiled")), t.get((f, "mujoco"))
        r.update(casadyn_ns=c, mujoco_ns=m, ratio=m / c if c and m else None,
                 mujoco_minimal_ns=t.get((f, "mujoco-minimal")))
        cmin, mmin = tmin.get((f, "casadyn-compiled")), tmin.get((f, "mujoco"))
        r["ratio_of_fastest"] = mmin / cmin if cmin and mmin else None
        if r["mujoco_minimal_ns"] and c:
            r["ratio_minimal"] = r["mujoco_minimal_ns"] / c

        def net(key):
            x = cg.get(key)
            return None if x is None or harness is None else x - harness
        r.update(casadyn_instructions=net(f + "/casadyn-compiled"),
                 mujoco_instructions=net(f + "/mujoco"),
                 mujoco_minimal_instructions=net(f + "/mujoco-minimal"))
        if r["casadyn_instructions"] and r["mujoco_instructions"]:
            r["instruction_ratio"] = r["mujoco_instructions"] / r["casadyn_instructions"]
        for march, v in doc["variants"].items():
            if march == "default":
                continue
            tv = {(x["function"], x["library"]): x["median_ns"] for x in v["results"]}
            cv, mv = tv.get((f, "casadyn-compiled")), tv.get((f, "mujoco"))
            x = v.get("instructions", {}).get(f + "/casadyn-compiled")
            r.setdefault("march", {})[march] = {
                "casadyn_ns": cv, "mujoco_ns": mv, "ratio": mv / cv if cv and mv else None,
                "casadyn_instructions": None if x is None or harness is None else x - harness,
                "cflags": v["functions"].get(f, {}).get("cflags")}
        out.append(r)
    return out


def fmt(x, spec="%.0f"):
    return "–" if x is None else spec % x


def kb(n):
    return "–" if n is None else "%.1f kB" % (n / 1024)


def share_range(rs):
    shares = [r["fp_share"] for r in rs if r.get("fp_share") is not None]
    return "%.0f–%.0f %%" % (100 * min(shares), 100 * max(shares)) if shares else "?"


def render(result, path):
    md = ["# casadyn beside MuJoCo, both from C++\n"]
    md.append("Written by `%s` on %s; the raw results are in [results/mujoco.json]"
              "(results/mujoco.json). A benchmark, not a test: ctest runs only the smoke test "
              "`bench_smoke_mujoco` (a few samples of inverted_pendulum.xml).\n"
              % (result["command"], result["date"]))
    m = result["machine"]
    models = result["models"]
    any_model = models[0] if models else {}
    md.append("## Machine\n")
    md.append("- CPU: %s, %d cores (a KVM guest) shared with other engineers' builds and tests: "
              "**timings are noisy**; ratios within one run are what to read. Load average "
              "(1, 5, 15 min; `os.getloadavg()`) when each model's timing run started: %s." % (
                  m["cpu_model"], m["cores"], "; ".join(
                      "%s %s" % (x.get("model"), " ".join("%.2f" % a for a in
                                                          x["variants"]["default"]["load_average"]))
                      for x in models)))
    md.append("- MuJoCo %s (the `mujoco` wheel's `libmujoco`, its own build%s), casadyn %s; "
              "casadyn-bench-mujoco: %s, `%s`." % (
                  any_model.get("mujoco_version"),
                  {True: ", with AVX (256-bit ymm) instructions", False: ", no AVX",
                   None: ""}[m.get("libmujoco_avx")], any_model.get("casadyn_version"),
                  any_model.get("bench_compiler"), (any_model.get("bench_flags") or "").strip()))
    compilers = {x["variants"]["default"]["compiler"] for x in models}
    md.append("- Generated code: `%s`, casadyn generate's default flags for each function (from "
              "the manifest, in the tables); the `-march` column adds `--march` to every "
              "function (that library then runs only on such CPUs).\n"
              % ", ".join(sorted(compilers)))
    md.append("## Method\n")
    md.append("- Both sides compute the same thing, MuJoCo's model with `mjDSBL_CONSTRAINT`, "
              "`CONTACT`, `ACTUATION`, `SPRING`, `DAMPER` set and `density` = `viscosity` = 0: "
              "q = qpos, v = qvel. MuJoCo's paths from qpos, qvel and qacc (or qfrc_applied) "
              "copied into its `mjData` (the copies are part of its time):")
    md.append("  - ID: `mj_kinematics`, `mj_comPos`, `mj_comVel`, `mj_rne(flg_acc=1)`, plus "
              "armature × qacc (what `mj_inverse` adds: `mj_rne` leaves the armature out); "
              "checked against `mj_inverse`'s `qfrc_inverse`.")
    md.append("  - M: `mj_kinematics`, `mj_comPos`, `mj_crb`, `mj_fullM` (dense nv × nv, "
              "armature included); casadyn's `mass_matrix` generated with `--dense` writes the "
              "same nv² entries (without it, only the structural nonzeros).")
    md.append("  - FD: `mj_forward` with `qfrc_applied` = τ. Beside it, *MuJoCo minimal*: the "
              "smooth dynamics alone (`mj_kinematics`, `mj_comPos`, `mj_crb`, `mj_factorM`, "
              "`mj_comVel`, `mj_rne(flg_acc=0)`, `mj_solveM`), what `mj_forward` cannot skip "
              "for this answer; context, the target is read on `mj_forward`.")
    md.append("  - `mj_kinematics` also places every geom and site (in `mj_local2GlobalQuat`'s "
              "count below, with the bodies' inertial frames the dynamics need), which the "
              "dynamics do not need and MuJoCo's API cannot skip.")
    md.append("- casadyn: `lib<model>.so` of `casadyn generate MODEL.xml --functions %s "
              "--no-derivative-symbols --dense`, called through dlopen with CasADi's C API and "
              "preallocated work (bench/compiled.hpp)." % ",".join(FUNCTIONS))
    md.append("- Inputs: %d samples, fixed seed: qpos0 + [-1, 1] on each hinge, slide and free "
              "joint position, unit quaternions (normalised Gaussian) for ball and free joints, "
              "qvel, qacc, τ in [-1, 1]. Every sample is checked before timing: casadyn against "
              "each MuJoCo path and each path against MuJoCo's own answer, max |x − x_ref| / "
              "(1 + max |x_ref|) ≤ 1e-9 (the largest error of each is in the JSON)."
              % result["samples"])
    md.append("- Time: bench/timing.hpp's loop, one warm-up pass over the samples, then %d timed "
              "passes; the median per-call time of the passes, both libraries in one process, "
              "one after the other; the process run %d times, the median of the runs' medians "
              "(the fastest pass: the fastest of all runs)." % (result["repeats"],
                                                                 result.get("runs", 1)))
    md.append("- Instructions per call: callgrind (`bench/runners/bench_callgrind.py`'s "
              "`per_call_by_function`, its `per_call` for each function: runs with 1 and 1 + %d "
              "timed passes over %d samples, the difference over the extra calls, so that "
              "loading, checking and sampling cancel). The harness (the "
              "timing loop, the input pointers and returning one output) is the executable's "
              "`empty` library counted the same way (with 20 times the extra passes: a run's total "
              "varies by a few thousand instructions from run to run; %s instructions per call) "
              "and subtracted from both sides' counts." % (result["callgrind"]["extra"],
                                            result["callgrind"]["samples"],
                                            " / ".join("%s %s" % (x.get("model"), fmt(
                                                x["variants"]["default"].get("instructions", {})
                                                .get("empty"), "%.1f")) for x in models)))
    md.append("")
    md.append("## Results\n")
    md.append("Median ns per call; ratio = MuJoCo time / casadyn time (target ≥ %.0f×), in "
              "brackets the same ratio of the fastest pass of each (less sensitive to the load "
              "of the machine); instructions per call without the harness.\n" % TARGET)
    md.append("| model | function | casadyn ns | MuJoCo ns | ratio | casadyn instr. | "
              "MuJoCo instr. | instr. ratio | CasADi instructions (n_instructions) | "
              "casadyn code | casadyn flags |")
    md.append("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    misses = []
    for x in models:
        for r in x["rows"]:
            ok = r["ratio"] is not None and r["ratio"] >= TARGET
            if not ok:
                misses.append((x, r))
            md.append("| %s (nq %d, nv %d) | %s | %s | %s | %s %s | %s | %s | %s | %s | %s | `%s` |"
                      % (x["model"], x["nq"], x["nv"], LABEL[r["function"]], fmt(r["casadyn_ns"]),
                         fmt(r["mujoco_ns"]), fmt(r["ratio"], "%.2f×"),
                         ("✓" if ok else "✗")
                         + " (%s)" % fmt(r.get("ratio_of_fastest"), "%.2f×"),
                         fmt(r["casadyn_instructions"]), fmt(r["mujoco_instructions"]),
                         fmt(r.get("instruction_ratio"), "%.2f×"),
                         fmt(r.get("n_instructions"), "%d"), kb(r.get("code_bytes")),
                         r.get("cflags")))
    md.append("")
    md.append("FD against MuJoCo's smooth dynamics alone (*MuJoCo minimal*), and casadyn with "
              "`--march` (MuJoCo's time from the same run):\n")
    marches = sorted({k for x in models for r in x["rows"] for k in r.get("march", {})})
    md.append("| model | function | MuJoCo minimal ns | minimal instr. | "
              "ratio (minimal / casadyn) |"
              + "".join(" casadyn -march=%s ns | ratio | instr. |" % a for a in marches))
    md.append("|---|---|---:|---:|---:|" + "---:|---:|---:|" * len(marches))
    for x in models:
        for r in x["rows"]:
            cells = ""
            for a in marches:
                v = r.get("march", {}).get(a, {})
                cells += " %s | %s | %s |" % (fmt(v.get("casadyn_ns")),
                                              fmt(v.get("ratio"), "%.2f×"),
                                              fmt(v.get("casadyn_instructions")))
            md.append("| %s | %s | %s | %s | %s |%s" % (
                x["model"], LABEL[r["function"]], fmt(r.get("mujoco_minimal_ns")),
                fmt(r.get("mujoco_minimal_instructions")), fmt(r.get("ratio_minimal"), "%.2f×"),
                cells))
    md.append("")
    md.append(profile_section(models))
    md.append("## Target\n")
    total = sum(len(x["rows"]) for x in models)
    if not misses:
        md.append("Met: at least %.0f× on every model and function.\n" % TARGET)
    else:
        md.append("Missed on %d of %d (met on %d). By how much, and what the counts say:\n" % (
            len(misses), total, total - len(misses)))
        l1i = m.get("l1_instruction_cache")
        for x, r in misses:
            if r["ratio"] is None:
                md.append("- %s %s: not timed (check %s)." % (x["model"], LABEL[r["function"]],
                                                              r["check"]))
                continue
            why = ""
            ci, mi = r["casadyn_instructions"], r["mujoco_instructions"]
            if ci and mi:
                why = ("; casadyn executes %.0f instructions per call (%.2f per CasADi "
                       "instruction), MuJoCo %.0f (%.2f× more) but retires them faster: %.1f "
                       "instructions per ns against casadyn's %.1f" % (
                           ci, ci / r["n_instructions"], mi, mi / ci, mi / r["mujoco_ns"],
                           ci / r["casadyn_ns"]))
            if l1i and r.get("code_bytes"):
                why += "; its machine code, %s, is %s the %s L1 instruction cache" % (
                    kb(r["code_bytes"]), "larger than" if r["code_bytes"] > l1i else "within",
                    kb(l1i))
            md.append("- %s %s: %.2f× (%.0f %% short of %.0f×: casadyn would need %.0f ns "
                      "instead of %.0f)%s." % (
                          x["model"], LABEL[r["function"]], r["ratio"],
                          100 * (1 - r["ratio"] / TARGET), TARGET, r["mujoco_ns"] / TARGET,
                          r["casadyn_ns"], why))
        md.append("")
    md.append(why_section(models, m.get("l1_instruction_cache")))
    with open(path, "w") as fh:
        fh.write("\n".join(md) + "\n")


def profile_section(models, keep=4):
    """Where each side's instructions go: the functions with the most, per call (callgrind's
    own instructions of each function, the same two runs as the counts)."""
    if not any(x["variants"]["default"].get("profiles") for x in models):
        return ""

    def cell(entries):
        return ", ".join("%s %.0f" % (name.replace(" (libmujoco)", ""), n)
                         for name, n in entries[:keep]) if entries else "–"
    md = ["## Where the instructions go\n",
          "Per call, the %d functions with the most of their own instructions (callgrind's "
          "exclusive counts, the same runs as the totals; the harness's few are among them; "
          "MuJoCo's own functions unmarked):\n" % keep,
          "| model | function | casadyn | MuJoCo |", "|---|---|---|---|"]
    for x in models:
        p = x["variants"]["default"].get("profiles", {})
        for f in FUNCTIONS:
            md.append("| %s | %s | %s | %s |" % (x["model"], LABEL[f],
                                                 cell(p.get(f + "/casadyn-compiled")),
                                                 cell(p.get(f + "/mujoco"))))
    return "\n".join(md) + "\n"


def why_section(models, l1i):
    """The reading of the counts, from the rows: instruction ratios against time ratios, the
    rate each side retires instructions at, and the code size against the L1 instruction
    cache."""
    rs = [(x, r) for x in models for r in x["rows"]
          if r.get("ratio") and r.get("casadyn_instructions") and r.get("mujoco_instructions")]
    if not rs:
        return ""

    def rate(group, side):
        return "%.1f to %.1f" % (min(r[side + "_instructions"] / r[side + "_ns"] for _, r in group),
                                 max(r[side + "_instructions"] / r[side + "_ns"] for _, r in group))
    lines = ["## Why, from the counts\n"]
    ir = [r["instruction_ratio"] for _, r in rs]
    below = sum(r["ratio"] < r["instruction_ratio"] for _, r in rs)
    lines.append(
        "- casadyn executes %.1f× to %.1f× fewer instructions than MuJoCo; the time ratio is "
        "below the instruction ratio on %d of %d. MuJoCo retires %s instructions per ns, "
        "casadyn %s. casadyn's generated code is %s floating-point instructions (SSE2 "
        "loads, stores and arithmetic on its work array, objdump of each function); "
        "MuJoCo's are loops over bodies and dofs whose "
        "index, address and loop-counter arithmetic the core can run beside the floating "
        "point (a reading of the rates, not a measurement of MuJoCo's instruction mix)." % (
            min(ir), max(ir), below, len(rs), rate(rs, "mujoco"), rate(rs, "casadyn"),
            share_range([r for _, r in rs])))
    if l1i:
        big = [(x, r) for x, r in rs if (r.get("code_bytes") or 0) > l1i]
        small = [(x, r) for x, r in rs if 0 < (r.get("code_bytes") or 0) <= l1i]
        if big:
            lines.append(
                "- Code size: straight-line code runs once per call, so code larger than the "
                "%s L1 instruction cache cannot stay in it from one call to the next (the "
                "knee [large_models.md](large_models.md) measured, with callgrind's cache "
                "simulation, at a 64 KiB one). Larger than it: %s (casadyn %s "
                "instructions per ns)%s. The target is missed on %d of those %d and on %d of "
                "the %d that fit." % (
                    kb(l1i), ", ".join("%s %s %s" % (x["model"], LABEL[r["function"]],
                                                     kb(r["code_bytes"])) for x, r in big),
                    rate(big, "casadyn"),
                    ("; within it: casadyn " + rate(small, "casadyn")) if small else "",
                    sum(r["ratio"] < TARGET for _, r in big), len(big),
                    sum(r["ratio"] < TARGET for _, r in small), len(small)))
    libm = []
    for x, r in rs:
        p = x["variants"]["default"].get("profiles", {}).get(r["function"] + "/casadyn-compiled")
        n = sum(c for name, c in p or [] if name.endswith("(libm)"))
        if n:
            libm.append((n, r["casadyn_instructions"]))
    if libm:
        lines.append("- Of casadyn's count, libm's `sincos` (of the hinge angles) is %.0f–%.0f "
                     "%% (the generated code calls it; MuJoCo calls `sin` and `cos`, which are "
                     "in its counts too)." % (100 * min(n / c for n, c in libm),
                                            100 * max(n / c for n, c in libm)))
    for x, r in rs:
        if r["function"] != "forward_dynamics":
            continue
        rows_of = {q["function"]: q for q in x["rows"]}
        n_id = rows_of["inverse_dynamics"].get("n_instructions")
        n_m = rows_of["mass_matrix"].get("n_instructions")
        if n_id and n_m:
            lines.append("- %s FD: %d CasADi instructions (ABA unrolled for this tree) against "
                         "%d for ID and %d for M." % (x["model"], r["n_instructions"], n_id, n_m))
    marches = sorted({k for _, r in rs for k in r.get("march", {})})
    for a in marches:
        met = [(x, r) for x, r in rs if (r["march"].get(a, {}).get("ratio") or 0) >= TARGET]
        lines.append("- With `--march %s` (the wheel's libmujoco has AVX too) the target is met "
                     "on %d of %d." % (a, len(met), len(rs)))
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "benchmarks", "results",
                                                  "mujoco.json"))
    ap.add_argument("--render", default=None, help="write the markdown page here")
    ap.add_argument("--render-only", action="store_true", help="render --out, measure nothing")
    ap.add_argument("--models", default="", help="comma-separated MJCF files (default: "
                    "gymnasium's humanoid, ant, half_cheetah)")
    ap.add_argument("--march", default="x86-64-v3",
                    help="comma-separated --march values, an extra casadyn build each ('': none)")
    ap.add_argument("--samples", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=20)
    ap.add_argument("--runs", type=int, default=5,
                    help="runs of casadyn-bench-mujoco per build (the median of their medians)")
    ap.add_argument("--callgrind-samples", type=int, default=20)
    ap.add_argument("--extra", type=int, default=5)
    ap.add_argument("--no-callgrind", action="store_true")
    ap.add_argument("--casadyn", default=os.path.join(ROOT, "build", "casadyn"))
    ap.add_argument("--bench", default=os.path.join(ROOT, "build", "casadyn-bench-mujoco"))
    ap.add_argument("--work", default="", help="scratch folder (default: a temporary one)")
    args = ap.parse_args()
    if args.render_only:
        with open(args.out) as fh:
            render(json.load(fh), args.render)
        return 0
    args.march = [a for a in args.march.split(",") if a]
    models = [os.path.abspath(p) for p in args.models.split(",") if p] or default_models()
    t0 = time.time()
    with tempfile.TemporaryDirectory(prefix="bench-mujoco-") as tmp:
        args.work = args.work or tmp
        result = {"command": " ".join(shlex.quote(a) for a in ["bench/mujoco/bench_mujoco.py"]
                                      + sys.argv[1:]),
                  "date": datetime.date.today().isoformat(), "samples": args.samples,
                  "repeats": args.repeats, "runs": args.runs, "target": TARGET,
                  "callgrind": None if args.no_callgrind else {
                      "samples": args.callgrind_samples, "extra": args.extra,
                      "method": "callgrind Ir, (runs with 1 + extra passes - runs with 1 pass) / "
                      "(samples * extra), minus the same count of the 'empty' library"},
                  "machine": {"cpu_model": cpu_model(), "cores": os.cpu_count(),
                              "libmujoco_avx": libmujoco_uses_avx(),
                              "l1_instruction_cache": l1_instruction_cache()},
                  "models": []}
        failed = False
        for mjcf in models:
            print("%s ..." % os.path.basename(mjcf), flush=True)
            doc, f = measure_model(args, mjcf)
            failed = failed or f
            doc["rows"] = rows(doc)
            failed = failed or any(r["ratio"] is None for r in doc["rows"])
            result["models"].append(doc)
            for r in doc["rows"]:
                print("  %-18s casadyn %s ns  MuJoCo %s ns  ratio %s" % (
                    r["function"], fmt(r["casadyn_ns"]), fmt(r["mujoco_ns"]),
                    fmt(r["ratio"], "%.2f")), flush=True)
    result["wall_s"] = time.time() - t0
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    with open(args.out, "w") as fh:
        json.dump(result, fh, indent=1)
    if args.render:
        render(result, args.render)
    print("%.0f s; wrote %s%s" % (result["wall_s"], args.out,
                                  " and " + args.render if args.render else ""))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())

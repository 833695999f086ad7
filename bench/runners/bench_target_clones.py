#!/usr/bin/env python3
"""GCC's target clones on casadyn's generated functions (docs/generate.md "Target clones"): per
function, the compile's CPU time and the instructions per call (callgrind) of the generic body
alone and of the library's default, one body for x86-64-v3 (AVX2, FMA) and one for any x86-64
with the CPU choosing at load time; writes docs/benchmarks/target_clones.md.

  .venv/bin/python bench/runners/bench_target_clones.py [--out docs/benchmarks/target_clones.md]

Each robot's functions are generated twice, with --no-target-clones and with the default, at
the compile policy's flags (generate's CPU time, its compiler processes included); the instructions per call are those of bench_compilers.py's harness (random inputs,
1 and 11 calls, the difference) linked against each lib<robot>.so. CPU-heavy: run it alone, outside the tests. The CPU must have AVX2 and FMA for the
clone to run (the page says which CPU)."""
import argparse
import datetime
import json
import os
import pathlib
import platform
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from bench_compilers import HARNESS, instructions_per_call, timed  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[2]
CLI = ROOT / "build" / "casadyn"
ROBOTS = ROOT / ".venv/lib/python3.11/site-packages/cmeel.prefix/share/example-robot-data/robots"
# (tag, model, extra generate flags, functions)
CASES = [
    ("UR5", ROOT / "models/paper/ur5_mod.urdf", [],
     ["inverse_dynamics", "forward_dynamics", "mass_matrix", "inverse_dynamics_derivatives",
      "forward_dynamics_derivatives"]),
    ("Kinova", ROBOTS / "kinova_description/robots/kinova.urdf", [],
     ["inverse_dynamics", "forward_dynamics", "mass_matrix", "coriolis", "gravity"]),
    ("go1 floating", ROBOTS / "go1_description/urdf/go1.urdf", ["--floating"],
     ["inverse_dynamics", "forward_dynamics", "mass_matrix", "coriolis", "gravity",
      "inverse_dynamics_derivatives", "forward_dynamics_derivatives"]),
    ("chain 24 DOF", ROOT / "build/models/chains/chain_24dof.urdf", [],
     ["inverse_dynamics", "inverse_dynamics_derivatives", "forward_dynamics_derivatives"]),
]


def measure(tag, model, flags, functions, tmp):
    """Both kinds of library for the functions: generate's CPU time (building, compiling and
    checking them) and each function's instructions per call, the harness linked against the
    library itself (lib<robot>.so, as a user's program would be)."""
    rows, cpu = {}, {}
    for clones in (False, True):
        key = "clones" if clones else "generic"
        out = tmp / f"{tag.replace(' ', '_')}_{key}"
        cmd = [str(CLI), "generate", str(model), *flags, "--out", str(out), "--functions",
               ",".join(functions), "--no-derivative-symbols"]
        if not clones:
            cmd.append("--no-target-clones")
        cpu[key] = timed(cmd)["cpu_s"]
        manifest = json.loads((out / "manifest.json").read_text())
        library = out / manifest["library"]
        for f in manifest["functions"]:
            exe = out / f"h_{f['symbol']}"
            subprocess.run(["cc", "-O2", f"-DFN={f['symbol']}", "-o", str(exe),
                            str(tmp / "harness.c"), str(library), f"-Wl,-rpath,{out}", "-lm"],
                           check=True)
            row = rows.setdefault(f["name"], {"n_instructions": f["n_instructions"],
                                              "cflags": f["cflags"]})
            row[key] = {"instructions": instructions_per_call(exe, f["symbol"]),
                        "target_clones": f.get("target_clones", "")}
            print(tag, f["name"], key, row[key], flush=True)
    return rows, cpu


def cpu_name():
    for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor() or "?"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", type=pathlib.Path, default=ROOT / "docs/benchmarks/target_clones.md")
    args = p.parse_args()
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip()
    flags = set(pathlib.Path("/proc/cpuinfo").read_text().split())
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        (tmp / "harness.c").write_text(HARNESS)
        for tag, model, extra, functions in CASES:
            results.append((tag, measure(tag, model, extra, functions, tmp)))
    L = ["# Target clones: one body for x86-64-v3 and one for any x86-64\n",
         f"Measured {datetime.date.today().isoformat()}, casadyn {commit}, {cpu_name()} "
         f"({os.cpu_count()} CPUs; AVX2 {'yes' if 'avx2' in flags else 'no'}, FMA "
         f"{'yes' if 'fma' in flags else 'no'}), GCC 12.\n",
         "Written by `bench/runners/bench_target_clones.py`. Each robot's functions generated "
         "twice at the compile policy's flags: with the generic body only "
         "(`--no-target-clones`) and with the default target clones; instructions per call "
         "(callgrind, random inputs, the harness of `bench_compilers.py` linked against "
         "`lib<robot>.so`). On a CPU with AVX2 and FMA the clone runs; elsewhere the generic "
         "body, the first column's code. The second table: `generate`'s CPU time for the "
         "robot's functions (building, compiling, checking).\n",
         "| robot | function | SX instructions | cflags | target clones | generic: instr./call "
         "| clones: instr./call | generic / clones |",
         "|---|---|---:|---|---|---:|---:|---:|"]
    for tag, (rows, cpu) in results:
        for name, r in rows.items():
            g, c = r["generic"], r["clones"]
            L.append(f"| {tag} | `{name}` | {r['n_instructions']} | `{r['cflags']}` | "
                     f"`{c['target_clones'] or '-'}` | {g['instructions']} | "
                     f"{c['instructions']} | {g['instructions'] / c['instructions']:.2f} |")
    L += ["", "| robot | generate CPU s, generic | generate CPU s, clones |", "|---|---:|---:|"]
    for tag, (rows, cpu) in results:
        L.append(f"| {tag} | {cpu['generic']:.1f} | {cpu['clones']:.1f} |")
    args.out.write_text("\n".join(L) + "\n")
    print("wrote", args.out)


if __name__ == "__main__":
    main()

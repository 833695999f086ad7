#!/usr/bin/env python3
"""casadyn's compiled dynamics against Pinocchio on the robots of example-robot-data, by
callgrind instructions per call (bench_callgrind.py, one robot at a time): ID, M, FD, C, G and,
where asked, the trees and chains of the sweep with the derivatives. Writes
docs/benchmarks/robots.md (the ratio Pinocchio / casadyn per cell, under 3 in bold: issue 24's
target for the dynamics, 2 for the derivatives) and the raw rows in
docs/benchmarks/results/robots/<tag>.json.

  .venv/bin/python bench/runners/bench_robots.py [--robots TAG,...] [--resume] [--render]

CPU-heavy (minutes per humanoid): run it alone, outside the tests. --resume keeps the rows of
the robots already measured; --render writes the page from the JSON files only."""
import argparse
import datetime
import json
import os
import pathlib
import platform
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[2]
PYTHON = str(ROOT / ".venv/bin/python")
DATA = "example-robot-data"
OUT = ROOT / "docs/benchmarks/results/robots"
PAGE = ROOT / "docs/benchmarks/robots.md"
DYNAMICS = ["inverse_dynamics", "mass_matrix", "forward_dynamics", "coriolis", "gravity"]
DERIVATIVES = ["inverse_dynamics_derivatives", "forward_dynamics_derivatives"]
SHORT = {"inverse_dynamics": "ID", "mass_matrix": "M", "forward_dynamics": "FD", "coriolis": "C",
         "gravity": "G", "inverse_dynamics_derivatives": "∇ID",
         "forward_dynamics_derivatives": "∇FD"}
# tag, URDF (in example-robot-data's robots/, or the build's models/chains/), floating base
ROBOTS = [
    ("ur5", "ur_description/urdf/ur5_robot.urdf", False),
    ("ur10", "ur_description/urdf/ur10_robot.urdf", False),
    ("panda", "panda_description/urdf/panda.urdf", False),
    ("kinova", "kinova_description/robots/kinova.urdf", False),
    ("xarm7", "xarm_description/urdf/xarm7.urdf", False),
    ("z1", "z1_description/urdf/z1.urdf", False),
    ("so100", "so_arm_description/urdf/so100.urdf", False),
    ("finger_edu", "finger_edu_description/robots/finger_edu.urdf", False),
    ("double_pendulum", "double_pendulum_description/urdf/double_pendulum.urdf", False),
    ("baxter", "baxter_description/urdf/baxter.urdf", False),
    ("allegro", "allegro_hand_description/urdf/allegro_right_hand.urdf", False),
    ("solo12", "solo_description/robots/solo12.urdf", True),
    ("bolt", "bolt_description/robots/bolt.urdf", True),
    ("anymal_b", "anymal_b_simple_description/robots/anymal.urdf", True),
    ("anymal_c", "anymal_c_simple_description/urdf/anymal.urdf", True),
    ("a1", "a1_description/urdf/a1.urdf", True),
    ("go1", "go1_description/urdf/go1.urdf", True),
    ("go2", "go2_description/urdf/go2.urdf", True),
    ("b1", "b1_description/urdf/b1.urdf", True),
    ("laikago", "laikago_description/urdf/laikago.urdf", True),
    ("hyq", "hyq_description/robots/hyq_no_sensors.urdf", True),
    ("iris", "iris_description/robots/iris_simple.urdf", True),
    ("tiago", "tiago_description/robots/tiago.urdf", False),
    ("talos_left_arm", "talos_data/robots/talos_left_arm.urdf", False),
    ("romeo_small", "romeo_description/urdf/romeo_small.urdf", True),
    ("icub_reduced", "icub_description/robots/icub_reduced.urdf", True),
    ("g1_29dof", "g1_description/urdf/g1_29dof_rev_1_0.urdf", True),
    ("talos_floating", "talos_data/robots/talos_reduced.urdf", True),
]
SWEEP = [(f"tree_{b}x{k}", f"chains/tree_{b}x{k}.urdf", False)
         for b, k in [(2, 6), (3, 4), (4, 3), (2, 12), (3, 8), (4, 6)]] + \
        [(f"chain_{n}dof", f"chains/chain_{n}dof.urdf", False) for n in (6, 12, 24)]


def robot_path(rel):
    if rel.startswith("chains/"):
        return ROOT / "build/models" / rel
    data = subprocess.run([PYTHON, str(ROOT / "tests/oracles/robot_data.py"), rel],
                          capture_output=True, text=True, check=True).stdout.strip()
    return pathlib.Path(data)


def measure(tag, rel, floating, functions):
    OUT.mkdir(parents=True, exist_ok=True)
    out = OUT / f"{tag}.json"
    cmd = [PYTHON, str(ROOT / "bench/runners/bench_callgrind.py"), str(robot_path(rel)),
           "--functions", ",".join(functions), "--generated", ",".join(functions),
           "--json", str(out)]
    if floating:
        cmd.append("--floating")
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode == 0:
        info = [str(ROOT / "build/casadyn"), "info", str(robot_path(rel)), "--json"]
        doc = json.loads(out.read_text())
        doc["nv"] = json.loads(subprocess.run(info + (["--floating"] if floating else []),
                                              capture_output=True, text=True).stdout)["nv"]
        out.write_text(json.dumps(doc, indent=1))
    else:
        out.write_text(json.dumps({"robot": tag, "error": (r.stderr or r.stdout)[-2000:]},
                                  indent=1))
    print(tag, "ok" if r.returncode == 0 else "failed", flush=True)


def render():
    docs = {p.stem: json.loads(p.read_text()) for p in sorted(OUT.glob("*.json"))}
    commits = sorted({row.get("casadyn_commit", "?") for d in docs.values()
                      for row in d.get("rows", [])})
    cpu = "?"
    for line in pathlib.Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            cpu = line.split(":", 1)[1].strip()
            break
    L = ["# casadyn against Pinocchio on example-robot-data\n",
         f"Measured {datetime.date.today().isoformat()}, casadyn {', '.join(commits)}, "
         f"{platform.system()} {platform.machine()}, {cpu}, {os.cpu_count()} CPUs.\n",
         "Written by `bench/runners/bench_robots.py` (raw rows in "
         "[results/robots/](results/robots/)). Each cell: Pinocchio's instructions per call / "
         "casadyn's (callgrind, `bench_callgrind.py`: 20 samples, 1 and 6 passes, the "
         "difference), casadyn's compiled code at its default policy (GCC 12, target clones: "
         "on this CPU the x86-64-v3 body runs) against Pinocchio 4.1's numeric algorithms "
         "from the pin wheel. **Bold**: under the target, 3 for the dynamics (ID, M, FD, C, "
         "G), 2 for the derivatives. `–`: not measured (the derivatives on the robots); "
         "failed: see the JSON file.\n"]
    for title, tags, functions in (
            ("Robots", [t for t, _, _ in ROBOTS], DYNAMICS),
            ("Trees and chains of the sweep", [t for t, _, _ in SWEEP], DYNAMICS[:1] + DERIVATIVES)):
        L += [f"## {title}\n", "| robot | nv | " + " | ".join(SHORT[f] for f in functions) + " |",
              "|---|---:|" + "---:|" * len(functions)]
        for tag in tags:
            d = docs.get(tag)
            if d is None:
                continue
            if "error" in d:
                L.append(f"| {tag} | | failed |" + " |" * (len(functions) - 1))
                continue
            rows = {r["function"]: r for r in d["rows"]}
            cells = []
            for f in functions:
                r = rows.get(f)
                if not r or not r.get("pinocchio") or not r.get("casadyn"):
                    cells.append("–")
                    continue
                ratio = r["pinocchio"] / r["casadyn"]
                target = 2.0 if f.endswith("_derivatives") else 3.0
                text = f"{ratio:.2f}"
                cells.append(f"**{text}**" if ratio < target else text)
            L.append(f"| {tag} | {d.get('nv', '')} | " + " | ".join(cells) + " |")
        L.append("")
    PAGE.write_text("\n".join(L))
    print("wrote", PAGE)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--robots", default="", help="comma-separated tags (default: all)")
    ap.add_argument("--sweep", action="store_true", help="also the trees and chains")
    ap.add_argument("--resume", action="store_true")
    ap.add_argument("--render", action="store_true", help="only write the page")
    args = ap.parse_args()
    if not args.render:
        wanted = set(args.robots.split(",")) if args.robots else None
        todo = [(r, DYNAMICS) for r in ROBOTS] + \
               ([(r, DYNAMICS[:1] + DERIVATIVES) for r in SWEEP] if args.sweep else [])
        for (tag, rel, floating), functions in todo:
            if wanted and tag not in wanted:
                continue
            if args.resume and (OUT / f"{tag}.json").exists():
                continue
            measure(tag, rel, floating, functions)
    render()


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""docs/benchmarks/derivative_symbols.md: the size (CasADi nodes) of every derivative symbol
(jac_, adj1_, jac_adj1_, docs/derivative_symbols.md) of the dynamics functions of a few robots,
the way each was built (analytical or ad), and the seconds generate took to build them (not
compiled: --no-compile; the second-order limit lifted so that every size is shown).

    .venv/bin/python bench/ocp/symbol_sizes.py [--quick]   # --quick: without Talos
"""
import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
# tests/ for the package `oracles` (tests/oracles/robot_data.py: example-robot-data's paths)
sys.path.insert(0, str(ROOT / "tests"))

from oracles import robot_data  # noqa: E402

import casadyn  # noqa: E402

DYNAMICS = ["inverse_dynamics", "forward_dynamics", "coriolis", "gravity", "mass_matrix"]
FEET = ["FL_FOOT:3d", "FR_FOOT:3d", "HL_FOOT:3d", "HR_FOOT:3d"]
ROBOTS = [
    ("UR5", ROOT / "models/paper/ur5_mod.urdf", {}, DYNAMICS, {}),
    ("UR5 floating", ROOT / "models/paper/ur5_mod.urdf", {"floating_base": True}, DYNAMICS, {}),
    ("Panda (fingers locked)", robot_data.robot_data("panda_description/urdf/panda.urdf"),
     {"lock": {"panda_finger_joint1": 0.0, "panda_finger_joint2": 0.0}}, DYNAMICS, {}),
    ("Solo12 floating", robot_data.robot_data("solo_description/robots/solo12.urdf"),
     {"floating_base": True}, DYNAMICS + ["forward_dynamics_fext", "forward_dynamics_contact"],
     {"contacts": FEET}),
    ("Talos floating", robot_data.robot_data("talos_data/robots/talos_reduced.urdf"),
     {"floating_base": True}, DYNAMICS, {}),
]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="without Talos")
    ap.add_argument("--out", default=str(ROOT / "docs/benchmarks/derivative_symbols.md"))
    args = ap.parse_args()
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip()
    lines = ["# Derivative symbols: sizes (`bench/ocp/symbol_sizes.py`)", "",
             f"Measured {time.strftime('%Y-%m-%d')} at {commit} on "
             f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores. CasADi "
             "nodes of each function and of its three derivative symbols "
             "(`docs/derivative_symbols.md`), the way each was built, and the seconds "
             "`generate --no-compile --max-second-order-nodes 0` took for the function and "
             "its symbols. Written by the script.", "",
             "| robot | function | nodes | jac_ | adj1_ | jac_adj1_ | build s |",
             "|---|---|---|---|---|---|---|"]
    for label, path, model_options, functions, options in ROBOTS:
        if args.quick and label.startswith("Talos"):
            continue
        robot = casadyn.Robot(path, **model_options)
        for name in functions:
            extra = options if name == "forward_dynamics_contact" else {}
            with tempfile.TemporaryDirectory() as out:
                start = time.perf_counter()
                lib = robot.generate(out, functions=[name], compile=False,
                                     max_second_order_nodes=0, max_instructions=0, **extra)
                seconds = time.perf_counter() - start
            f = lib.manifest["functions"][0]
            cells = [f"{s['n_nodes']:,} ({s['method']})".replace(",", " ")
                     for s in f["derivative_symbol_sizes"]]
            lines.append(f"| {label} | {name} | {f['n_nodes']:,} | ".replace(",", " ") +
                         " | ".join(cells) + f" | {seconds:.1f} |")
            print(lines[-1], flush=True)
    Path(args.out).write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()

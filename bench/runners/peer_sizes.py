#!/usr/bin/env python3
"""Expression sizes of casadyn beside the CasADi peers that run here (adam, through
bench/workers/bench_adam.py in .venv-adam; with --peer pinocchio-casadi Pinocchio's algorithms on
casadi::SX, through bench/workers/bench_pinocchio_casadi.py): n_nodes of each function both offer, as
a markdown table, one robot per row group. Nothing is compiled or timed.

    .venv/bin/python bench/runners/peer_sizes.py [--robots TAG,...] [--peer adam|pinocchio-casadi]

Robots are example-robot-data's, by tag (floating ones with a free flyer).
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# tests/ for the package `oracles` (tests/oracles/robot_data.py: example-robot-data's paths)
sys.path.insert(0, os.path.join(ROOT, "tests"))
from oracles.robot_data import robot_data  # noqa: E402

FUNCTIONS = ["mass_matrix", "coriolis", "gravity", "forward_dynamics", "center_of_mass"]
PINOCCHIO_CASADI_FUNCTIONS = ["inverse_dynamics", "forward_dynamics", "mass_matrix",
                              "inverse_dynamics_derivatives", "forward_dynamics_derivatives"]
ROBOTS = {  # tag: (example-robot-data path under robots/, floating)
    "ur5": ("ur_description/urdf/ur5_robot.urdf", False),
    "panda": ("panda_description/urdf/panda.urdf", False),
    "solo12": ("solo_description/robots/solo12.urdf", True),
    "go2": ("go2_description/urdf/go2.urdf", True),
    "anymal": ("anymal_b_simple_description/robots/anymal.urdf", True),
    "talos": ("talos_data/robots/talos_reduced.urdf", True),
    "talos_full_v2": ("talos_data/robots/talos_full_v2.urdf", True),
}


def casadyn_sizes(urdf, floating, functions):
    with tempfile.TemporaryDirectory() as out:
        cmd = [os.path.join(ROOT, "build", "casadyn"), "generate", urdf, "--out", out,
               "--no-compile", "--functions", ",".join(functions)] + (["--floating"] if floating else [])
        subprocess.run(cmd, check=True, capture_output=True)
        with open(os.path.join(out, "manifest.json")) as fh:
            manifest = json.load(fh)
    return {f["name"]: f for f in manifest["functions"]}


def adam_sizes(urdf, floating):
    python = os.path.join(ROOT, ".venv-adam", "bin", "python")
    r = subprocess.run([python, os.path.join(ROOT, "bench", "workers", "bench_adam.py"), urdf, "--sizes-only"]
                       + (["--floating"] if floating else []), capture_output=True, text=True)
    doc = json.loads(r.stdout[r.stdout.index("{"):])
    return doc["versions"].get("adam_sizes", {}), doc.get("skipped")


def pinocchio_casadi_sizes(urdf, floating):
    with tempfile.TemporaryDirectory() as work:
        r = subprocess.run([sys.executable, os.path.join(ROOT, "bench", "workers", "bench_pinocchio_casadi.py"),
                            urdf, "--sizes-only", "--work", work] + (["--floating"] if floating else []),
                           capture_output=True, text=True)
    doc = json.loads(r.stdout[r.stdout.index("{"):])
    return doc["versions"].get("pinocchio_casadi_sizes", {}), doc.get("skipped")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--robots", default=",".join(ROBOTS))
    ap.add_argument("--peer", default="adam", choices=["adam", "pinocchio-casadi"])
    args = ap.parse_args()
    functions = FUNCTIONS if args.peer == "adam" else PINOCCHIO_CASADI_FUNCTIONS
    peer_sizes = adam_sizes if args.peer == "adam" else pinocchio_casadi_sizes
    print("| robot | function | casadyn n_nodes | %s n_nodes | %s / casadyn |" % (args.peer, args.peer))
    print("|---|---|---:|---:|---:|")
    notes = []
    for tag in args.robots.split(","):
        rel, floating = ROBOTS[tag]
        urdf = str(robot_data(rel))
        ours = casadyn_sizes(urdf, floating, functions)
        theirs, skipped = peer_sizes(urdf, floating)
        label = tag + (" (floating)" if floating else "")
        for f in functions:
            c = ours[f]["n_nodes"]
            a = theirs.get(f, {}).get("n_nodes")
            cell = "%d | %.2f" % (a, a / c) if a else "- | -"
            print("| %s | `%s` | %d | %s |" % (label, f, c, cell))
        if skipped:
            notes.append("- %s: %s" % (label, skipped))
    if notes:
        print("\n%s's errors and differences:\n" % args.peer)
        print("\n".join(notes))


if __name__ == "__main__":
    main()

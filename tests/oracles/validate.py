#!/usr/bin/env python3
"""The long validation (outside CI): casadyn against Pinocchio, PyBullet and KDL.

Every robot of tests/oracles/crosscheck.py and all 60 generated chains, every catalogue function
each peer has, every link's frame functions, 1000 samples (fixed seeds). Writes
docs/accuracy.md. The CI versions of the same checks are tests/peers/ (20 samples).

    .venv/bin/python tests/oracles/validate.py [--samples 1000] [--out docs/accuracy.md]

Needs build/casadyn (target casadyn_cli) and build/tests/peers/test_kdl_crosscheck.
Exit status 1 when any comparison misses |ours - theirs| <= 1e-9 (1 + max |theirs|).
"""
from __future__ import annotations

import argparse
import collections
import datetime
import json
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# Run as a script, outside pytest: tests/ on sys.path so that the oracle is imported as the
# tests import it, the package `oracles`.
sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
from oracles import crosscheck as peers  # noqa: E402  (shared with the tests; imports no pytest)

ROOT = peers.ROOT


def kdl_results(samples: int, exe: Path) -> list[peers.Result]:
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / "kdl.jsonl"
        env = dict(os.environ, CASADYN_KDL_SAMPLES=str(samples), CASADYN_KDL_ALL_CHAINS="1",
                   CASADYN_KDL_REPORT=str(report))
        proc = subprocess.run([str(exe)], env=env, capture_output=True, text=True)
        if proc.returncode != 0:
            print(proc.stdout[-5000:], file=sys.stderr)
        rows = [json.loads(line) for line in report.read_text().splitlines()]
    return [peers.Result(r["robot"], r["function"], "kdl", r["n"], r["max_abs"], r["max_rel"],
                         r["note"]) for r in rows]


def versions() -> dict:
    import numpy
    import pinocchio
    v = {"python": platform.python_version(), "numpy": numpy.__version__,
         "pinocchio": pinocchio.__version__}
    try:
        import importlib.metadata as md
        v["pybullet"] = md.version("pybullet")
    except Exception:  # pragma: no cover
        v["pybullet"] = "?"
    for pkg in ("liborocos-kdl-dev", "libkdl-parser-dev"):
        out = subprocess.run(["dpkg-query", "-W", "-f=${Version}", pkg], capture_output=True,
                             text=True)
        v[pkg] = out.stdout.strip() or "?"
    cpu = "?"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    v["machine"] = f"{platform.system()} {platform.release()} {platform.machine()}, {cpu}, " \
                   f"{os.cpu_count()} CPUs"
    commit = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "--short", "HEAD"],
                            capture_output=True, text=True).stdout.strip()
    v["casadyn commit"] = commit
    return v


def kind_of(function: str) -> str:
    """Frame functions grouped by kind (pose:*, jacobian:*, jacobian_local:*)."""
    kind = peers.kind_of(function)
    return kind + ":*" if kind in peers.frame_kinds() else function


def fmt(x: float) -> str:
    return "0" if x == 0 else f"{x:.1e}"


def write_markdown(results: list[peers.Result], out: Path, samples: int, elapsed: float,
                   tol: float):
    v = versions()
    named = [r for r in results if not r.robot.startswith("chain_") or r.robot.endswith("_tree")]
    chains = [r for r in results if r.robot.startswith("chain_") and not r.robot.endswith("_tree")
              and "principal" not in r.robot]
    principal = [r for r in results if "principal" in r.robot]
    bad = [r for r in results if not r.ok()]
    L = []
    L.append("# casadyn accuracy against Pinocchio, PyBullet and KDL\n")
    L.append(f"Measured {datetime.date.today().isoformat()}, casadyn {v.pop('casadyn commit')}, "
             f"{v.pop('machine')}.\n")
    L.append(f"Written by `tests/oracles/validate.py` (the long validation outside CI; CI runs the same "
             f"checks on 20 samples in `tests/peers/`). {samples} samples per robot and "
             f"function (fixed seeds; the KDL tree mass matrix on {max(1, samples // 10)}), "
             f"{len(results)} comparisons, {elapsed:.0f} s.\n")
    L.append("Measure, per sample: max |ours − theirs| over the output's entries, and the "
             "relative measure max |ours − theirs| / (1 + max |theirs|); each row gives the "
             f"worst sample. Pass: relative ≤ {tol:g} (PyBullet's M and τ on "
             f"{', '.join(sorted(peers.PYBULLET_INERTIA_LIMITED))}: "
             f"≤ {peers.PYBULLET_LIMITED_TOL:g}, its inertia import, see the notes). **Result: "
             f"{'all pass' if not bad else f'{len(bad)} FAIL'}.**\n")
    L.append("casadyn is called through `casadyn eval` (the numeric path) for Pinocchio and "
             "PyBullet, and through `casadyn_core` in C++ for KDL. Samples: q uniform within "
             "the joint limits (±π without), unit quaternions, v ∈ [−2, 2], a ∈ [−3, 3], "
             "f_ext ∈ [−5, 5] per entry; for forward dynamics τ = Pinocchio's ID(q, v, a) "
             "(KDL: its own ID).\n")
    L.append("## Versions\n")
    for k, val in v.items():
        L.append(f"- {k}: {val}")
    L.append("")

    L.append("## Summary: worst over all robots, per peer and function\n")
    L.append("| peer | function | worst max abs | worst rel | worst robot |")
    L.append("|---|---|---|---|---|")
    groups = collections.defaultdict(list)
    for r in results:
        groups[(r.peer, kind_of(r.function))].append(r)
    for (peer, fn), rs in sorted(groups.items()):
        w = max(rs, key=lambda r: r.max_rel)
        L.append(f"| {peer} | {fn} | {fmt(max(r.max_abs for r in rs))} | {fmt(w.max_rel)} | "
                 f"{w.robot} |")
    L.append("")

    L.append("## Robot × function × peer\n")
    L.append("Frame functions (`pose_*`, `jacobian_*`, `jacobian_local_*`) are the worst over "
             "every link of the robot (Pinocchio; for the generated chains: the root and the tip) or the chain tip (KDL chains; KDL trees: "
             "every link's pose).\n")
    L.append("| robot | function | peer | max abs | rel | samples | note |")
    L.append("|---|---|---|---|---|---|---|")
    grouped = collections.OrderedDict()
    for r in named:
        grouped.setdefault((r.robot, kind_of(r.function), r.peer), []).append(r)
    for (robot, fn, peer), rs in grouped.items():
        w = max(rs, key=lambda r: r.max_rel)
        note = w.note
        if len(rs) > 1:
            note = f"{len(rs)} frames, worst {w.function} {note}".strip()
        L.append(f"| {robot} | {fn} | {peer} | {fmt(max(r.max_abs for r in rs))} | "
                 f"{fmt(w.max_rel)} | {w.n} | {note} |")
    L.append("")

    L.append("## Generated chains, N = 1 … 60 (worst over N)\n")
    L.append("| function | peer | max abs | rel | worst N | chains |")
    L.append("|---|---|---|---|---|---|")
    cg = collections.OrderedDict()
    for r in chains:
        cg.setdefault((kind_of(r.function), r.peer), []).append(r)
    for (fn, peer), rs in cg.items():
        w = max(rs, key=lambda r: r.max_rel)
        L.append(f"| {fn} | {peer} | {fmt(max(r.max_abs for r in rs))} | {fmt(w.max_rel)} | "
                 f"{w.robot} | {len({r.robot for r in rs})} |")
    L.append("")
    if principal:
        L.append("## PyBullet on the chains rewritten in principal axes (diagnosis)\n")
        L.append("The same chains with each inertia tensor written in its principal axes "
                 "(`crosscheck.principal_axes_urdf`); casadyn's numbers are identical on both "
                 "files, PyBullet's change (see the notes).\n")
        L.append("| function | peer | max abs | rel | worst N |")
        L.append("|---|---|---|---|---|")
        pg = collections.OrderedDict()
        for r in principal:
            pg.setdefault(r.function, []).append(r)
        for fn, rs in pg.items():
            w = max(rs, key=lambda r: r.max_rel)
            L.append(f"| {fn} | pybullet | {fmt(max(r.max_abs for r in rs))} | "
                     f"{fmt(w.max_rel)} | {w.robot} |")
        L.append("")
    if bad:
        L.append("## Failures\n")
        for r in bad:
            L.append(f"- {r}")
        L.append("")
    L.append(NOTES)
    out.write_text("\n".join(L) + "\n")


NOTES = """## What each peer can represent, and what is compared instead

- **Pinocchio** (every catalogue function). Joints mapped by name (Pinocchio orders siblings
  differently, e.g. mixed_joints). Continuous joints: Pinocchio's q is (cos, sin); casadyn's
  angle is converted. Mimic joints: `buildModelFromUrdf(..., mimic=False)` (the default) keeps
  them independent, as casadyn. Floating base: `JointModelFreeFlyer`, the same q/v convention.
  `forward_dynamics_crba` is compared with Pinocchio's ABA. `f_ext` per joint, local frame
  (= casadyn's body frame). Fixed base: Pinocchio keeps the root link's inertia in
  `model.inertias[0]` and its `centerOfMass`/`computePotentialEnergy` sum joints 1.. only, so
  both cover the moving bodies only (checked on the UR5: data.mass[0] = 16.9939 kg, without
  base_link's 4 kg).
- **Planar joints** (mixed_joints): Pinocchio's URDF reader ignores the planar axis (its plane
  is always the joint frame's x-y plane). The Pinocchio model is re-expressed in the plane
  basis R0 = [e1 e2 n] of docs/conventions.md (joint placement · R0, everything the joint
  carries · R0ᵀ, f_ext · R0ᵀ); with that, casadyn and Pinocchio agree to ~1e-13, which confirms
  the planar convention (q = [x, y, θ] with the translation along e1, e2, v in the child frame). For an
  axis equal to z the two conventions are identical without any change.
- **PyBullet** (`calculateInverseDynamics`, `calculateMassMatrix`; gravity = ID at v = a = 0):
  fixed-base bodies only (`useFixedBase=True`); the floating-base robots (talos_floating,
  solo12_floating, anymal_floating) are not compared with PyBullet (the same Talos URDF is
  compared with a fixed base), nor is mixed_joints (PyBullet's URDF reader has no planar or
  floating joint). PyBullet agrees to ~1e-10 relative, not ~1e-15: Bullet stores each link's
  inertia diagonalised in a principal frame and its frames as quaternions, which costs a few
  digits. Bullet's URDF importer diagonalises each tensor with a Jacobi iteration stopped at
  a relative threshold of 1e-6 (`BulletUrdfImporter::getMassAndInertia`: threshold 1.0e-6,
  30 iterations); with large products of inertia (the generated chains) that leaves PyBullet
  up to ~1e-8 relative off in M and τ, while gravity (masses and centres of mass only) stays
  at ~1e-14 and Pinocchio shows the same difference to PyBullet as casadyn. On the chains
  rewritten in principal axes (table above) PyBullet agrees to ~1e-14: the difference is
  Bullet's. (The same rewrite of Talos and Panda makes PyBullet's *gravity* term jump by
  O(1) while its M still agrees to 1e-14 and casadyn's numbers do not move; not explained, so
  the rewrite is used on the generated chains only.) PyBullet gives a link without `<inertial>` mass 1 (a warning):
  irrelevant for the fixed root links where it happens.
- **KDL** (ChainIdSolver_RNE, ChainFdSolver_RNE, ChainDynParam, ChainFkSolverPos_recursive,
  ChainJntToJacSolver on chains; TreeIdSolver_RNE and TreeFkSolverPos_recursive on trees, M
  column by column from the tree RNE). KDL has no floating base: solo12 and anymal are
  compared with a fixed base (`*_fixed`). kdl_parser makes planar and floating joints fixed:
  mixed_joints is compared with those joints held at q = 0 in casadyn (the same mechanism).
  KDL drops the root link's inertia (irrelevant with a fixed base).

## Rotations written to a few digits

casadyn's `rotation_of_rpy` (`src/model/model.cpp`, `kSnap = 1e-15`) snaps rotation entries
within 1e-15 of 0 or ±1 to exactly 0 or ±1, the rounding noise of a full-precision π/2, so that
they fold away in symbolic expressions. URDFs that write π/2 as `1.57079632679` (UR5, ur5_mod,
Baxter, ...) leave cos = 4.9e-12 there, and casadyn keeps it as Pinocchio, KDL and PyBullet do.
A snap at 1e-11 would drop it: the UR5's centre of mass at q = 0 would move by 1.7e-12 m, and
Baxter's `forward_dynamics` and `forward_dynamics_crba`, where M⁻¹ amplifies it, would differ
from Pinocchio by up to 4.7e-9 (1.2e-9 relative, over the 1e-9 criterion) on 1000 samples, while
the residual ID(FD(τ)) − τ stays at 2.7e-11; the same snap applied to the Pinocchio model's
joint and frame placements brings the difference to 1.5e-13 (4.2e-14 relative). Reproduction:
`python` with `tests` on the path, `from oracles import crosscheck`,
`crosscheck.pinocchio_results(crosscheck.robot_by_name("baxter"), 1000,
functions=["forward_dynamics"])`.
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=1000)
    ap.add_argument("--out", type=Path, default=ROOT / "docs" / "accuracy.md")
    args = ap.parse_args()
    t0 = time.time()
    n = args.samples
    results: list[peers.Result] = []
    every = peers.ROBOTS + [peers.chain(k) for k in peers.ALL_CHAINS]
    # Private copies of the binaries: build/ may be relinked by others during the run.
    snapshot = Path(tempfile.mkdtemp(prefix="casadyn-validate-"))
    kdl_exe = snapshot / "test_kdl_crosscheck"
    shutil.copy2(peers.CLI, snapshot / "casadyn")
    shutil.copy2(peers.BUILD / "tests" / "peers" / "test_kdl_crosscheck", kdl_exe)
    peers.CLI = snapshot / "casadyn"
    for robot in every:
        t = time.time()
        # every link of the named robots; the chains' root, tip (and, CI's choice) links
        results += peers.pinocchio_results(robot, n, seed=1,
                                           all_frames=not robot.name.startswith("chain_"))
        print(f"pinocchio {robot.name}: {time.time() - t:.1f} s", file=sys.stderr, flush=True)
    for name in ("ur5", "talos_floating", "mixed_joints"):
        results += peers.pinocchio_gravity_results(peers.robot_by_name(name), n,
                                                   (1.5, -2.0, -7.0))
    for robot in every:
        if peers.bullet_supports(robot):
            continue
        results += peers.bullet_results(robot, n, seed=3)
        if robot.name.startswith("chain_"):  # the diagnosis of Bullet's inertia import
            results += peers.bullet_results(robot, n, seed=3, principal=True)
    print("pybullet done", file=sys.stderr, flush=True)
    results += kdl_results(n, kdl_exe)
    print("kdl done", file=sys.stderr, flush=True)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    write_markdown(results, args.out, n, time.time() - t0, peers.TOL)
    shutil.rmtree(snapshot, ignore_errors=True)
    bad = [r for r in results if not r.ok()]
    for r in bad:
        print("FAIL", r, file=sys.stderr)
    print(f"{len(results)} comparisons, {len(bad)} failures; wrote {args.out}", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())

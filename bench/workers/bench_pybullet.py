#!/usr/bin/env python3
"""casadyn-bench's PyBullet worker: calculateInverseDynamics and calculateMassMatrix timed
through Python, as the paper did, beside casadyn's compiled functions called through Python
(casadi.external on the lib<robot>.so of casadyn-bench's cache), so that the Python call cost
is on both sides. Prints the results as JSON on stdout (bench/timing.hpp's worker format).

    .venv/bin/python bench/workers/bench_pybullet.py URDF --casadyn-lib build/bench-cache/ur5/libur5.so
        [--samples N] [--repeats R] [--seed S] [--functions LIST]

Fixed base only (calculateInverseDynamics of a floating body uses its own base convention);
PyBullet's own joint order is mapped onto casadyn's by joint name.
"""
import os
import sys
from importlib.metadata import version

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402


def main():
    args = bc.worker_args(__doc__.split("\n")[0],
                          [(("--casadyn-lib",), {"required": True})])
    versions = {"pybullet": version("pybullet"), "python": sys.version.split()[0]}
    if args.floating:
        bc.emit("pybullet", versions, [], "floating base: PyBullet is timed with a fixed base only")
        return
    import casadi as ca
    import pybullet as p
    from urdf_parser_py.urdf import URDF

    with open(args.urdf) as fh:
        robot = URDF.from_xml_string(fh.read())
    cid = p.connect(p.DIRECT)
    p.setGravity(0, 0, -9.81, physicsClientId=cid)
    body = p.loadURDF(os.path.abspath(args.urdf), useFixedBase=True,
                      flags=p.URDF_USE_INERTIA_FROM_FILE, physicsClientId=cid)
    names = []
    for k in range(p.getNumJoints(body, physicsClientId=cid)):
        ji = p.getJointInfo(body, k, physicsClientId=cid)
        if ji[2] in (p.JOINT_REVOLUTE, p.JOINT_PRISMATIC):
            names.append(ji[1].decode())
        elif ji[2] != p.JOINT_FIXED:
            bc.emit("pybullet", versions, [], "joint type PyBullet's dynamics cannot take")
            return
    # casadyn's q order: depth first over the URDF tree, children in file order.
    children = {}
    for j in robot.joints:
        children.setdefault(j.parent, []).append(j)
    order = []

    def walk(link):
        for j in children.get(link, []):
            if j.type != "fixed":
                order.append(j)
            walk(j.child)

    walk(robot.get_root())
    if sorted(j.name for j in order) != sorted(names):
        bc.emit("pybullet", versions, [], "PyBullet's movable joints differ from casadyn's")
        return
    index = {n: i for i, n in enumerate(names)}
    perm = [index[j.name] for j in order]  # casadyn position k -> PyBullet position perm[k]
    rng = np.random.default_rng(args.seed)
    n = len(order)
    samples = []
    for _ in range(args.samples):
        q = np.array(bc.limits_q(order, rng))
        v, a = rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)
        samples.append((q, v, a))

    def bullet(x):
        out = [0.0] * n
        for k, val in enumerate(x):
            out[perm[k]] = float(val)
        return out

    pb = [(bullet(q), bullet(v), bullet(a)) for q, v, a in samples]
    dm = [(ca.DM(q), ca.DM(v), ca.DM(a)) for q, v, a in samples]
    results = []
    if bc.wants(args, "inverse_dynamics"):
        results.append(bc.measure(
            "inverse_dynamics", "pybullet", args,
            lambda q, v, a: p.calculateInverseDynamics(body, q, v, a, physicsClientId=cid), pb))
    if bc.wants(args, "mass_matrix"):
        results.append(bc.measure(
            "mass_matrix", "pybullet", args,
            lambda q, v, a: p.calculateMassMatrix(body, q, physicsClientId=cid), pb))
    for name, call in (("inverse_dynamics", lambda f: (lambda q, v, a: f(q, v, a))),
                       ("mass_matrix", lambda f: (lambda q, v, a: f(q)))):
        if bc.wants(args, name):
            f = ca.external(name, args.casadyn_lib)
            results.append(bc.measure(name, "casadyn-compiled-python", args, call(f), dm))
    p.disconnect(cid)
    bc.emit("pybullet", versions, results)


if __name__ == "__main__":
    main()

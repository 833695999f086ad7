#!/usr/bin/env python3
"""casadyn-bench's urdf2casadi worker: urdf2casadi's functions (PyPI, use_jit=False) on a serial
chain, saved as .casadi under --work and compiled and timed by `casadyn-bench --time-casadi`
(casadyn's code generator flags, the same dlopen call as casadyn's own functions): the fair
comparison of expression quality. Prints the results as JSON on stdout.

    .venv/bin/python bench/workers/bench_urdf2casadi.py URDF --bench build/casadyn-bench --work DIR
        [--samples N] [--repeats R] [--seed S] [--functions LIST]

Names are casadyn's: gravity, coriolis, inverse_dynamics, mass_matrix, forward_dynamics_crba,
forward_dynamics (ABA), and <name>_derivatives (one dense Jacobian per input, as
bench/runners/compare_urdf2casadi.py builds them). urdf2casadi's functions are used as it gives
them (no CSE added).
"""
import json
import os
import shutil
import subprocess
import sys
from importlib.metadata import version

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
# bench/runners/ for compare_urdf2casadi.py: its urdf2casadi functions and dense Jacobians, the
# same as the expression-size table's
sys.path.insert(0, os.path.join(os.path.dirname(HERE), "runners"))
import bench_common as bc  # noqa: E402


def main():
    args = bc.worker_args(__doc__.split("\n")[0],
                          [(("--bench",), {"required": True}), (("--work",), {"required": True})])
    versions = {"urdf2casadi": version("urdf2casadi")}
    if args.floating:
        bc.emit("urdf2casadi-compiled", versions, [], "urdf2casadi has no floating base")
        return
    import casadi as ca
    from urdf_parser_py.urdf import URDF
    from compare_urdf2casadi import jacobian_function, urdf2casadi_functions

    with open(args.urdf) as fh:
        chain = bc.chain_of(URDF.from_xml_string(fh.read()))
    if chain is None:
        bc.emit("urdf2casadi-compiled", versions, [], "not a serial chain (urdf2casadi: chains only)")
        return
    root, tip, _ = chain
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    written = 0
    for name, f in urdf2casadi_functions(args.urdf, root, tip).items():
        for deriv in (False, True):
            full = name + ("_derivatives" if deriv else "")
            if not bc.wants(args, full):
                continue
            g = jacobian_function(f) if deriv else f
            xs = g.sx_in()
            ca.Function(full, xs, g.call(xs)).save(os.path.join(args.work, full + ".casadi"))
            written += 1
    if not written:
        bc.emit("urdf2casadi-compiled", versions, [])
        return
    cmd = [args.bench, "--time-casadi", args.work, "--library", "urdf2casadi-compiled",
           args.urdf, "--samples", str(args.samples), "--repeats", str(args.repeats),
           "--seed", str(args.seed), "--max-seconds", str(args.max_seconds)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.stderr.write(r.stderr)
        bc.emit("urdf2casadi-compiled", versions, [], "casadyn-bench --time-casadi failed")
        return
    out = json.loads(r.stdout[r.stdout.index("{"):])
    versions["urdf2casadi_cflags"] = out.get("cflags", {})
    bc.emit("urdf2casadi-compiled", versions, out["results"])


if __name__ == "__main__":
    main()

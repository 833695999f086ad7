#!/usr/bin/env python3
"""Does the symbolic route gain from casadyn's analytical Jacobian? The UR5 problem of
bench_ocp.py (ur5_p2p, exact Hessian) with forward dynamics as (a) the SX function, CasADi's AD
of its graph, and (b) an MX function calling it whose Jacobian is casadyn's analytical one
(CasADi's `custom_jacobian`: forward_dynamics_derivatives, tangent = raw on this fixed-base
arm), each in plain Opti and with expand=True. One process per row; prints JSON lines.

    .venv/bin/python bench/ocp/analytical_jacobian.py [--intervals 40] \
        [--out docs/benchmarks/results/ocp_analytical_jacobian.json]

bench_ocp.py --render adds its table to docs/benchmarks/ocp.md.
"""
import argparse
import json
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))


def custom_fd(robot):
    import casadi as cs

    fd, d = robot.function("forward_dynamics"), robot.function("forward_dynamics_derivatives")
    q, v, tau = (cs.SX.sym(n, 6) for n in ("q", "v", "tau"))
    jac = cs.Function("jac_fd", [q, v, tau, cs.SX.sym("out_a", cs.Sparsity(6, 1))],
                      d(q, v, tau), ["q", "v", "tau", "out_a"],
                      ["jac_a_q", "jac_a_v", "jac_a_tau"])
    qm, vm, tm = (cs.MX.sym(n, 6) for n in ("q", "v", "tau"))
    return cs.Function("fd", [qm, vm, tm], [fd(qm, vm, tm)], ["q", "v", "tau"], ["a"],
                       {"custom_jacobian": jac, "jac_penalty": 0})


def row(kind, expand, N):
    import bench_ocp
    import casadyn

    robot = casadyn.Robot(bench_ocp.UR5)
    fd = robot.function("forward_dynamics") if kind == "sx" else custom_fd(robot)
    opti, _ = bench_ocp.ur5_p2p("sx", N, fd)
    opti.solver("ipopt", {"print_time": False, "expand": expand},
                {"print_level": 0, "sb": "yes", "max_iter": 1000})
    out = {"fd": kind, "expand": expand, "N": N}
    for solve in ("first", "warm"):
        start = time.perf_counter()
        opti.solve_limited()
        out[f"{solve}_solve_s"] = time.perf_counter() - start
    stats = opti.stats()
    out.update({"iterations": stats["iter_count"], "status": stats["return_status"],
                "cost": float(opti.debug.value(opti.f)),
                "warm_nlp_s": bench_ocp.nlp_seconds(stats)})
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--intervals", type=int, default=40)
    ap.add_argument("--row", nargs=2)
    ap.add_argument("--out", default=str(Path(__file__).resolve().parents[2] /
                                         "docs/benchmarks/results/ocp_analytical_jacobian.json"))
    args = ap.parse_args()
    if args.row:
        print(json.dumps(row(args.row[0], args.row[1] == "expand", args.intervals)))
        return
    rows = []
    for kind in ("sx", "custom"):
        for expand in ("plain", "expand"):
            p = subprocess.run([sys.executable, __file__, "--intervals", str(args.intervals),
                                "--row", kind, expand], capture_output=True, text=True)
            print(p.stdout.strip() or p.stderr.strip().splitlines()[-1], flush=True)
            rows.append(json.loads(p.stdout.strip().splitlines()[-1]) if p.returncode == 0
                        else {"fd": kind, "expand": expand == "expand", "status": "failed"})
    Path(args.out).write_text(json.dumps({"rows": rows}, indent=1) + "\n")


if __name__ == "__main__":
    main()

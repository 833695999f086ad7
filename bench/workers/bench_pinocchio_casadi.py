#!/usr/bin/env python3
"""casadyn-bench's pinocchio-casadi worker: Pinocchio's own algorithms instantiated on
casadi::SX (build/casadyn-bench-pinocchio-casadi, bench/pinocchio_casadi/: what pinocchio.casadi
and casadi_kin_dyn give a user), checked here against Pinocchio's numeric values (the Python
bindings in .venv), then compiled and timed by `casadyn-bench --time-casadi` with casadyn's code
generator flags and the same dlopen call as casadyn's own functions. Prints the results as JSON
on stdout.

    .venv/bin/python bench/workers/bench_pinocchio_casadi.py URDF [--floating]
        --bench build/casadyn-bench --work DIR [--samples N] [--repeats R] [--seed S]
        [--functions LIST] [--sizes-only | --save-only]

Functions, in casadyn's names and with casadyn's inputs (Pinocchio's free flyer is casadyn's
floating base: q = [position, quaternion x y z w, joints], v with the base twist in the base
frame, [linear; angular]):
  inverse_dynamics              rnea(q, v, a)
  forward_dynamics              aba(q, v, tau)
  mass_matrix                   crba(q), the lower triangle mirrored
  inverse_dynamics_derivatives  computeRNEADerivatives: dtau_dq, dtau_dv, dtau_da (= M)
  forward_dynamics_derivatives  computeABADerivatives: da_dq, da_dv, da_dtau (= M^-1)
The derivatives are Pinocchio's tangent-space ones (d/dq through q (+) dq), as casadyn's
analytical derivatives. Every function is built with CSE (casadi::Function's "cse" option).

A function whose values differ from Pinocchio's (5 random samples, 1e-8 (1 + |ref|)) is not
timed: its error goes to "skipped". With --sizes-only nothing is compiled or timed (n_nodes and
n_instructions only); with --save-only the checked functions stay under --work, untimed
(bench/runners/bench_callgrind.py times them under callgrind).
"""
import json
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402

LIBRARY = "pinocchio-casadi"
TOLERANCE = 1e-8
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FUNCTIONS = ["inverse_dynamics", "forward_dynamics", "mass_matrix",
             "inverse_dynamics_derivatives", "forward_dynamics_derivatives"]


def symmetric(np, m):
    return np.triu(m) + np.triu(m, 1).T


def pinocchio_reference(pin, np, model, data, name, q, v, a, tau):
    """Pinocchio's numeric outputs of `name`, in the function's output order."""
    if name == "inverse_dynamics":
        return [pin.rnea(model, data, q, v, a)]
    if name == "forward_dynamics":
        return [pin.aba(model, data, q, v, tau)]
    if name == "mass_matrix":
        return [symmetric(np, pin.crba(model, data, q))]
    if name == "inverse_dynamics_derivatives":
        dq, dv, M = pin.computeRNEADerivatives(model, data, q, v, a)
        return [dq, dv, symmetric(np, M)]
    if name == "forward_dynamics_derivatives":
        dq, dv, Minv = pin.computeABADerivatives(model, data, q, v, tau)
        return [dq, dv, symmetric(np, Minv)]
    raise KeyError(name)


def check(ca, pin, np, model, work, names, seed):
    """name -> error message, for the saved functions whose values differ from Pinocchio's."""
    data = model.createData()
    rng = np.random.default_rng(seed)
    errors = {}
    functions = {n: ca.Function.load(os.path.join(work, n + ".casadi")) for n in names}
    for _ in range(5):
        q = pin.randomConfiguration(model, -np.ones(model.nq), np.ones(model.nq))
        v, a, tau = (rng.uniform(-1, 1, model.nv) for _ in range(3))
        args = {"q": q, "v": v, "a": a, "tau": tau}
        for name, f in functions.items():
            if name in errors:
                continue
            got = f.call([args[f.name_in(i)] for i in range(f.n_in())])
            refs = pinocchio_reference(pin, np, model, data, name, q, v, a, tau)
            for k, ref in enumerate(refs):
                g = np.array(got[k]).reshape(-1, order="F")
                r = np.asarray(ref).reshape(-1, order="F")
                err = float(np.max(np.abs(g - r))) if g.shape == r.shape else float("inf")
                if not err <= TOLERANCE * (1 + float(np.max(np.abs(r)))):
                    errors[name] = "differs from Pinocchio's numeric %s: max error %.3g " \
                        "(|ref| %.3g, shape %s vs %s)" % (f.name_out(k), err,
                                                         float(np.max(np.abs(r))), g.shape, r.shape)
                    break
    return errors


def main():
    args = bc.worker_args(__doc__.split("\n")[0],
                          [(("--bench",), {"default": ""}), (("--work",), {"default": ""}),
                           (("--generator",), {"default": os.path.join(
                               ROOT, "build", "casadyn-bench-pinocchio-casadi")}),
                           (("--sizes-only",), {"action": "store_true"}),
                           (("--save-only",), {"action": "store_true"})])
    import casadi as ca
    import numpy as np
    import pinocchio as pin

    versions = {"pinocchio-casadi": "pinocchio %s on casadi %s" % (pin.__version__, ca.__version__)}
    if not os.path.exists(args.generator):
        bc.emit(LIBRARY, versions, [], "no %s (build it: CASADYN_BENCH_PINOCCHIO_CASADI)"
                % os.path.basename(args.generator))
        return
    if not args.work:
        sys.exit("bench_pinocchio_casadi.py: --work is required")
    names = [n for n in FUNCTIONS if bc.wants(args, n)]
    if not names:
        bc.emit(LIBRARY, versions, [], None)
        return
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    cmd = [args.generator, args.urdf, "--out", args.work, "--functions", ",".join(names)]
    if args.floating:
        cmd.append("--floating")
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        bc.emit(LIBRARY, versions, [], "casadyn-bench-pinocchio-casadi failed: %s"
                % " ".join(r.stderr.split())[:300])
        return
    built = json.loads(r.stdout[r.stdout.index("{"):])
    versions["pinocchio_casadi_sizes"] = built["sizes"]
    # A CASADYN_BENCH_PINOCCHIO_CASADI=SMOKE build has inverse_dynamics only.
    not_built = {n: "not built (configure with -DCASADYN_BENCH_PINOCCHIO_CASADI=ON)"
                 for n in built.get("not_built", [])}
    names = [n for n in names if n not in not_built]

    model = (pin.buildModelFromUrdf(args.urdf, pin.JointModelFreeFlyer()) if args.floating
             else pin.buildModelFromUrdf(args.urdf))
    errors = check(ca, pin, np, model, args.work, names, args.seed)
    for name in errors:  # a wrong function is reported, never timed
        os.remove(os.path.join(args.work, name + ".casadi"))
    skipped = "; ".join("%s: %s" % kv for kv in {**errors, **not_built}.items()) or None
    if args.sizes_only or args.save_only or len(errors) == len(names):
        bc.emit(LIBRARY, versions, [], skipped)
        return
    if not args.bench:
        sys.exit("bench_pinocchio_casadi.py: --bench is required unless --sizes-only/--save-only")
    bc.time_casadi(args, LIBRARY, versions, "pinocchio_casadi_cflags", skipped)


if __name__ == "__main__":
    main()

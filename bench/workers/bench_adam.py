#!/usr/bin/env python3
"""casadyn-bench's adam worker: adam's CasADi functions (PyPI adam-robotics, BODY_FIXED
representation, the body-frame floating base of Pinocchio's free flyer) wrapped to casadyn's
inputs, checked against Pinocchio's numeric values, saved as .casadi under --work and compiled
and timed by `casadyn-bench --time-casadi` (casadyn's code generator flags, the same dlopen call
as casadyn's own functions). Prints the results as JSON on stdout.

Runs in its own environment (.venv-adam, made by setup.sh: adam's urdfdom-py would replace
urdf2casadi's urdf_parser_py in .venv), which has adam, casadi and Pinocchio's Python bindings:

    .venv-adam/bin/python bench/workers/bench_adam.py URDF [--floating] --bench build/casadyn-bench
        --work DIR [--samples N] [--repeats R] [--seed S] [--functions LIST]
        [--sizes-only | --save-only]

What adam offers, in casadyn's names (inputs as casadyn's: q with the base as position and unit
quaternion x y z w, then the joints; v with the base twist in the body frame, [linear; angular]):
  mass_matrix       adam mass_matrix_fun
  coriolis          adam coriolis_term_fun (its RNEA with gravity off at zero acceleration)
  gravity           adam gravity_term_fun
  forward_dynamics  adam aba_fun (floating base only: adam has no fixed base)
  center_of_mass    adam CoM_position_fun (floating base only: on a fixed base adam's CoM counts
                    the links fixed to the world, Pinocchio's and casadyn's do not)
adam's functions take the base as a 4 x 4 homogeneous matrix H: the wrapper builds H from q's
quaternion (the few nodes any user with a quaternion state pays). On a fixed base H is the
identity and the base twist zero, as constants, and the joint block is taken (the joint block of
the floating-base M, C v and g are the fixed-base ones); adam's ABA has no fixed base, so
forward_dynamics is reported as not offered there. adam has no inverse dynamics with
accelerations and no derivatives (a user would differentiate its SX with CasADi's AD: the
`<name>_derivatives` rows are that, one dense Jacobian per input as bench_urdf2casadi.py).

A function whose values differ from Pinocchio's (5 random samples, 1e-8 (1 + |ref|)) is not
timed: its error goes to "skipped"; where adam fails to build a robot at all, its exception
does. With --sizes-only nothing is compiled or timed: n_nodes and n_instructions only; with
--save-only the checked functions are saved under --work and not timed (bench/runners/bench_callgrind.py
times them under callgrind).
"""
import os
import sys
import warnings
from importlib.metadata import version

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import bench_common as bc  # noqa: E402

LIBRARY = "adam-compiled"
TOLERANCE = 1e-8


def quaternion_matrix(ca, x, y, z, w):
    """The rotation of a unit quaternion (Pinocchio's convention, x y z w)."""
    return ca.vertcat(
        ca.horzcat(1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)),
        ca.horzcat(2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)),
        ca.horzcat(2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)))


def adam_functions(ca, kd, n_joints, floating):
    """casadyn name -> casadi.Function with casadyn's inputs, built from adam's functions."""
    nq = n_joints + (7 if floating else 0)
    nv = n_joints + (6 if floating else 0)
    q, v, tau = ca.SX.sym("q", nq), ca.SX.sym("v", nv), ca.SX.sym("tau", nv)
    if floating:
        rotation = quaternion_matrix(ca, q[3], q[4], q[5], q[6])
        H = ca.vertcat(ca.horzcat(rotation, q[0:3]), ca.horzcat(ca.DM.zeros(1, 3), 1))
        s, vb, ds = q[7:], v[0:6], v[6:]
    else:
        H, s, vb, ds = ca.DM.eye(4), q, ca.DM.zeros(6), v
    joints = slice(0 if floating else 6, None)

    names = {id(q): "q", id(v): "v", id(tau): "tau"}

    def make(name, inputs, output):
        return ca.Function(name, inputs, [output], [names[id(x)] for x in inputs],
                           [OUTPUT[name]], {"cse": True})

    out = {}
    M = kd.mass_matrix_fun()(H, s)
    out["mass_matrix"] = make("mass_matrix", [q], M[joints, joints])
    out["coriolis"] = make("coriolis", [q, v], kd.coriolis_term_fun()(H, s, vb, ds)[joints])
    out["gravity"] = make("gravity", [q], kd.gravity_term_fun()(H, s)[joints])
    if floating:
        # adam's ABA takes the joint torques only (the base is unactuated): tau's first 6 entries
        # are not used, as in casadyn's forward_dynamics of a free flyer they must be zero.
        out["forward_dynamics"] = make("forward_dynamics", [q, v, tau],
                                       kd.aba_fun()(H, s, vb, ds, tau[6:]))
    if floating:
        # On a fixed base adam's CoM counts the links fixed to the world (its base link);
        # casadyn's and Pinocchio's do not: not the same function.
        out["center_of_mass"] = make("center_of_mass", [q], kd.CoM_position_fun()(H, s))
    return out


OUTPUT = {"mass_matrix": "M", "coriolis": "c", "gravity": "g", "forward_dynamics": "a",
          "center_of_mass": "com"}


def pinocchio_reference(pin, np, model, data, name, q, v, tau):
    if name == "mass_matrix":
        M = pin.crba(model, data, q)
        return np.triu(M) + np.triu(M, 1).T
    if name == "coriolis":
        return pin.nonLinearEffects(model, data, q, v) - pin.computeGeneralizedGravity(model, data, q)
    if name == "gravity":
        return pin.computeGeneralizedGravity(model, data, q)
    if name == "forward_dynamics":
        return pin.aba(model, data, q, v, tau)
    if name == "center_of_mass":
        return pin.centerOfMass(model, data, q)
    raise KeyError(name)


def check(pin, np, model, functions, seed):
    """name -> error message, for the functions that differ from Pinocchio's values."""
    data = model.createData()
    rng = np.random.default_rng(seed)
    errors = {}
    for _ in range(5):
        q = pin.randomConfiguration(model, -np.ones(model.nq), np.ones(model.nq))
        v = rng.uniform(-1, 1, model.nv)
        tau = rng.uniform(-1, 1, model.nv)
        if model.joints[1].shortname() == "JointModelFreeFlyer":
            tau[:6] = 0
        for name, f in functions.items():
            if name in errors:
                continue
            args = {"q": q, "v": v, "tau": tau}
            got = np.array(f(*[args[f.name_in(i)] for i in range(f.n_in())])).reshape(-1, order="F")
            ref = np.asarray(pinocchio_reference(pin, np, model, data, name, q, v, tau))
            ref = ref.reshape(-1, order="F")
            err = float(np.max(np.abs(got - ref))) if got.shape == ref.shape else float("inf")
            if not err <= TOLERANCE * (1 + float(np.max(np.abs(ref)))):
                errors[name] = "differs from Pinocchio: max error %.3g (shape %s vs %s)" % (
                    err, got.shape, ref.shape)
    return errors


def main():
    args = bc.worker_args(__doc__.split("\n")[0],
                          [(("--bench",), {"default": ""}), (("--work",), {"default": ""}),
                           (("--sizes-only",), {"action": "store_true"}),
                           (("--save-only",), {"action": "store_true"})])
    versions = {"adam": version("adam-robotics")}
    import casadi as ca
    import numpy as np
    import pinocchio as pin
    from adam.casadi import KinDynComputations
    from adam.core.constants import Representations

    model = (pin.buildModelFromUrdf(args.urdf, pin.JointModelFreeFlyer()) if args.floating
             else pin.buildModelFromUrdf(args.urdf))
    model.gravity.linear[:] = [0, 0, -9.81]  # casadyn's default, the URDF has none
    first = 2 if args.floating else 1
    joints = [model.names[i] for i in range(first, model.njoints)]
    if any(model.joints[i].nq != 1 for i in range(first, model.njoints)):
        bc.emit(LIBRARY, versions, [], "adam: only one-DOF joints (this robot has others)")
        return
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            kd = KinDynComputations(args.urdf, joints, gravity=np.array([0, 0, -9.81, 0, 0, 0]))
            kd.set_frame_velocity_representation(Representations.BODY_FIXED_REPRESENTATION)
            functions = adam_functions(ca, kd, len(joints), args.floating)
    except Exception as e:  # adam's own failure on this robot is the result
        bc.emit(LIBRARY, versions, [], "adam fails on this robot: %s: %s" % (
            type(e).__name__, " ".join(str(e).split())[:300]))
        return
    functions = {n: f for n, f in functions.items() if bc.wants(args, n) or
                 bc.wants(args, n + "_derivatives")}
    errors = check(pin, np, model, functions, args.seed)
    sizes = {}
    for name, f in functions.items():
        sizes[name] = {"n_nodes": f.n_nodes(), "n_instructions": f.n_instructions()}
    versions["adam_sizes"] = sizes
    if args.sizes_only:
        bc.emit(LIBRARY, versions, [], "; ".join("%s %s" % kv for kv in errors.items()) or None)
        return
    if not args.work or not (args.bench or args.save_only):
        sys.exit("bench_adam.py: --work and --bench are required unless --sizes-only")
    import shutil
    shutil.rmtree(args.work, ignore_errors=True)
    os.makedirs(args.work)
    written = 0
    for name, f in functions.items():
        if name in errors:
            continue
        for deriv in (False, True):
            full = name + ("_derivatives" if deriv else "")
            if not bc.wants(args, full):
                continue
            g = jacobian_function(ca, f) if deriv else f
            g.save(os.path.join(args.work, full + ".casadi"))
            written += 1
    skipped = "; ".join("%s: %s" % kv for kv in errors.items()) or None
    if not written or args.save_only:
        bc.emit(LIBRARY, versions, [], skipped)
        return
    bc.time_casadi(args, LIBRARY, versions, "adam_cflags", skipped)


def jacobian_function(ca, f):
    """One dense Jacobian per (output, input), as bench/runners/compare_urdf2casadi.py builds them for
    urdf2casadi: what a user differentiating adam's SX with CasADi gets (q's raw entries)."""
    xs = f.sx_in()
    ys = f.call(xs)
    outs, names = [], []
    for i, y in enumerate(ys):
        for j, x in enumerate(xs):
            outs.append(ca.densify(ca.jacobian(y, x)))
            names.append("d%s_d%s" % (f.name_out(i), f.name_in(j)))
    return ca.Function(f.name() + "_derivatives", xs, outs, [f.name_in(j) for j in range(f.n_in())],
                       names, {"cse": True})


if __name__ == "__main__":
    main()

"""casadyn's derivative functions against Pinocchio 4.1's analytical derivatives.

Each `<name>_derivatives` output against crosscheck.PinocchioRobot.derivatives, in casadyn's
layout (joints mapped by name), with q in the tangent space on both sides (nv columns, column
k = d/de f(q + e e_k), also for the floating base: Pinocchio's free flyer is casadyn's
`root_joint`):
- inverse_dynamics(_fext): computeRNEADerivatives(model, data, q, v, a[, fext]) -> dtau_dq,
  dtau_dv, dtau_da = M; dtau_df_ext = -[J_b^T] (LOCAL joint Jacobians, see wrench_jacobian);
- forward_dynamics(_fext), forward_dynamics_crba: computeABADerivatives(q, v, tau[, fext]) ->
  da_dq, da_dv, da_dtau = Minv; da_df_ext = Minv [J_b^T];
- coriolis: computeRNEADerivatives with a = 0 and gravity zero -> dc_dq, dc_dv;
- gravity: computeGeneralizedGravityDerivatives -> dg_dq.
f_ext: column b of casadyn's f_ext (body b's wrench [f; n] in its link frame, about its origin)
is pin.Force on the Pinocchio joint of body b's joint (PinocchioRobot.fext, by name).

Two paths of casadyn: the generated functions (`casadyn generate --no-compile`, the .casadi
files evaluated by CasADi's virtual machine) on fixed-base robots, a tree with every joint
type (mixed_joints: planar, continuous, a floating joint inside the tree) and the floating
solo12, anymal and Talos; and the numeric path (`casadyn eval --function <name>_derivatives`,
analytical on double) on every robot of crosscheck.ROBOTS and the CI chains.

Pass: |ours - Pinocchio| <= 1e-9 (1 + max |Pinocchio|) per output and sample, 10 samples per
robot and path (fixed seeds; make_samples: v in [-2, 2], a in [-3, 3], tau and f_ext in
[-5, 5]). Measured worst: forward dynamics 4.5e-12 (da_dq, chain_60dof, numeric; 1.1e-12
generated, solo12), inverse dynamics, coriolis and gravity 5e-15.
"""
import casadi as ca
import numpy as np
import pytest

from oracles import crosscheck as c  # tests/oracles/crosscheck.py

GENERATED = ["ur5_mod", "snake_robot", "ur5", "panda", "double_pendulum", "chain_7dof",
             "mixed_joints", "solo12_floating", "anymal_floating", "talos_floating"]
NUMERIC = c.ROBOTS + [c.chain(n) for n in c.CI_CHAINS]
FUNCTIONS = c.derivative_functions()
OUTPUTS = {  # what each function's _derivatives has, Pinocchio's reference for every one
    "inverse_dynamics": ["dtau_dq", "dtau_dv", "dtau_da"],
    "inverse_dynamics_fext": ["dtau_dq", "dtau_dv", "dtau_da", "dtau_df_ext"],
    "forward_dynamics": ["da_dq", "da_dv", "da_dtau"],
    "forward_dynamics_fext": ["da_dq", "da_dv", "da_dtau", "da_df_ext"],
    "forward_dynamics_crba": ["da_dq", "da_dv", "da_dtau"],
    "coriolis": ["dc_dq", "dc_dv"],
    "gravity": ["dg_dq"],
}
TOL = 1e-9
N_SAMPLES = 10


def casadi_outputs(function: ca.Function, inputs: list[dict]) -> list[dict]:
    """A generated function on each input dict: f_ext goes in as CasADi's 6 x nb."""
    out = []
    for x in inputs:
        args = {k: (np.asarray(v).T if k == "f_ext" else np.asarray(v)) for k, v in x.items()}
        assert set(args) == set(function.name_in()), (sorted(args), function.name_in())
        out.append({k: np.array(v) for k, v in function.call(args).items()})
    return out


@pytest.fixture(scope="module", params=GENERATED)
def generated(request, tmp_path_factory, casadyn):
    robot = c.robot_by_name(request.param)
    out = tmp_path_factory.mktemp(robot.name)
    names = [f"{fn}_derivatives" for fn in FUNCTIONS]
    casadyn.ok("generate", "--no-derivative-symbols", robot.path, *(["--floating"] if robot.floating else []), "--out", out,
               "--no-compile", "--functions", ",".join(names), timeout=600)
    return robot, {name: ca.Function.load(str(out / f"{name}.casadi")) for name in names}


def check(results: list, robot) -> None:
    compared = {r.function for r in results}
    expected = {f"{fn}_derivatives.{o}" for fn in FUNCTIONS for o in OUTPUTS[fn]}
    assert compared == expected, f"{robot.name}: compared {sorted(compared ^ expected)}"
    assert all(r.n == N_SAMPLES for r in results)
    bad = [str(r) for r in results if not r.ok(TOL)]
    assert not bad, "\n".join(bad)


def test_generated_derivatives_equal_pinocchio(generated):
    robot, functions = generated
    results = c.pinocchio_derivative_results(
        robot, N_SAMPLES, seed=21,
        ours=lambda fn, inputs: casadi_outputs(functions[f"{fn}_derivatives"], inputs))
    check(results, robot)


@pytest.mark.parametrize("robot", NUMERIC, ids=lambda r: r.name)
def test_numeric_derivatives_equal_pinocchio(robot):
    """`casadyn eval --function <name>_derivatives`: the analytical derivatives on double."""
    check(c.pinocchio_derivative_results(robot, N_SAMPLES, seed=23), robot)


def test_the_derivative_comparison_detects_small_errors():
    """Not a tautology, on the floating solo12 through eval: the same comparison fails against
    a Pinocchio model with one body's mass changed by 1e-6 relative, with the base's linear
    and angular columns of v exchanged, and (for the _fext functions) with f_ext left out."""
    robot = c.robot_by_name("solo12_floating")
    samples = c.make_samples(c.info(robot.path, True), 3, seed=25, tau=True)
    fns = ["inverse_dynamics", "inverse_dynamics_fext", "forward_dynamics_fext", "gravity"]
    ours = {fn: c.evaluate(robot.path, f"{fn}_derivatives",
                           [c.inputs_of(fn, s) for s in samples], True) for fn in fns}

    def worst(p, fn, out, s_of=lambda s: s):
        return c.compare("", "", "", [o[out] for o in ours[fn]],
                         [p.derivatives(fn, s_of(s))[out] for s in samples]).max_rel

    p = c.PinocchioRobot(robot)
    for fn, out in (("inverse_dynamics", "dtau_dq"), ("gravity", "dg_dq"),
                    ("inverse_dynamics_fext", "dtau_df_ext")):
        assert worst(p, fn, out) <= TOL, (fn, out)
    jid = p.body_joint[2]
    inertia = p.model.inertias[jid]
    inertia.mass = inertia.mass * (1 + 1e-6)
    p.model.inertias[jid] = inertia
    p.data = p.model.createData()
    for fn, out in (("inverse_dynamics", "dtau_dq"), ("gravity", "dg_dq")):
        assert worst(p, fn, out) > 10 * TOL, (fn, out)
    p = c.PinocchioRobot(robot)
    p.v_map[[0, 1, 2, 3, 4, 5]] = p.v_map[[3, 4, 5, 0, 1, 2]]
    assert worst(p, "inverse_dynamics", "dtau_dq") > 10 * TOL
    p = c.PinocchioRobot(robot)
    no_fext = lambda s: {**s, "f_ext": np.zeros_like(s["f_ext"])}  # noqa: E731
    for fn, out in (("inverse_dynamics_fext", "dtau_dq"), ("forward_dynamics_fext", "da_dq")):
        assert worst(p, fn, out) <= TOL, (fn, out)
        assert worst(p, fn, out, no_fext) > 10 * TOL, (fn, out)

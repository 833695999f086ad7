"""The Python package's catalogue functions, symbolic (robot.function, on Python's casadi) and
numeric (robot.evaluate, the library's double path), against the CLI's `casadyn eval` and
against Pinocchio's Python bindings, on example-robot-data's UR5 and Panda and the floating
Solo12. Every catalogue kind on every robot, frame kinds at two links; derivatives: every kind
on the UR5 (frame kinds at one link), the analytical ones and integrate/difference on the others,
and _derivatives_raw on the floating base. The kinds that need a function option (contacts,
fext_frames) are in test_options.py; pseudo_inertia and inertial_parameters_from_log_cholesky
take random pi and theta (log-Cholesky theta in [-1, 1]).

Pass: |python - cli| <= 1e-12 (1 + max |cli|) for the numeric path (the same C++ code),
1e-9 for the symbolic function, |python - Pinocchio| <= 1e-9 (1 + max |Pinocchio|).
"""
from __future__ import annotations

import functools

import casadi
import numpy as np
import pytest

import casadyn
from oracles import crosscheck as peers  # tests/oracles/crosscheck.py

N = 4
ROBOTS = ["ur5", "panda", "solo12_floating"]
ANALYTICAL = ["inverse_dynamics", "inverse_dynamics_fext", "forward_dynamics",
              "forward_dynamics_fext", "forward_dynamics_crba", "coriolis", "gravity"]


@functools.lru_cache(maxsize=None)
def case(name: str):
    """(crosscheck robot, casadyn.Robot, Pinocchio robot, samples with tau = Pinocchio's ID)."""
    r = peers.robot_by_name(name)
    robot = casadyn.Robot(r.path, floating_base=r.floating)
    pr = peers.PinocchioRobot(r)
    samples = peers.make_samples(pr.info, N, seed=11)
    rng = np.random.default_rng(12)
    for s in samples:
        s["tau"] = pr.tau(s)
        s["pi"] = robot.inertial_parameters * rng.uniform(0.5, 1.5, 10 * robot.nb)
        s["theta"] = rng.uniform(-1, 1, 10 * robot.nb)
    return r, robot, pr, samples


def two_frames(robot: casadyn.Robot) -> list[str]:
    """Two links: the last leaf link, and the root link (world-fixed for a fixed base)."""
    leaves = [f["name"] for f in robot.frames if f["body"] >= 0]
    return [leaves[-1], robot.frames[0]["name"]]


def functions_of(name: str) -> list[str]:
    _, robot, _, _ = case(name)
    kinds = [e["kind"] for e in robot.catalogue if not peers.needs_function_options(e)]
    per_frame = {e["kind"] for e in robot.catalogue if e["per_frame"]}
    plain = [k for k in kinds if k not in per_frame]
    frame_kinds = [k for k in kinds if k in per_frame]
    frames = two_frames(robot)
    out = plain + [f"{k}:{f}" for k in frame_kinds for f in frames]
    if name == "ur5":
        out += [f"{k}:derivatives" for k in plain]
        out += [f"{k}:{frames[0]}:derivatives" for k in frame_kinds]
    else:
        out += [f"{k}:derivatives" for k in ANALYTICAL + ["integrate", "difference"]]
        out += [f"jacobian:{frames[0]}:derivatives"]
    if robot.floating_base:
        out += ["inverse_dynamics:derivatives_raw", f"pose:{frames[0]}:derivatives_raw"]
    return out


CASES = [(r, f) for r in ROBOTS for f in functions_of(r)]


def python_inputs(robot: casadyn.Robot, function: str, sample: dict) -> list:
    """The sample's inputs in the function's order, f_ext as the catalogue's (6, nb)."""
    return [np.asarray(sample[i["name"]]).T if i["name"] == "f_ext" else sample[i["name"]]
            for i in robot.describe(function)["inputs"]]


def as_tuple(x) -> tuple:
    return x if isinstance(x, tuple) else (x,)


def symbolic_call(f: casadi.Function, robot: casadyn.Robot, function: str, inputs: list) -> tuple:
    """f on Python's casadi, outputs shaped as evaluate's (scalar float, vector (n,), matrix)."""
    out = f.call([casadi.DM(np.asarray(x, float)) for x in inputs])
    shaped = []
    for y, o in zip(out, robot.describe(function)["outputs"]):
        y = np.array(casadi.DM(y).full())
        shaped.append(float(y[0, 0]) if o["shape"] == "scalar" else
                      y[:, 0] if o["shape"] == "vector" else y)
    return tuple(shaped)


def check(label: str, ours: list, theirs: list, tol: float) -> None:
    result = peers.compare(*label.split("|"), ours, theirs)
    assert result.ok(tol), str(result)


@pytest.mark.parametrize("name,function", CASES, ids=[f"{r}-{f}" for r, f in CASES])
def test_python_equals_the_cli(name, function):
    r, robot, _, samples = case(name)
    info = robot.describe(function)
    outputs = [o["name"] for o in info["outputs"]]
    cli_inputs = [{i["name"]: s[i["name"]] for i in info["inputs"]} for s in samples]
    cli = peers.evaluate(r.path, function, cli_inputs, r.floating)
    f = robot.function(function)
    # named inputs and outputs as the catalogue
    assert f.name_in() == [i["name"] for i in info["inputs"]]
    assert f.name_out() == outputs
    assert f.name() == info["name"] and isinstance(f, casadi.Function) and f.is_a("SXFunction")
    numeric = [as_tuple(robot.evaluate(function, *python_inputs(robot, function, s)))
               for s in samples]
    symbolic = [symbolic_call(f, robot, function, python_inputs(robot, function, s))
                for s in samples]
    for k, out in enumerate(outputs):
        theirs = [c[out] for c in cli]
        check(f"{name}|{function}.{out}|cli (numeric)", [n[k] for n in numeric], theirs, 1e-12)
        check(f"{name}|{function}.{out}|cli (symbolic)", [s[k] for s in symbolic], theirs, 1e-9)


def pinocchio_value(pr, function: str, sample: dict, robot: casadyn.Robot):
    """Pinocchio's value of a catalogue function (its outputs by name for derivatives)."""
    pin, m = pr.pin, pr.model
    kind, _, rest = function.partition(":")
    if rest.endswith("derivatives"):
        return pr.derivatives(kind, sample)
    blocks = range(robot.nb)  # pi's 10 per body (the robots have no planar joint: no map)
    assert not pr.link_in_joint
    if kind == "base_regressor":  # the regressor's independent columns
        return {"Y_b": pr.evaluate("regressor", sample)[:, robot.base_parameters["columns"]]}
    if kind == "pseudo_inertia":
        return {"J": np.hstack([pin.PseudoInertia.FromDynamicParameters(
            sample["pi"][10 * b:10 * b + 10]).toMatrix() for b in blocks])}
    if kind == "inertial_parameters_from_log_cholesky":
        return {"pi": np.concatenate([pin.LogCholeskyParameters(
            sample["theta"][10 * b:10 * b + 10]).toDynamicParameters() for b in blocks])}
    if kind == "integrate":
        return {"q_next": pin.integrate(m, pr.q(sample["q"]), pr.v(sample["dv"]))}
    if kind == "difference":
        return {"dv": pr.vec(pin.difference(m, pr.q(sample["q0"]), pr.q(sample["q1"])))}
    out = peers.output_of(kind)
    return {out: pr.evaluate(kind, sample, rest or None)}


PINOCCHIO_DERIVATIVES = set(ANALYTICAL + ["integrate", "difference"])
PIN_CASES = [(r, f) for r, f in CASES
             if not f.endswith("derivatives_raw")
             and (not f.endswith(":derivatives") or f.split(":")[0] in PINOCCHIO_DERIVATIVES)]


@pytest.mark.parametrize("name,function", PIN_CASES, ids=[f"{r}-{f}" for r, f in PIN_CASES])
def test_python_equals_pinocchio(name, function):
    _, robot, pr, samples = case(name)
    info = robot.describe(function)
    f = robot.function(function)
    for k, o in enumerate(info["outputs"]):
        theirs, ours_n, ours_s = [], [], []
        for s in samples:
            inputs = python_inputs(robot, function, s)
            value = np.asarray(pinocchio_value(pr, function, s, robot)[o["name"]])
            if o["name"] == "q_next":  # casadyn's layout into Pinocchio's (same for these robots)
                ours_n.append(pr.q(as_tuple(robot.evaluate(function, *inputs))[k]))
                ours_s.append(pr.q(symbolic_call(f, robot, function, inputs)[k]))
            else:
                ours_n.append(as_tuple(robot.evaluate(function, *inputs))[k])
                ours_s.append(symbolic_call(f, robot, function, inputs)[k])
            theirs.append(value.reshape(np.shape(ours_n[-1])))
        check(f"{name}|{function}.{o['name']}|pinocchio (numeric)", ours_n, theirs, peers.TOL)
        check(f"{name}|{function}.{o['name']}|pinocchio (symbolic)", ours_s, theirs, peers.TOL)


def test_every_kind_is_covered():
    """Every kind here but those that need a function option (test_options.py)."""
    for name in ROBOTS:
        _, robot, _, _ = case(name)
        kinds = {f.split(":")[0] for f in functions_of(name)}
        assert kinds == {e["kind"] for e in robot.catalogue
                         if not peers.needs_function_options(e)}
        compared = {f.split(":")[0] for r, f in PIN_CASES if r == name}
        assert compared == kinds  # every kind also against Pinocchio

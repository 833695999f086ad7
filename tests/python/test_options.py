"""The function options of the Python package (robot.function, evaluate, describe, generate:
contacts, fext_frames, symbolic_parameters) against the CLI's `casadyn eval` with the same
options (--contacts, --fext-frames) and against Pinocchio's Python bindings, and
Robot.inertial_parameters / base_parameters against Pinocchio.

- forward_dynamics_contact and impulse_dynamics (Solo12 floating, 3d feet; Panda, a 6d hand)
  against pin.forwardDynamics(q, v, tau, J, gamma) and pin.impulseDynamics(q, v, J, 0), as in
  tests/peers/test_pinocchio_legged.py;
- inverse/forward_dynamics_fext_frames (a frame twice, a link fixed to the world included)
  against Pinocchio's rnea / aba with each world wrench moved to its joint;
- regressor against computeJointTorqueRegressor (crosscheck's column mapping), Y pi = RNEA,
  Y_b K pi = RNEA with the Robot's attributes;
- symbolic_parameters=True: pi the last input, and at the URDF's pi every function equals the
  function without it; dtau_dpi of ID's derivatives equals Pinocchio's regressor;
- bad options raise ValueError;
- payloads, friction_parameters, symbolic_gravity against Pinocchio (a payload as a fixed
  child link, model.armature, a tilted model.gravity) and the closed-form joint friction.
- the model options lock= and mimic=True (the CLI's --lock, --mimic) against Pinocchio's
  buildReducedModel and mimic model (crosscheck.PinocchioRobot) and the CLI; bad ones raise.

Pass: |python - cli| <= 1e-12 (1 + max |cli|) on the numeric path (the same C++ code), 1e-9
on the symbolic function; |python - Pinocchio| <= 1e-9 (1 + max |Pinocchio|).
"""
from __future__ import annotations

import functools
import json

import casadi
import numpy as np
import pytest

import casadyn
from oracles import crosscheck as peers  # tests/oracles/crosscheck.py

N = 3
CONTACTS = {"solo12_floating": ["FL_FOOT:3d", "HR_FOOT:3d", "HL_FOOT:3d"],
            "panda": ["panda_hand:6d"]}
FEXT_FRAMES = {"solo12_floating": ["FL_FOOT", "FR_FOOT", "HR_FOOT"],
               "panda": ["panda_hand", "panda_link0", "panda_hand"]}


@functools.lru_cache(maxsize=None)
def case(name: str):
    """(crosscheck robot, casadyn.Robot, Pinocchio robot, samples with tau, f_frames)."""
    r = peers.robot_by_name(name)
    robot = casadyn.Robot(r.path, floating_base=r.floating)
    pr = peers.PinocchioRobot(r)
    samples = peers.make_samples(pr.info, N, seed=31, tau=True)
    rng = np.random.default_rng(32)
    for s in samples:
        s["f_frames"] = rng.uniform(-20, 20, (len(FEXT_FRAMES.get(name, [])), 6))
    return r, robot, pr, samples


def close(ours, theirs, tol, what):
    ours, theirs = np.asarray(ours, float), np.asarray(theirs, float)
    assert ours.shape == theirs.shape, (what, ours.shape, theirs.shape)
    err = np.max(np.abs(ours - theirs)) if ours.size else 0.0
    assert err <= tol * (1 + np.max(np.abs(theirs), initial=0.0)), f"{what}: {err:.3g}"


def cli_eval(r, function, samples, keys, *options):
    """casadyn eval with these options: outputs by name, f_frames as the CLI's rows."""
    stdin = "".join(json.dumps({k: np.asarray(s[k]).tolist() for k in keys}) + "\n"
                    for s in samples)
    flo = ["--floating"] if r.floating else []
    out = peers._run(["eval", str(r.path), "--function", function, *flo, *options], stdin)
    return [{k: np.asarray(v, float) for k, v in json.loads(line).items()}
            for line in out.splitlines()]


def arg(sample: dict, name: str):
    """The sample's input `name` as the catalogue takes it (f_frames: (6, k), a column each)."""
    return sample[name].T if name == "f_frames" else sample[name]


def python_and_cli(name, function, option: dict, cli_option: list):
    """robot.evaluate (one batch), robot.function per sample and the CLI, output by output:
    returns the CLI's outputs per sample after checking Python's against them."""
    r, robot, _, samples = case(name)
    info = robot.describe(function, **option)
    keys = [i["name"] for i in info["inputs"]]
    batch = [np.stack([arg(s, k) for s in samples]) for k in keys]
    numeric = robot.evaluate(function, *batch, **option)
    numeric = numeric if isinstance(numeric, tuple) else (numeric,)
    f = robot.function(function, **option)
    assert f.name_in() == keys and f.name_out() == [o["name"] for o in info["outputs"]]
    cli = cli_eval(r, function, samples, keys, *cli_option)
    for j, s in enumerate(samples):
        symbolic = f.call([casadi.DM(arg(s, k)) for k in keys])
        for k, o in enumerate(info["outputs"]):
            theirs = cli[j][o["name"]]
            close(numeric[k][j], theirs, 1e-12, f"{name} {function}.{o['name']} numeric")
            close(np.asarray(symbolic[k]).reshape(theirs.shape), theirs, 1e-9,
                  f"{name} {function}.{o['name']} symbolic")
    return cli


@pytest.mark.parametrize("name", sorted(CONTACTS))
def test_contact_functions_equal_the_cli_and_pinocchio(name):
    r, robot, pr, samples = case(name)
    pin, m, d = pr.pin, pr.model, pr.data
    option = {"contacts": CONTACTS[name]}
    cli_option = ["--contacts", ",".join(CONTACTS[name])]
    fd = python_and_cli(name, "forward_dynamics_contact", option, cli_option)
    imp = python_and_cli(name, "impulse_dynamics", option, cli_option)
    contacts = [spec.rsplit(":", 1) for spec in CONTACTS[name]]
    for s, o, i in zip(samples, fd, imp):
        q, v = pr.q(s["q"]), pr.v(s["v"])
        J, gamma = pr.contact_jacobian_and_drift(q, v, contacts)
        a_ref = pr.vec(pin.forwardDynamics(m, d, q, v, pr.v(s["tau"]), J, gamma))
        close(o["a"], a_ref, peers.TOL, f"{name} a")
        close(o["lambda"], d.lambda_c, peers.TOL, f"{name} lambda")
        v_ref = pr.vec(pin.impulseDynamics(m, d, q, v, J, 0.0))
        close(i["v_plus"], v_ref, peers.TOL, f"{name} v_plus")
        close(i["impulse"], d.impulse_c, peers.TOL, f"{name} impulse")
    # the same function from (link, dim) pairs and from one comma-separated str
    pairs = [(link, int(dim[0])) for link, dim in contacts]
    assert str(robot.function("forward_dynamics_contact", contacts=pairs)) == \
        str(robot.function("forward_dynamics_contact", contacts=",".join(CONTACTS[name])))


@pytest.mark.parametrize("name", sorted(FEXT_FRAMES))
def test_fext_frames_functions_equal_the_cli_and_pinocchio(name):
    r, robot, pr, samples = case(name)
    pin, m, d = pr.pin, pr.model, pr.data
    frames = FEXT_FRAMES[name]
    option = {"fext_frames": frames}
    cli_option = ["--fext-frames", ",".join(frames)]
    info = robot.describe("inverse_dynamics_fext_frames", **option)
    assert info["inputs"][-1] == {"name": "f_frames", "rows": 6, "cols": len(frames),
                                  "shape": "matrix", "configuration": False}
    tau = python_and_cli(name, "inverse_dynamics_fext_frames", option, cli_option)
    acc = python_and_cli(name, "forward_dynamics_fext_frames", option, cli_option)
    for s, t, a in zip(samples, tau, acc):
        q, v = pr.q(s["q"]), pr.v(s["v"])
        pin.framesForwardKinematics(m, d, q)
        fext = [pin.Force.Zero() for _ in range(m.njoints)]
        for link, w in zip(frames, s["f_frames"]):
            fid = pr.frame_id(link)
            jid = m.frames[fid].parentJoint
            at_origin = pin.SE3(np.eye(3), d.oMf[fid].translation).act(pin.Force(w))
            fext[jid] = fext[jid] + d.oMi[jid].actInv(at_origin)
        close(t["tau"], pr.vec(pin.rnea(m, d, q, v, pr.v(s["a"]), fext)), peers.TOL,
              f"{name} tau")
        close(a["a"], pr.vec(pin.aba(m, d, q, v, pr.v(s["tau"]), fext, pin.Convention.LOCAL)),
              peers.TOL, f"{name} a")


def test_contact_derivatives_equal_the_cli():
    """forward_dynamics_contact_derivatives (CasADi's AD) through Python, with the option."""
    python_and_cli("panda", "forward_dynamics_contact_derivatives",
                   {"contacts": CONTACTS["panda"]}, ["--contacts", ",".join(CONTACTS["panda"])])


@pytest.mark.parametrize("name", ["ur5", "solo12_floating"])
def test_regressor_and_parameters_equal_pinocchio(name):
    _, robot, pr, samples = case(name)
    pi = robot.inertial_parameters
    assert pi.shape == (10 * robot.nb,)
    close(pi, pr.inertial_parameters(), 1e-12, f"{name} inertial_parameters")
    base = robot.base_parameters
    K = base["matrix"]
    assert K.shape == (base["count"], pi.size) and len(base["columns"]) == base["count"]
    batch = [np.stack([s[k] for s in samples]) for k in ("q", "v", "a")]
    Y = robot.evaluate("regressor", *batch)
    Y_b = robot.evaluate("base_regressor", *batch)
    f = robot.function("regressor")
    for j, s in enumerate(samples):
        ref = pr.evaluate("regressor", s)
        close(Y[j], ref, 1e-10, f"{name} regressor (numeric)")
        close(np.asarray(f(s["q"], s["v"], s["a"])), ref, 1e-10, f"{name} regressor (symbolic)")
        tau = pr.evaluate("inverse_dynamics", s)
        close(Y[j] @ pi, tau, 1e-10, f"{name} Y pi = RNEA")
        close(Y_b[j] @ (K @ pi), tau, 1e-10, f"{name} Y_b K pi = RNEA")


def test_identification_options_equal_pinocchio_and_the_cli():
    """payloads, friction_parameters, symbolic_gravity through Python: the regressor with a
    payload and friction columns and ID with a tilted gravity_vector against Pinocchio (its
    regressor, model.gravity tilted) and the closed-form friction; the same numbers as
    `casadyn eval` with --payload, --friction-parameters, --symbolic-gravity."""
    r, robot, pr, samples = case("ur5")
    g = (1.2, -2.1, -9.4)
    tilted = peers.PinocchioRobot(r, gravity=g)
    opts = {"payloads": ["tool0"], "friction_parameters": True}
    f = robot.function("regressor", **opts)
    assert f.size_out(0) == (6, 60 + 10 + 18)
    fv, fc, ia = np.linspace(0.1, 0.6, 6), np.linspace(1.0, 0.5, 6), np.linspace(0.2, 0.05, 6)
    pi = np.concatenate([pr.inertial_parameters(), np.zeros(10), fv, fc, ia])
    cli = cli_eval(r, "regressor", samples, ["q", "v", "a"], "--payload", "tool0",
                   "--friction-parameters")
    idg = robot.function("inverse_dynamics", symbolic_gravity=True)
    assert [idg.name_in(i) for i in range(idg.n_in())] == ["q", "v", "a", "gravity_vector"]
    for s, c in zip(samples, cli):
        Y = robot.evaluate("regressor", s["q"], s["v"], s["a"], **opts)
        close(Y, c["Y"], 1e-12, "regressor python vs cli")
        close(np.asarray(f(s["q"], s["v"], s["a"])), Y, 1e-9, "regressor symbolic")
        close(Y[:, :60], pr.evaluate("regressor", s), 1e-10, "bodies' columns")
        v, a = s["v"], s["a"]
        close(Y @ pi, pr.evaluate("inverse_dynamics", s) + ia * a + fv * v +
              fc * np.tanh(v / 0.01), 1e-10, "[Y Y_f] [pi; pi_f]")
        close(robot.evaluate("inverse_dynamics", s["q"], v, a, np.array(g),
                             symbolic_gravity=True),
              tilted.evaluate("inverse_dynamics", s), 1e-9, "tilted gravity")


INERTIA_KINDS = ["inverse_dynamics", "forward_dynamics", "mass_matrix", "coriolis", "gravity",
                 "kinetic_energy", "potential_energy", "center_of_mass", "coriolis_matrix",
                 "inverse_dynamics_derivatives", "forward_dynamics_contact", "impulse_dynamics",
                 "inverse_dynamics_fext_frames", "forward_dynamics_fext_frames",
                 "center_of_mass_velocity", "centroidal_momentum", "centroidal_momentum_matrix"]


@pytest.mark.parametrize("name", ["panda", "solo12_floating"])
def test_symbolic_parameters_at_the_urdf_pi_equal_the_function_without(name):
    _, robot, pr, samples = case(name)
    pi = robot.inertial_parameters
    option = {"contacts": CONTACTS[name], "fext_frames": FEXT_FRAMES[name]}
    for function in INERTIA_KINDS:
        plain = robot.describe(function, **option)
        info = robot.describe(function, symbolic_parameters=True, **option)
        assert info["inputs"][:-1] == plain["inputs"], function
        assert info["inputs"][-1] == {"name": "pi", "rows": pi.size, "cols": 1,
                                      "shape": "vector", "configuration": False}
        assert not info["analytical"]
        f = robot.function(function, symbolic_parameters=True, **option)
        g = robot.function(function, **option)
        assert f.name_in() == [i["name"] for i in info["inputs"]]
        assert f.name_in()[-1] == "pi" and f.n_in() == g.n_in() + 1
        for s in samples[:2]:
            x = [arg(s, i["name"]) for i in plain["inputs"]]
            with_pi = f.call([*map(casadi.DM, x), casadi.DM(pi)])
            without = g.call(list(map(casadi.DM, x)))
            for k in range(g.n_out()):  # the outputs of g first, then d<out>_dpi
                close(np.asarray(with_pi[k]), np.asarray(without[k]), 1e-9,
                      f"{name} {function}.{g.name_out()[k]}")
            numeric = robot.evaluate(function, *x, pi, symbolic_parameters=True, **option)
            numeric = numeric if isinstance(numeric, tuple) else (numeric,)
            reference = robot.evaluate(function, *x, **option)
            reference = reference if isinstance(reference, tuple) else (reference,)
            for k in range(len(reference)):
                close(numeric[k], reference[k], 1e-9, f"{name} {function} evaluate")
            if function == "inverse_dynamics_derivatives":
                # d tau / d pi is the regressor
                assert info["outputs"][-1]["name"] == "dtau_dpi"
                close(numeric[-1], pr.evaluate("regressor", s), peers.TOL,
                      f"{name} dtau_dpi = Pinocchio's regressor")
    # kinds that do not depend on inertia take no pi
    frame = robot.frames[-1]["name"]
    assert "pi" not in robot.function(f"jacobian:{frame}", symbolic_parameters=True).name_in()


def test_symbolic_parameters_at_other_pi_equal_pinocchio():
    """At a random physically consistent pi (log-Cholesky theta in [-1, 1]), the functions
    with symbolic_parameters equal Pinocchio's with its inertias set to pi (Solo12 floating):
    inverse dynamics, the contact functions, fext_frames and the centroidal momentum."""
    name = "solo12_floating"
    r, robot, _, samples = case(name)
    pr = peers.PinocchioRobot(r)  # its own: its inertias are changed
    pin, m = pr.pin, pr.model
    rng = np.random.default_rng(33)
    pi = robot.evaluate("inertial_parameters_from_log_cholesky", rng.uniform(-1, 1, 10 * robot.nb))
    for b, jid in enumerate(pr.body_joint):
        m.inertias[jid] = pin.Inertia.FromDynamicParameters(pr.parameter_map(b) @ pi[10 * b:10 * b + 10])
    d = pr.data = m.createData()
    assert np.max(np.abs(pi - robot.inertial_parameters)) > 0.1  # other inertias indeed
    option = {"contacts": CONTACTS[name], "fext_frames": FEXT_FRAMES[name],
              "symbolic_parameters": True}
    contacts = [spec.rsplit(":", 1) for spec in CONTACTS[name]]

    def ours(function, s):
        keys = [i["name"] for i in robot.describe(function, **option)["inputs"]]
        assert keys[-1] == "pi"
        return robot.evaluate(function, *[arg(s, k) for k in keys[:-1]], pi, **option)

    for s in samples:
        q, v = pr.q(s["q"]), pr.v(s["v"])
        close(ours("inverse_dynamics", s), pr.evaluate("inverse_dynamics", s), peers.TOL, "ID")
        J, gamma = pr.contact_jacobian_and_drift(q, v, contacts)
        a, lam = ours("forward_dynamics_contact", s)
        close(a, pr.vec(pin.forwardDynamics(m, d, q, v, pr.v(s["tau"]), J, gamma)), peers.TOL,
              "forward_dynamics_contact a")
        close(lam, d.lambda_c, peers.TOL, "forward_dynamics_contact lambda")
        v_plus, impulse = ours("impulse_dynamics", s)
        close(v_plus, pr.vec(pin.impulseDynamics(m, d, q, v, J, 0.0)), peers.TOL, "v_plus")
        close(impulse, d.impulse_c, peers.TOL, "impulse")
        pin.framesForwardKinematics(m, d, q)
        fext = [pin.Force.Zero() for _ in range(m.njoints)]
        for link, w in zip(FEXT_FRAMES[name], s["f_frames"]):
            fid = pr.frame_id(link)
            jid = m.frames[fid].parentJoint
            at_origin = pin.SE3(np.eye(3), d.oMf[fid].translation).act(pin.Force(w))
            fext[jid] = fext[jid] + d.oMi[jid].actInv(at_origin)
        close(ours("inverse_dynamics_fext_frames", s),
              pr.vec(pin.rnea(m, d, q, v, pr.v(s["a"]), fext)), peers.TOL, "ID fext_frames")
        close(ours("centroidal_momentum", s), pr.evaluate("centroidal_momentum", s), peers.TOL,
              "centroidal_momentum")


def test_generate_takes_the_options(tmp_path):
    _, robot, _, _ = case("panda")
    lib = robot.generate(tmp_path / "a", derivative_symbols=False, functions=["inverse_dynamics", "impulse_dynamics",
                                                    "inverse_dynamics_fext_frames"],
                         compile=False, contacts=CONTACTS["panda"],
                         fext_frames=FEXT_FRAMES["panda"], symbolic_parameters=True)
    assert lib.manifest["contacts"] == CONTACTS["panda"]
    assert lib.manifest["fext_frames"] == FEXT_FRAMES["panda"]
    assert lib.manifest["symbolic_parameters"] is True
    assert lib["inverse_dynamics"].name_in() == ["q", "v", "a", "pi"]
    assert lib["impulse_dynamics"].name_in() == ["q", "v", "pi"]
    assert lib["inverse_dynamics_fext_frames"].sparsity_in(3).shape == (6, 3)
    with pytest.raises(ValueError, match="needs contacts"):
        robot.generate(tmp_path / "b", derivative_symbols=False, functions=["impulse_dynamics"], compile=False)
    with pytest.raises(ValueError, match="rank-deficient"):
        robot.generate(tmp_path / "c", derivative_symbols=False, functions=["inverse_dynamics"], compile=False,
                       contacts=["panda_link0:3d"])


def test_bad_options_raise():
    _, robot, _, _ = case("solo12_floating")
    q = np.zeros(robot.nq)
    q[6] = 1.0
    v = np.zeros(robot.nv)
    fd = "forward_dynamics_contact"
    for contacts, message in [(["FL_FOOT:6d", "FL_FOOT:3d"], "rank-deficient"),
                              (["base_link:6d", "FL_FOOT:6d", "FR_FOOT:6d"], "rank-deficient"),
                              (["no_such_link:3d"], "no_such_link"),
                              (["FL_FOOT:4d"], "LINK:3d or LINK:6d"),
                              (["FL_FOOT"], "LINK:3d or LINK:6d"),
                              ([("FL_FOOT", 3.5)], "LINK:3d"),
                              ([42], "LINK:3d"),
                              ([], "needs contacts")]:
        for call in (lambda: robot.describe(fd, contacts=contacts),
                     lambda: robot.function(fd, contacts=contacts),
                     lambda: robot.evaluate(fd, q, v, v, contacts=contacts)):
            with pytest.raises(ValueError, match=message):
                call()
    fn = "inverse_dynamics_fext_frames"
    for frames, message in [(None, "--fext-frames"), (["FL_FOOT", "no_such_link"],
                                                       "no_such_link"),
                            ([3], "link names"), (7, "list")]:
        with pytest.raises(ValueError, match=message):
            robot.function(fn, fext_frames=frames)
    # f_frames sized by the option: 2 frames, a (6, 3) matrix refused
    with pytest.raises(ValueError, match="f_frames"):
        robot.evaluate(fn, q, v, v, np.zeros((6, 3)), fext_frames=["FL_FOOT", "FR_FOOT"])
    # with symbolic_parameters, pi is one more input
    with pytest.raises(ValueError, match="takes 4 inputs"):
        robot.evaluate("inverse_dynamics", q, v, v, symbolic_parameters=True)
    # payloads: link names; a link fixed to the world moves no joint
    _, panda, _, _ = case("panda")
    for payloads, message in [(["no_such_link"], "no_such_link"), ([3], "link names"),
                              (["panda_link0"], "fixed to the world")]:
        with pytest.raises(ValueError, match=message):
            panda.function("regressor", payloads=payloads)
    # with symbolic_gravity, gravity_vector is one more input of the functions gravity enters
    with pytest.raises(ValueError, match="takes 4 inputs"):
        robot.evaluate("inverse_dynamics", q, v, v, symbolic_gravity=True)


def test_every_kind_that_needs_an_option_is_covered():
    _, robot, _, _ = case("panda")
    needing = {e["kind"] for e in robot.catalogue if peers.needs_function_options(e)}
    assert needing == {"forward_dynamics_contact", "impulse_dynamics",
                       "inverse_dynamics_fext_frames", "forward_dynamics_fext_frames"}


# ----------------------------------------------------------------------------- model options
PANDA_LOCK = {"panda_finger_joint1": 0.02, "panda_finger_joint2": 0.03}


def test_lock_equals_pinocchio_reduced_model():
    """Robot(..., lock=) is the CLI's --lock: Pinocchio's buildReducedModel (crosscheck)."""
    r = peers.robot_by_name("panda")
    locked = peers.Robot("panda_fingers_locked", r.path, False, tuple(PANDA_LOCK.items()))
    robot = casadyn.Robot(r.path, lock=PANDA_LOCK)
    assert robot.nv == 7 and robot.model_options == {"lock": PANDA_LOCK, "mimic": False}
    assert [j["name"] for j in robot.joints] == [f"panda_joint{k}" for k in range(1, 8)]
    pr = peers.PinocchioRobot(locked)
    for s in peers.make_samples(pr.info, N, seed=33, tau=True):
        close(robot.inverse_dynamics(s["q"], s["v"], s["a"]),
              pr.evaluate("inverse_dynamics", s), 1e-9, "ID locked")
        close(robot.evaluate("jacobian:panda_leftfinger", s["q"]),
              pr.evaluate("jacobian", s, "panda_leftfinger"), 1e-9, "J locked")
        fd = robot.function("forward_dynamics")
        close(np.asarray(fd(s["q"], s["v"], s["tau"])).ravel(),
              pr.evaluate("forward_dynamics", s), 1e-9, "FD locked (symbolic)")
    # the CLI's reading of the same option
    ours = cli_eval(locked, "mass_matrix", [{"q": np.zeros(7)}], ("q",), *locked.options())
    close(robot.evaluate("mass_matrix", np.zeros(7)), ours[0]["M"], 1e-12, "M python vs cli")


def test_bad_lock_raises():
    path = peers.robot_by_name("panda").path
    with pytest.raises(casadyn.ModelError, match="no joint 'nope' in the URDF"):
        casadyn.Robot(path, lock={"nope": 0.0})
    with pytest.raises(casadyn.ModelError, match="not finite"):
        casadyn.Robot(path, lock={"panda_joint1": float("nan")})
    with pytest.raises(TypeError, match="lock must be a dict"):
        casadyn.Robot(path, lock=[("panda_joint1", 0.0)])
    with pytest.raises(TypeError, match="is not a number"):
        casadyn.Robot(path, lock={"panda_joint1": "0"})
    with pytest.raises(casadyn.ModelError, match="mimics 'panda_finger_joint1'"):
        casadyn.Robot(path, mimic=True, lock={"panda_finger_joint2": 0.0})
    robot = casadyn.Robot(path, lock={"panda_joint4": 1.0})  # outside [-3.0718, -0.0698]
    assert any("joint 'panda_joint4' locked at 1, outside its limits" in w
               for w in robot.warnings), robot.warnings


def test_mimic_equals_the_cli_and_pinocchio():
    """Robot(..., mimic=True) is the CLI's --mimic: Panda's finger 2 follows finger 1
    (Pinocchio's mimic model, crosscheck), numeric and symbolic; the refused kinds raise."""
    r = peers.robot_by_name("panda")
    mimic = peers.Robot("panda_mimic", r.path, False, (), True)
    robot = casadyn.Robot(r.path, mimic=True)
    assert robot.nv == 8 and robot.model_options["mimic"] is True
    assert robot.model_options["mimic_joints"] == [
        {"joint": "panda_finger_joint2", "target": "panda_finger_joint1", "multiplier": 1.0,
         "offset": 0.0}]
    pr = peers.PinocchioRobot(mimic)
    samples = peers.make_samples(pr.info, N, seed=35, tau=True)
    ours = cli_eval(mimic, "forward_dynamics", samples, ("q", "v", "tau"), "--mimic")
    fd = robot.function("forward_dynamics")
    for s, cli in zip(samples, ours):
        close(robot.inverse_dynamics(s["q"], s["v"], s["a"]),
              pr.evaluate("inverse_dynamics", s), 1e-9, "ID mimic")
        close(robot.evaluate("jacobian:panda_rightfinger", s["q"]),
              pr.evaluate("jacobian", s, "panda_rightfinger"), 1e-9, "J mimic")
        close(robot.evaluate("forward_dynamics", s["q"], s["v"], s["tau"]), cli["a"], 1e-12,
              "FD python vs cli")
        close(np.asarray(fd(s["q"], s["v"], s["tau"])).ravel(), cli["a"], 1e-9,
              "FD symbolic vs cli")
    with pytest.raises(ValueError, match="base_regressor is not available with --mimic"):
        robot.function("base_regressor")
    with pytest.raises(ValueError, match="--contacts is not available with --mimic"):
        robot.function("inverse_dynamics", contacts=["panda_hand:6d"])

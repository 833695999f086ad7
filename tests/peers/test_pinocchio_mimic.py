"""Mimic joints resolved (`--mimic`, issue 13 item 5) against Pinocchio 4.1's mimic model
(`buildModelFromUrdf(path, mimic=True)`: its mimic joints have nq = nv = 0 and their target's
indices), and against casadyn's own model with the mimic joints independent.

Robots: tests/models/mimic_gripper.urdf (a revolute finger mimicking another with multiplier
-0.7, offset 0.1 on a different axis; a prismatic slider mimicking one declared after it,
multiplier 2, offset -0.01), fixed and floating, and Panda (finger 2 mimics finger 1).

- Pinocchio, every function of its mimic model: rnea (also with f_ext), crba, the Coriolis
  matrix, nonLinearEffects, gravity, the CoM and its Jacobian, the centroidal map and
  momentum, every frame kind (pose, Jacobians, velocities, accelerations, J-dot) at every link.
  Pinocchio's aba, kinetic energy, regressor and dAg refuse mimic joints: forward dynamics is
  checked against M^-1 (tau - b) from Pinocchio's crba and rnea, the kinetic energy against
  v^T M v / 2; its Coriolis matrix and J-dot disagree with their own definitions on its mimic
  model: the Coriolis matrix is checked by M-dot = C + C^T and C v = c, J-dot by dJ/dt (central
  differences, h = 1e-6, 1e-7 (1 + max |ref|)).
- casadyn's full model (mimic joints independent) at q_full = G q + o, v_full = G v, a_full =
  G a, with G and o read from the URDF here: tau = G^T tau_full, M = G^T M_full G, the regressor
  G^T Y_full, energies, poses; a chain (slider_a made to mimic finger_left: slider_b follows it
  through slider_a) and a locked target (its mimic joints locked with it); the derivatives of
  ID through CasADi (dtau_dv = G^T dtau_dv_full G).
- Refusals (exit 2, naming the kind or option): forward_dynamics_contact, impulse_dynamics,
  base_regressor, --contacts, locking a mimic joint.

Pass: 1e-9 (1 + max |ref|).
"""
import json
import subprocess
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from oracles import crosscheck as c  # tests/oracles/crosscheck.py

GRIPPER = c.ROOT / "tests/models/mimic_gripper.urdf"
ROBOTS = {
    "gripper": c.Robot("mimic_gripper", GRIPPER, False, (), True),
    "gripper_floating": c.Robot("mimic_gripper_floating", GRIPPER, True, (), True),
    "panda": c.Robot("panda_mimic", c.robot_by_name("panda").path, False, (), True),
}
# What Pinocchio's mimic model computes (crosscheck.PinocchioRobot.evaluate)
PIN_FUNCTIONS = ["inverse_dynamics", "inverse_dynamics_fext", "mass_matrix", "coriolis",
                 "gravity", "center_of_mass", "center_of_mass_velocity",
                 "center_of_mass_jacobian", "centroidal_momentum", "centroidal_momentum_matrix"]
# Pinocchio 4.1's computeCoriolisMatrix and getFrameJacobianTimeVariation on its mimic model
# break their own definitions (M-dot = C + C^T, C v = nle - g, dJ/dt: off by 1e-2 to 1 on
# these robots): coriolis_matrix and jacobian_dot are checked by those identities instead.
PIN_KINDS = ["pose", "jacobian", "jacobian_local", "velocity", "velocity_local",
             "acceleration", "acceleration_local"]
H = 1e-6
FD_TOL = 1e-7
TOL = 1e-9


def close(ours, ref, what, tol=TOL):
    ours, ref = np.asarray(ours, float), np.asarray(ref, float)
    assert ours.shape == ref.shape, f"{what}: shape {ours.shape} vs {ref.shape}"
    err = np.max(np.abs(ours - ref)) if ref.size else 0.0
    assert err <= tol * (1 + np.max(np.abs(ref), initial=0.0)), f"{what}: {err:.3e}"


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_mimic_model_matches_pinocchio(name):
    robot = ROBOTS[name]
    results = c.pinocchio_results(robot, 3, seed=51, functions=PIN_FUNCTIONS, kinds=PIN_KINDS)
    assert len(results) >= len(PIN_FUNCTIONS) + len(PIN_KINDS)
    bad = [str(r) for r in results if not r.ok()]
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_mimic_forward_dynamics_is_m_inverse_tau_minus_b(name):
    robot = ROBOTS[name]
    pr = c.PinocchioRobot(robot)
    pin, m, d = pr.pin, pr.model, pr.data
    samples = c.make_samples(pr.info, 3, seed=52, tau=True)
    opts = robot.options()
    for fn in ("forward_dynamics", "forward_dynamics_crba", "forward_dynamics_fext"):
        ours = c.evaluate(robot.path, fn, [c.inputs_of(fn, s) for s in samples], robot.floating,
                          options=opts)
        for o, s in zip(ours, samples):
            q, v = pr.q(s["q"]), pr.v(s["v"])
            M = pr.mat(pin.crba(m, d, q))
            M = np.triu(M) + np.triu(M, 1).T
            zero = np.zeros(m.nv)
            b = pr.vec(pin.rnea(m, d, q, v, zero, pr.fext(s["f_ext"])) if fn.endswith("fext")
                       else pin.rnea(m, d, q, v, zero))
            close(o["a"], np.linalg.solve(M, s["tau"] - b), f"{name} {fn}")
    ke = c.evaluate(robot.path, "kinetic_energy", [c.inputs_of("kinetic_energy", s)
                                                   for s in samples], robot.floating,
                    options=opts)
    for o, s in zip(ke, samples):
        M = pr.mat(pin.crba(pr.model, pr.data, pr.q(s["q"])))
        M = np.triu(M) + np.triu(M, 1).T
        close(o["T"], 0.5 * s["v"] @ M @ s["v"], f"{name} kinetic_energy")


@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_mimic_coriolis_matrix_and_jacobian_dot_identities(name):
    """M-dot = C + C^T and C v = the Coriolis vector; J-dot = dJ/dt (central differences along
    v; the reduced q is additive here, q + t v)."""
    robot = ROBOTS[name]
    info = c.info(robot.path, robot.floating, tuple(robot.options()))
    assert robot.floating or info["nq"] == info["nv"]
    frame = {"panda": "panda_rightfinger"}.get(name, "finger_right_tip")
    for s in c.make_samples(info, 2, seed=56):
        def ev(fn, keys, **shift):
            x = {k: s[k] for k in keys}
            if shift:
                x["q"] = c.evaluate(robot.path, "integrate", [{"q": s["q"], "dv": shift["t"]
                                                               * s["v"]}], robot.floating,
                                    options=robot.options())[0]["q_next"]
            return c.evaluate(robot.path, fn, [x], robot.floating, options=robot.options())[0]
        C = ev("coriolis_matrix", "qv")["C"]
        dM = (ev("mass_matrix", "q", t=H)["M"] - ev("mass_matrix", "q", t=-H)["M"]) / (2 * H)
        close(C + C.T, dM, f"{name} M-dot = C + C^T", FD_TOL)
        close(C @ s["v"], ev("coriolis", "qv")["c"], f"{name} C v = c")
        fn = f"jacobian:{frame}"
        dJ = (ev(fn, "q", t=H)["J"] - ev(fn, "q", t=-H)["J"]) / (2 * H)
        close(ev(f"jacobian_dot:{frame}", "qv")["dJ"], dJ, f"{name} J-dot = dJ/dt", FD_TOL)


def mimic_map(urdf, full: dict, reduced: dict):
    """G (full nv x nv), o (full nq) and the source of each full q entry, from the URDF's
    <mimic> elements (chains followed), by joint name over the two models' layouts."""
    mimic = {j.get("name"): (j.find("mimic").get("joint"),
                             float(j.find("mimic").get("multiplier", 1)),
                             float(j.find("mimic").get("offset", 0)))
             for j in ET.parse(urdf).iter("joint") if j.find("mimic") is not None}
    by_name = {j["name"]: j for j in reduced["joints"]}
    G = np.zeros((full["nv"], reduced["nv"]))
    Q = np.zeros((full["nq"], reduced["nq"]))
    o = np.zeros(full["nq"])
    for j in full["joints"]:
        name, mult, off = j["name"], 1.0, 0.0
        while name in mimic:
            target, m, b = mimic[name]
            off, mult, name = off + mult * b, mult * m, target
        r = by_name[name]
        for k in range(j["nv"]):
            G[j["idx_v"] + k, r["idx_v"] + k] = mult
        for k in range(j["nq"]):
            Q[j["idx_q"] + k, r["idx_q"] + k] = mult
            o[j["idx_q"] + k] = off if j["name"] != name else 0.0
    return Q, o, G


def identity_check(urdf, floating, options=("--mimic",), full_options=()):
    """casadyn with `options` against casadyn with `full_options` (the mimic joints
    independent) at the mapped state."""
    full = c.info(urdf, floating, tuple(full_options))
    reduced = c.info(urdf, floating, tuple(options))
    Q, o, G = mimic_map(urdf, full, reduced)
    samples = c.make_samples(reduced, 3, seed=53)

    def both(fn, keys):
        ours = c.evaluate(urdf, fn, [{k: s[k] for k in keys} for s in samples], floating,
                          options=options)
        mapped = [{k: (Q @ s[k] + o if k == "q" else G @ s[k] if k in "va" else s[k])
                   for k in keys} for s in samples]
        return ours, c.evaluate(urdf, fn, mapped, floating, options=full_options)

    for ours, ref in zip(*both("inverse_dynamics", "qva")):
        close(ours["tau"], G.T @ ref["tau"], "tau = G^T tau_full")
    for ours, ref in zip(*both("mass_matrix", "q")):
        close(ours["M"], G.T @ ref["M"] @ G, "M = G^T M_full G")
    for ours, ref in zip(*both("regressor", "qva")):
        close(ours["Y"], G.T @ ref["Y"], "Y = G^T Y_full")
    for fn, out in (("kinetic_energy", "T"), ("potential_energy", "U"),
                    ("pose:finger_right_tip", "T")):
        keys = "qv" if fn == "kinetic_energy" else "q"
        for ours, ref in zip(*both(fn, keys)):
            close(ours[out], ref[out], fn)
    for ours, ref in zip(*both("jacobian:finger_right_tip", "q")):
        close(ours["J"], ref["J"] @ G, "J = J_full G")
    for ours, ref in zip(*both("inverse_dynamics_derivatives", "qva")):
        close(ours["dtau_dv"], G.T @ ref["dtau_dv"] @ G, "dtau_dv = G^T dtau_dv_full G")
        close(ours["dtau_da"], G.T @ ref["dtau_da"] @ G, "dtau_da = M")
    return full, reduced


@pytest.mark.parametrize("floating", [False, True])
def test_mimic_model_equals_the_independent_model_mapped(floating):
    full, reduced = identity_check(GRIPPER, floating)
    assert reduced["nv"] == full["nv"] - 2
    assert reduced["model_options"]["mimic"] is True
    assert [m["joint"] for m in reduced["model_options"]["mimic_joints"]] == [
        "finger_right", "slider_b"]


def test_mimic_chain(tmp_path):
    tree = ET.parse(GRIPPER)
    slider_a = next(j for j in tree.iter("joint") if j.get("name") == "slider_a")
    ET.SubElement(slider_a, "mimic", joint="finger_left", multiplier="0.03", offset="0.005")
    path = tmp_path / "chain.urdf"
    tree.write(path)
    full, reduced = identity_check(path, False)
    assert reduced["nv"] == full["nv"] - 3
    mimics = {m["joint"]: m for m in reduced["model_options"]["mimic_joints"]}
    assert mimics["slider_b"]["target"] == "finger_left"
    close([mimics["slider_b"]["multiplier"], mimics["slider_b"]["offset"]],
          [2 * 0.03, -0.01 + 2 * 0.005], "chain")


def test_mimic_of_a_locked_joint_is_locked(casadyn):
    value = 0.3
    held = f"finger_left={value!r},finger_right={-0.7 * value + 0.1!r}"
    full, reduced = identity_check(GRIPPER, False, ("--mimic", "--lock", f"finger_left={value}"),
                                   ("--lock", held))
    assert reduced["nv"] == 3 and reduced["model_options"]["lock"] == {"finger_left": value}
    bad = casadyn("info", GRIPPER, "--mimic", "--lock", "finger_right=0")
    assert bad.returncode == 2 and "mimics 'finger_left' (--mimic)" in bad.stderr, bad.stderr


@pytest.mark.parametrize("function", ["forward_dynamics_contact", "impulse_dynamics",
                                      "base_regressor"])
def test_mimic_refuses_what_it_cannot_compose(casadyn, function):
    r = casadyn("eval", GRIPPER, "--mimic", "--function", function)
    assert r.returncode == 2 and f"{function} is not available with --mimic" in r.stderr, r.stderr
    r = casadyn("eval", GRIPPER, "--mimic", "--function", "inverse_dynamics",
                "--contacts", "finger_right_tip:3d")
    assert r.returncode == 2 and "--contacts is not available with --mimic" in r.stderr, r.stderr


def test_mimic_generate(casadyn, tmp_path):
    import casadi
    out = tmp_path / "out"
    casadyn.ok("generate", "--no-derivative-symbols", GRIPPER, "--out", out, "--mimic", "--functions",
               "inverse_dynamics,forward_dynamics,jacobian:finger_right_tip,"
               "inverse_dynamics:derivatives")
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["nv"] == 4 and manifest["model_options"]["mimic"] is True
    reduced = c.info(GRIPPER, False, ("--mimic",))
    s = c.make_samples(reduced, 2, seed=55, tau=True)
    for fn, keys, output in (("inverse_dynamics", "qva", "tau"),
                             ("forward_dynamics", ("q", "v", "tau"), "a")):
        f = casadi.external(fn, str(out / manifest["library"]))
        ours = c.evaluate(GRIPPER, fn, [{k: x[k] for k in keys} for x in s], options=["--mimic"])
        for x, y in zip(s, ours):
            close(np.asarray(f(*[x[k] for k in keys])).ravel(), y[output], f"generated {fn}")


@pytest.mark.parametrize("name", ["gripper", "gripper_floating"])
def test_mimic_symbolic_gravity_equals_pinocchio_tilted(name):
    """--mimic with --symbolic-gravity: the gravity_vector input reaches the full model the
    functions are composed from (it was the model's gravity before)."""
    robot = ROBOTS[name]
    tilted = (1.2, -2.1, -9.4)
    pr = c.PinocchioRobot(robot, gravity=tilted)
    samples = c.make_samples(pr.info, 3, seed=53)
    for fn in ("inverse_dynamics", "gravity"):
        inputs = [{**c.inputs_of(fn, s), "gravity_vector": list(tilted)} for s in samples]
        ours = c.evaluate(robot.path, fn, inputs, robot.floating,
                          options=[*robot.options(), "--symbolic-gravity"])
        for o, s in zip(ours, samples):
            close(o[c.output_of(fn)], pr.evaluate(fn, s), f"{name} tilted {fn}")


def test_mimic_refuses_friction_parameters():
    """Friction parameters are per DOF of the full model the mimic functions are composed from:
    refused (exit 2), not a CasADi assertion."""
    proc = subprocess.run([str(c.CLI), "eval", str(GRIPPER), "--mimic", "--friction-parameters",
                           "--function", "inverse_dynamics"], input="", capture_output=True,
                          text=True)
    assert proc.returncode == 2 and "--friction-parameters with --mimic" in proc.stderr

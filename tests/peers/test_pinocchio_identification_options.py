"""The identification options of issue 14 (`--payload`, `--symbolic-gravity`,
`--friction-parameters`) on `casadyn eval` and `generate`, against Pinocchio 4.1 and closed forms.

- payload: a payload's pi (the body's Pinocchio `Inertia(m, c, I).toDynamicParameters()` in the
  link's axes about its origin) appended to the URDF's pi gives the ID, M, FD and potential
  energy of Pinocchio on a URDF where that body is a fixed child link of the payload's link
  (both URDFs written here); the regressor's payload columns reproduce that ID; the base
  parameters with a payload (the same count: a payload is rigidly attached to a body, so its
  parameters only add to that body's combinations) reproduce it too;
- symbolic gravity: gravity_vector set to a tilted vector gives Pinocchio's results with
  `model.gravity` set to it (ID, FD, G, U, the torque and potential-energy regressors), and the
  base parameters found for any gravity reproduce the tilted torques where the vertical
  gravity's do not;
- friction parameters: armature against Pinocchio's `model.armature` (CRBA and ABA), viscous
  and Coulomb friction against the closed form tau = RNEA + Ia a + fv v + fc tanh(v / 0.01),
  the URDF's <dynamics damping friction> as their values, the regressor's friction columns and
  base parameters with friction.

Pass: |ours - reference| <= 1e-9 (1 + max |reference|) per output and sample (fixed seeds).
"""
from __future__ import annotations

import json
import re
import subprocess

import numpy as np
import pytest

from oracles import crosscheck as c  # tests/oracles/crosscheck.py

TOL = 1e-9
EPS = 0.01  # the Coulomb model's velocity scale (algorithms/identification.hxx)
N = 4

# The payload: a body of 1.7 kg at link tool0, COM and principal axes in tool0's frame
MASS, COM, RPY, PRINCIPAL = 1.7, (0.02, -0.03, 0.08), (0.3, -0.2, 0.5), (0.011, 0.007, 0.005)
TILTED = (1.2, -2.1, -9.4)


def close(ours, ref, what: str) -> None:
    ours, ref = np.asarray(ours, dtype=float), np.asarray(ref, dtype=float)
    assert ours.shape == ref.shape, f"{what}: shape {ours.shape} vs {ref.shape}"
    err = np.max(np.abs(ours - ref)) if ours.size else 0.0
    assert err <= TOL * (1 + np.max(np.abs(ref))), f"{what}: error {err:.3g}"


def evaluate(path, function: str, samples: list[dict], *options: str) -> list[dict]:
    """casadyn eval with these options on every sample."""
    args = ["eval", str(path), "--function", function, *options]
    stdin = "".join(json.dumps({k: np.asarray(v).tolist() for k, v in s.items()}) + "\n"
                    for s in samples)
    out = c._run(args, stdin).splitlines()
    assert len(out) == len(samples)
    return [{k: np.asarray(v, dtype=float) for k, v in json.loads(line).items()} for line in out]


def manifest(tmp_path, path, functions: str, *options: str) -> dict:
    out = tmp_path / "gen"
    c._run(["generate", "--no-derivative-symbols", str(path), "--out", str(out), "--no-compile", "--functions", functions,
            *options])
    return json.loads((out / "manifest.json").read_text())


@pytest.fixture(scope="module")
def ur5():
    robot = c.robot_by_name("ur5")
    pr = c.PinocchioRobot(robot)
    return robot, pr, c.make_samples(pr.info, N, seed=1401, tau=True)


# ----------------------------------------------------------------------------- payload

def payload_parameters() -> np.ndarray:
    import pinocchio as pin
    R = pin.rpy.rpyToMatrix(*RPY)
    return pin.Inertia(MASS, np.array(COM), R @ np.diag(PRINCIPAL) @ R.T).toDynamicParameters()


def with_payload_link(robot, tmp_path) -> c.Robot:
    """The URDF with the payload as a link fixed to tool0."""
    ixx, iyy, izz = PRINCIPAL
    link = f"""
  <link name="payload">
    <inertial>
      <origin xyz="{' '.join(map(str, COM))}" rpy="{' '.join(map(str, RPY))}"/>
      <mass value="{MASS}"/>
      <inertia ixx="{ixx}" ixy="0" ixz="0" iyy="{iyy}" iyz="0" izz="{izz}"/>
    </inertial>
  </link>
  <joint name="payload_joint" type="fixed">
    <parent link="tool0"/><child link="payload"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
</robot>"""
    text, n = re.subn(r"</robot>\s*$", link, robot.path.read_text())
    assert n == 1
    path = tmp_path / "ur5_payload.urdf"
    path.write_text(text)
    return c.Robot("ur5_payload", path)


def test_payload_equals_a_fixed_child_link(ur5, tmp_path):
    robot, pr, samples = ur5
    ref = c.PinocchioRobot(with_payload_link(robot, tmp_path))
    pi = np.concatenate([pr.inertial_parameters(), payload_parameters()])
    assert pi.shape == (70,)
    for fn in ("inverse_dynamics", "mass_matrix", "forward_dynamics", "potential_energy"):
        inputs = [{**c.inputs_of(fn, s), "pi": pi} for s in samples]
        ours = evaluate(robot.path, fn, inputs, "--payload", "tool0", "--symbolic-parameters")
        out = c.output_of(fn)
        for o, s in zip(ours, samples):
            close(o[out], ref.evaluate(fn, s), f"payload {fn}")
    # the same function at the URDF's pi (payload 0) is the robot without the payload
    ours = evaluate(robot.path, "inverse_dynamics",
                    [{**c.inputs_of("inverse_dynamics", s),
                      "pi": np.concatenate([pr.inertial_parameters(), np.zeros(10)])}
                     for s in samples], "--payload", "tool0", "--symbolic-parameters")
    for o, s in zip(ours, samples):
        close(o["tau"], pr.evaluate("inverse_dynamics", s), "payload 0")
    # not a tautology: the payload changes the torques
    assert max(np.max(np.abs(ref.evaluate("inverse_dynamics", s) -
                             pr.evaluate("inverse_dynamics", s))) for s in samples) > 0.1


def test_payload_regressor_and_base_parameters(ur5, tmp_path):
    robot, pr, samples = ur5
    ref = c.PinocchioRobot(with_payload_link(robot, tmp_path))
    pi = np.concatenate([pr.inertial_parameters(), payload_parameters()])
    ys = evaluate(robot.path, "regressor", [c.inputs_of("regressor", s) for s in samples],
                  "--payload", "tool0")
    for y, s in zip(ys, samples):
        assert y["Y"].shape == (6, 70)
        close(y["Y"] @ pi, ref.evaluate("inverse_dynamics", s), "payload regressor")
        close(y["Y"][:, :60], pr.evaluate("regressor", s), "the bodies' columns")
    m = manifest(tmp_path, robot.path, "base_regressor", "--payload", "tool0")
    assert m["payloads"] == ["tool0"] and len(m["inertial_parameters"]) == 70
    assert m["inertial_parameters"][60:] == [0.0] * 10
    base = m["base_parameters"]
    K = np.array(base["matrix"])
    assert base["count"] == 36 and K.shape == (36, 70)
    assert np.any(K[:, 60:] != 0)  # the payload enters the base parameters
    yb = evaluate(robot.path, "base_regressor",
                  [c.inputs_of("base_regressor", s) for s in samples], "--payload", "tool0")
    for y, s in zip(yb, samples):
        close(y["Y_b"] @ (K @ pi), ref.evaluate("inverse_dynamics", s), "payload base")


def test_payload_on_a_link_fixed_to_the_world_is_refused(ur5):
    robot, _, _ = ur5
    proc = subprocess.run([str(c.CLI), "eval", str(robot.path), "--function", "regressor",
                           "--payload", "base_link"], input="", capture_output=True, text=True)
    assert proc.returncode == 2 and "fixed to the world" in proc.stderr


# ----------------------------------------------------------------------------- gravity

def test_symbolic_gravity_equals_pinocchio_tilted(ur5, tmp_path):
    robot, _, samples = ur5
    tilted = c.PinocchioRobot(robot, gravity=TILTED)
    for fn in ("inverse_dynamics", "forward_dynamics", "gravity", "potential_energy",
               "regressor", "potential_energy_regressor"):
        inputs = [{**c.inputs_of(fn, s), "gravity_vector": TILTED} for s in samples]
        ours = evaluate(robot.path, fn, inputs, "--symbolic-gravity")
        out = c.output_of(fn)
        for o, s in zip(ours, samples):
            close(o[out], tilted.evaluate(fn, s), f"tilted {fn}")
    # functions gravity does not enter take no gravity_vector
    m = manifest(tmp_path, robot.path, "mass_matrix,inverse_dynamics", "--symbolic-gravity",
                 "--symbolic-parameters")
    inputs = {f["name"]: [i["name"] for i in f["inputs"]] for f in m["functions"]}
    assert inputs == {"mass_matrix": ["q", "pi"],
                      "inverse_dynamics": ["q", "v", "a", "pi", "gravity_vector"]}


def test_base_parameters_for_any_gravity(ur5, tmp_path):
    robot, pr, samples = ur5
    tilted = c.PinocchioRobot(robot, gravity=TILTED)
    pi = pr.inertial_parameters()
    m_any = manifest(tmp_path, robot.path, "base_regressor", "--symbolic-gravity")
    K = np.array(m_any["base_parameters"]["matrix"])
    inputs = [{**c.inputs_of("base_regressor", s), "gravity_vector": TILTED} for s in samples]
    yb = evaluate(robot.path, "base_regressor", inputs, "--symbolic-gravity")
    for y, s in zip(yb, samples):
        close(y["Y_b"] @ (K @ pi), tilted.evaluate("inverse_dynamics", s), "any-gravity base")
    # the vertical gravity's base parameters (36) are fewer: the first axis is along gravity,
    # a tilt makes more of body 1's parameters matter
    vertical = c.info(robot.path)["base_parameters"]
    assert m_any["base_parameters"]["count"] > vertical["count"] == 36


# ----------------------------------------------------------------------------- friction

FV = [0.31, 0.27, 0.22, 0.12, 0.09, 0.05]
FC = [1.4, 1.1, 0.9, 0.5, 0.3, 0.2]
IA = [0.21, 0.18, 0.12, 0.04, 0.03, 0.02]


def with_dynamics(robot, tmp_path) -> c.Robot:
    """The UR5 with <dynamics damping="FV[k]" friction="FC[k]"/> on its six joints."""
    values = iter(zip(FV, FC))

    def sub(_):
        fv, fc = next(values)
        return f'<dynamics damping="{fv}" friction="{fc}"/>'
    text, n = re.subn(r"<dynamics[^>]*/>", sub, robot.path.read_text())
    assert n == 6
    path = tmp_path / "ur5_friction.urdf"
    path.write_text(text)
    return c.Robot("ur5_friction", path)


def closed_form_tau(pr, s, fv, fc, ia) -> np.ndarray:
    v, a = np.asarray(s["v"]), np.asarray(s["a"])
    return (pr.evaluate("inverse_dynamics", s) + np.asarray(ia) * a + np.asarray(fv) * v +
            np.asarray(fc) * np.tanh(v / EPS))


def test_friction_parameters_against_armature_and_closed_forms(ur5, tmp_path):
    robot, pr, samples = ur5
    pi = np.concatenate([pr.inertial_parameters(), FV, FC, IA])
    opts = ("--friction-parameters", "--symbolic-parameters")

    def ours(fn, extra=None):
        return evaluate(robot.path, fn, [{**c.inputs_of(fn, s), "pi": pi, **(extra or {})}
                                         for s in samples], *opts)
    for o, s in zip(ours("inverse_dynamics"), samples):
        close(o["tau"], closed_form_tau(pr, s, FV, FC, IA), "ID with friction")
    armed = c.PinocchioRobot(robot)
    armed.model.armature = np.array(IA)[np.argsort(armed.v_map)]  # Pinocchio's v order
    armed.data = armed.model.createData()
    for o, s in zip(ours("mass_matrix"), samples):
        close(o["M"], armed.evaluate("mass_matrix", s), "M + diag(Ia)")
    for fn in ("forward_dynamics", "forward_dynamics_crba"):
        for o, s in zip(ours(fn), samples):
            v = np.asarray(s["v"])
            rest = {**s, "tau": np.asarray(s["tau"]) - FV * v - FC * np.tanh(v / EPS)}
            close(o["a"], armed.evaluate("forward_dynamics", rest), f"{fn} with friction")
    for o, s in zip(ours("kinetic_energy"), samples):
        v = np.asarray(s["v"])
        close(o["T"], 0.5 * v @ armed.evaluate("mass_matrix", s) @ v, "T with armature")
    # not a tautology: Pinocchio's armature changes M
    assert np.max(np.abs(armed.evaluate("mass_matrix", samples[0]) -
                         pr.evaluate("mass_matrix", samples[0]))) > 0.01


def test_friction_values_from_the_urdf(ur5, tmp_path):
    robot, pr, samples = ur5
    rough = with_dynamics(robot, tmp_path)
    ours = evaluate(rough.path, "inverse_dynamics",
                    [c.inputs_of("inverse_dynamics", s) for s in samples],
                    "--friction-parameters")
    for o, s in zip(ours, samples):
        close(o["tau"], closed_form_tau(pr, s, FV, FC, [0] * 6), "URDF friction")
    # without the option the URDF's <dynamics> are not used
    plain = evaluate(rough.path, "inverse_dynamics",
                     [c.inputs_of("inverse_dynamics", s) for s in samples])
    for o, s in zip(plain, samples):
        close(o["tau"], pr.evaluate("inverse_dynamics", s), "no friction option")
    m = manifest(tmp_path, rough.path, "inverse_dynamics", "--friction-parameters")
    assert m["friction_parameters"] is True
    np.testing.assert_array_equal(m["inertial_parameters"][60:], FV + FC + [0.0] * 6)


def test_friction_regressor_and_base_parameters(ur5, tmp_path):
    robot, pr, samples = ur5
    pi = np.concatenate([pr.inertial_parameters(), FV, FC, IA])
    ys = evaluate(robot.path, "regressor", [c.inputs_of("regressor", s) for s in samples],
                  "--friction-parameters")
    for y, s in zip(ys, samples):
        assert y["Y"].shape == (6, 78)
        close(y["Y"] @ pi, closed_form_tau(pr, s, FV, FC, IA), "friction regressor")
    base = manifest(tmp_path, robot.path, "base_regressor",
                    "--friction-parameters")["base_parameters"]
    K = np.array(base["matrix"])
    # 36 + 3 x 6 less the armatures of joints 1 and 2, which only add to the inertia about
    # their axes (body 1's Izz, and with axis 2 perpendicular to axis 1 a combination of
    # body 2's)
    assert base["count"] == 52 and K.shape == (52, 78)
    assert base["smallest_kept"] > 1e-4 and base["largest_dropped"] < 1e-13
    yb = evaluate(robot.path, "base_regressor",
                  [c.inputs_of("base_regressor", s) for s in samples], "--friction-parameters")
    for y, s in zip(yb, samples):
        close(y["Y_b"] @ (K @ pi), closed_form_tau(pr, s, FV, FC, IA), "friction base")


def test_derivatives_with_friction_and_symbolic_gravity(ur5):
    """CasADi's AD with the options (the analytical derivatives know neither): dtau/dv and
    dtau/da against Pinocchio's computeRNEADerivatives plus the friction's closed-form
    derivatives, dtau/dgravity_vector against Pinocchio's RNEA differences in gravity (linear)."""
    import pinocchio as pin
    robot, pr, samples = ur5
    pi = np.concatenate([pr.inertial_parameters(), FV, FC, IA])
    fn = "inverse_dynamics_derivatives"
    ours = evaluate(robot.path, fn,
                    [{**c.inputs_of("inverse_dynamics", s), "pi": pi, "gravity_vector": TILTED}
                     for s in samples], "--friction-parameters", "--symbolic-parameters",
                    "--symbolic-gravity")
    tilted = c.PinocchioRobot(robot, gravity=TILTED)
    ix = np.ix_(tilted.v_map, tilted.v_map)
    for o, s in zip(ours, samples):
        q, v, a = tilted.q(s["q"]), tilted.v(s["v"]), tilted.v(s["a"])
        _, dv, da = pin.computeRNEADerivatives(tilted.model, tilted.data, q, v, a)
        vs = np.asarray(s["v"])
        friction = np.diag(np.asarray(FV) + np.asarray(FC) / EPS / np.cosh(vs / EPS) ** 2)
        close(o["dtau_dv"], np.asarray(dv)[ix] + friction, "dtau_dv with friction")
        close(o["dtau_da"], np.asarray(da)[ix] + np.diag(IA), "dtau_da with armature")
        dg = np.zeros((6, 3))
        for k in range(3):
            g = np.array(TILTED)
            g[k] += 1.0
            dg[:, k] = c.PinocchioRobot(robot, gravity=g).evaluate("inverse_dynamics", s) - \
                tilted.evaluate("inverse_dynamics", s)
        close(o["dtau_dgravity_vector"], dg, "dtau_dgravity_vector")
        assert o["dtau_dpi"].shape == (6, 78)

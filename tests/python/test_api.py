"""casadyn.Robot beside the CLI: the model fields equal `casadyn info --json`, batches equal
single samples, bad input raises the documented exceptions, generate() gives the functions it
wrote (compared with the numeric path)."""
from __future__ import annotations

import json
import math
import subprocess
from pathlib import Path

import casadi
import numpy as np
import pytest

import casadyn
from oracles import crosscheck as peers

ROOT = Path(__file__).resolve().parents[2]
UR5 = ROOT / "models/paper/ur5_mod.urdf"
CORPUS = ROOT / "tests/urdf/corpus"
SINGULAR = CORPUS / "warn/lower_above_upper.urdf"  # two warnings, singular forward dynamics


@pytest.fixture(scope="module")
def ur5():
    return casadyn.Robot(UR5)


@pytest.fixture(scope="module")
def solo():
    return casadyn.Robot(peers.robot_by_name("solo12_floating").path, floating_base=True)


def cli_info(path, *options):
    r = subprocess.run([str(peers.CLI), "info", str(path), "--json", *options],
                       capture_output=True, text=True, check=True)
    return json.loads(r.stdout)


@pytest.mark.parametrize("path,floating", [(UR5, False), (SINGULAR, False),
                                           (peers.robot_by_name("solo12_floating").path, True)])
def test_model_fields_equal_info_json(path, floating):
    robot = casadyn.Robot(path, floating_base=floating)
    info = cli_info(path, *(["--floating"] if floating else []))
    assert robot.name == info["robot"]
    assert (robot.nq, robot.nv, robot.nb) == (info["nq"], info["nv"], len(info["bodies"]))
    assert robot.floating_base is floating and robot.floating_base == info["floating_base"]
    assert list(robot.gravity) == info["gravity"]
    assert robot.joints == info["joints"]
    assert robot.bodies == info["bodies"]
    assert robot.frames == info["frames"]
    assert robot.warnings == info["warnings"]
    assert robot.catalogue == info["catalogue"]
    assert robot.urdf == Path(path)


def test_from_string_and_gravity():
    text = UR5.read_text()
    robot = casadyn.Robot.from_string(text, gravity=[0.0, 1.0, -3.0])
    assert robot.urdf is None and robot.gravity == (0.0, 1.0, -3.0)
    assert robot.joints == casadyn.Robot(UR5).joints
    q = np.linspace(-1, 1, 6)
    # gravity torques are linear in the gravity vector
    g = robot.gravity_torques(q)
    ref = casadyn.Robot(UR5, gravity=[0.0, 1.0, -3.0]).evaluate("gravity", q)
    np.testing.assert_array_equal(g, ref)
    cli = peers.evaluate(UR5, "gravity", [{"q": q}], gravity=(0.0, 1.0, -3.0))[0]["g"]
    np.testing.assert_allclose(g, cli, rtol=0, atol=1e-12)
    # Reference: Pinocchio with model.gravity (0, 1, -3)
    tilted = peers.PinocchioRobot(peers.robot_by_name("ur5_mod"), gravity=(0.0, 1.0, -3.0))
    np.testing.assert_allclose(g, tilted.evaluate("gravity", {"q": q}), rtol=0, atol=1e-10)
    assert "warning" in casadyn.Robot(SINGULAR).warnings[0]


def test_function_names(ur5):
    names = ur5.function_names()
    assert names[:3] == ["inverse_dynamics", "inverse_dynamics_fext", "forward_dynamics"]
    assert "jacobian_local_tool0" in names and "pose_base_link" in names
    for n in names:
        assert ur5.describe(n)["name"] == n
    with_d = ur5.function_names(derivatives=True)
    assert len(with_d) == 2 * len(names) and with_d[1] == "inverse_dynamics_derivatives"


def test_batches_equal_single_samples(ur5, solo):
    rng = np.random.default_rng(3)
    for robot, functions in [
            (ur5, ["inverse_dynamics", "inverse_dynamics_fext", "forward_dynamics_fext",
                   "mass_matrix", "kinetic_energy", "pose:tool0", "jacobian_local:tool0",
                   "inverse_dynamics:derivatives", "mass_matrix:derivatives",
                   "kinetic_energy:derivatives"]),
            (solo, ["forward_dynamics", "integrate", "difference", "coriolis_matrix",
                    "forward_dynamics:derivatives", "inverse_dynamics:derivatives_raw"])]:
        info = cli_info(robot.urdf, *(["--floating"] if robot.floating_base else []))
        for function in functions:
            n = 5
            spec = robot.describe(function)["inputs"]
            batch = []
            for i in spec:
                if i["configuration"]:
                    batch.append(np.array([peers.random_q(info, rng) for _ in range(n)]))
                elif i["shape"] == "matrix":
                    batch.append(rng.uniform(-2, 2, (n, i["rows"], i["cols"])))
                else:
                    batch.append(rng.uniform(-2, 2, (n, i["rows"])))
            stacked = robot.evaluate(function, *batch)
            stacked = stacked if isinstance(stacked, tuple) else (stacked,)
            for s in range(n):
                single = robot.evaluate(function, *[b[s] for b in batch])
                single = single if isinstance(single, tuple) else (single,)
                for y_batch, y in zip(stacked, single):
                    assert np.shape(y_batch)[0] == n
                    np.testing.assert_array_equal(y_batch[s], y, err_msg=function)
    empty = ur5.inverse_dynamics(np.zeros((0, 6)), np.zeros((0, 6)), np.zeros((0, 6)))
    assert empty.shape == (0, 6)


def test_numeric_shapes_and_methods(ur5):
    # The shapes and types, and each method's value against a reference (below).
    q, v = np.full(6, 0.2), np.full(6, -0.3)
    assert isinstance(ur5.kinetic_energy(q, v), float)
    assert ur5.mass_matrix(q).shape == (6, 6) and ur5.pose("tool0", q).shape == (4, 4)
    assert ur5.jacobian("tool0", q).shape == (6, 6)
    M = ur5.mass_matrix(q)
    assert ur5.kinetic_energy(q, v) == pytest.approx(0.5 * v @ M @ v, rel=1e-13)
    a = ur5.forward_dynamics(q, v, np.ones(6))
    np.testing.assert_allclose(ur5.inverse_dynamics(q, v, a), np.ones(6), atol=1e-11)
    np.testing.assert_allclose(ur5.forward_dynamics_crba(q, v, np.ones(6)), a, atol=1e-11)
    np.testing.assert_allclose(ur5.coriolis_matrix(q, v) @ v, ur5.coriolis(q, v), atol=1e-12)
    np.testing.assert_allclose(ur5.difference(q, ur5.integrate(q, v)), v, atol=1e-14)
    assert ur5.center_of_mass(q).shape == (3,)
    assert isinstance(ur5.potential_energy(q), float)
    # References: Pinocchio (centerOfMass, computePotentialEnergy, frame pose and Jacobian);
    # U = -m_total g . com; g = ID(q, 0, 0); the derivatives against central differences
    pr = peers.PinocchioRobot(peers.robot_by_name("ur5_mod"))
    sample = {"q": q, "v": v}
    np.testing.assert_allclose(ur5.center_of_mass(q), pr.evaluate("center_of_mass", sample),
                               rtol=0, atol=1e-10)
    m_total = sum(b["mass"] for b in ur5.bodies)
    assert ur5.potential_energy(q) == pytest.approx(
        -m_total * np.dot(ur5.gravity, ur5.center_of_mass(q)), rel=1e-12)
    assert ur5.potential_energy(q) == pytest.approx(
        float(pr.evaluate("potential_energy", sample)), rel=1e-9)
    np.testing.assert_allclose(ur5.pose("tool0", q), pr.evaluate("pose", sample, "tool0"),
                               rtol=0, atol=1e-10)
    np.testing.assert_allclose(ur5.jacobian("tool0", q), pr.evaluate("jacobian", sample, "tool0"),
                               rtol=0, atol=1e-10)
    np.testing.assert_allclose(ur5.gravity_torques(q),
                               ur5.inverse_dynamics(q, np.zeros(6), np.zeros(6)), atol=1e-12)
    np.testing.assert_array_equal(ur5.jacobian_local("tool0", q),
                                  ur5.evaluate("jacobian_local_tool0", q))
    np.testing.assert_allclose(ur5.jacobian_local("tool0", q),
                               pr.evaluate("jacobian_local", sample, "tool0"), rtol=0, atol=1e-10)
    tau = np.ones(6)
    d = ur5.evaluate("forward_dynamics_derivatives", q, v, tau)
    assert isinstance(d, tuple) and [x.shape for x in d] == [(6, 6)] * 3
    h = 1e-6
    args = (q, v, tau)
    for k, x in enumerate(args):
        fd = np.column_stack([
            (ur5.forward_dynamics(*(y + h * e if i == k else y for i, y in enumerate(args)))
             - ur5.forward_dynamics(*(y - h * e if i == k else y for i, y in enumerate(args))))
            / (2 * h) for e in np.eye(6)])
        np.testing.assert_allclose(d[k], fd, rtol=0, atol=1e-6 * (1 + np.max(np.abs(fd))),
                                   err_msg=f"da/d{['q', 'v', 'tau'][k]}")
    # lists work as arrays
    assert ur5.gravity_torques(list(q)).shape == (6,)
    np.testing.assert_array_equal(ur5.gravity_torques(list(q)), ur5.gravity_torques(q))


def test_names_and_spellings():
    robot = casadyn.Robot(ROOT / "tests/models/names.urdf")
    with pytest.raises(ValueError, match="reads more than one way"):
        robot.function("jacobian_local_foo")
    with pytest.raises(ValueError, match="reads more than one way"):
        robot.evaluate("jacobian_local_foo", [0.0, 0.0])
    a = robot.function("jacobian_local:foo")
    b = robot.function("jacobian:local_foo")
    assert a.name() == b.name() == "jacobian_local_foo"
    assert robot.describe("pose:a_b")["name"] == "pose_a_b_2"


def test_bad_input_raises_documented_exceptions(ur5, tmp_path):
    with pytest.raises(casadyn.URDFError, match="nope.urdf: error: file not found"):
        casadyn.Robot(tmp_path / "nope.urdf")
    with pytest.raises(casadyn.URDFError, match=r"^<string>:\d+: error: malformed XML"):
        casadyn.Robot.from_string((CORPUS / "bad/xml_unclosed.urdf").read_text())
    bad = sorted((CORPUS / "bad").glob("*.urdf"))
    assert len(bad) > 10
    for path in bad:  # every bad URDF of the corpus: URDFError with FILE:LINE, never a crash
        with pytest.raises(casadyn.URDFError) as e:
            casadyn.Robot(path)
        assert str(e.value).startswith(f"{path}:"), str(e.value)
    assert issubclass(casadyn.URDFError, casadyn.Error) and issubclass(casadyn.URDFError,
                                                                        ValueError)
    singular = casadyn.Robot(SINGULAR)
    with pytest.raises(casadyn.ModelError, match="singular.*'j'"):
        singular.function("forward_dynamics")
    with pytest.raises(casadyn.ModelError, match="singular"):
        singular.forward_dynamics([0.0], [0.0], [0.0])
    assert singular.mass_matrix([0.0]).tolist() == [[0.0]]  # the others still work
    with pytest.raises(ValueError, match="unknown function 'nope'"):
        ur5.function("nope")
    with pytest.raises(ValueError, match="unknown function"):
        ur5.evaluate("pose_no_such_link", np.zeros(6))
    with pytest.raises(ValueError, match=r"takes 3 inputs \(q, v, a\), got 2"):
        ur5.evaluate("inverse_dynamics", np.zeros(6), np.zeros(6))
    with pytest.raises(ValueError, match=r"input 'v' of inverse_dynamics has shape \(5,\)"):
        ur5.inverse_dynamics(np.zeros(6), np.zeros(5), np.zeros(6))
    with pytest.raises(ValueError, match="shape"):
        ur5.inverse_dynamics(np.zeros((2, 3, 6)), np.zeros(6), np.zeros(6))
    with pytest.raises(ValueError, match="a batch of 3 beside a batch of 2"):
        ur5.inverse_dynamics(np.zeros((2, 6)), np.zeros((3, 6)), np.zeros((2, 6)))
    with pytest.raises(ValueError, match="single sample"):
        ur5.inverse_dynamics(np.zeros((2, 6)), np.zeros(6), np.zeros((2, 6)))
    with pytest.raises(ValueError, match=r"f_ext.*\(6, 6\)"):
        ur5.inverse_dynamics_fext(np.zeros(6), np.zeros(6), np.zeros(6), np.zeros((6, 5)))
    with pytest.raises(ValueError):
        ur5.inverse_dynamics(["a"] * 6, np.zeros(6), np.zeros(6))
    with pytest.raises(ValueError, match="gravity must have 3 entries"):
        casadyn.Robot(UR5, gravity=[0, 0])
    with pytest.raises(TypeError):
        casadyn.Robot.from_string(b"<robot/>")
    with pytest.raises(ValueError, match="derivatives_method"):
        ur5.generate(tmp_path / "x", derivative_symbols=False, functions=["gravity"], derivatives_method="fast")
    with pytest.raises(casadyn.InstructionLimitError, match="max-instructions"):
        ur5.generate(tmp_path / "y", derivative_symbols=False, max_instructions=1)
    assert not (tmp_path / "y" / "manifest.json").exists()


def test_nan_in_forward_dynamics_raises_numeric_error(ur5):
    q = np.zeros(6)
    q[2] = math.nan
    with pytest.raises(casadyn.NumericError):
        ur5.forward_dynamics(q, np.zeros(6), np.zeros(6))
    batch = np.zeros((3, 6))
    batch[1, 2] = math.nan
    with pytest.raises(casadyn.NumericError, match="^sample 1: "):
        ur5.forward_dynamics(batch, batch * 0, batch * 0)
    assert np.isnan(ur5.inverse_dynamics(q, np.zeros(6), np.zeros(6))).any()  # no check


def _cpu_flags() -> set[str]:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("flags"):
                return set(line.split(":", 1)[1].split())
    except OSError:
        pass
    return set()


@pytest.mark.skipif(not {"avx2", "fma"} <= _cpu_flags(), reason="the CPU has no AVX2 and FMA")
def test_generate_march_adds_the_flag_and_keeps_the_values(ur5, tmp_path):
    names = ["inverse_dynamics", "forward_dynamics", "mass_matrix"]
    plain = ur5.generate(tmp_path / "plain", derivative_symbols=False, functions=names, derivatives=True)
    v3 = ur5.generate(tmp_path / "v3", derivative_symbols=False, functions=names, derivatives=True, march="x86-64-v3")
    assert not v3.cached  # the flag is in the cache key
    for f in v3.manifest["functions"]:
        assert f["cflags"].endswith(" -march=x86-64-v3"), f
    assert all("-march" not in f["cflags"] for f in plain.manifest["functions"])
    rng = np.random.default_rng(11)
    q, v, a = rng.uniform(-1, 1, (3, 6))
    for name in plain:  # fused multiply-adds round differently, by a few ulps
        args = (q,) if name.startswith("mass_matrix") else (q, v, a)
        for x, y in zip(plain[name].call(list(args)), v3[name].call(list(args))):
            np.testing.assert_allclose(np.asarray(y), np.asarray(x), rtol=1e-12, atol=1e-12)


def test_generate_returns_the_generated_functions(ur5, tmp_path):
    lib = ur5.generate(tmp_path / "ur5", derivative_symbols=False, functions=["inverse_dynamics", "pose:tool0"],
                       derivatives=True, cflags="-O1", prefix="cd_")
    assert set(lib) == {"inverse_dynamics", "inverse_dynamics_derivatives", "pose_tool0",
                        "pose_tool0_derivatives"}
    assert lib.library == tmp_path / "ur5" / "libur5.so" and lib.library.exists()
    assert not lib.cached and lib.manifest["prefix"] == "cd_"
    rng = np.random.default_rng(5)
    q, v, a = rng.uniform(-1, 1, (3, 6))
    f = lib["inverse_dynamics"]
    assert f.name() == "cd_inverse_dynamics" and f.name_in() == ["q", "v", "a"]
    np.testing.assert_allclose(np.asarray(f(q, v, a)).ravel(), ur5.inverse_dynamics(q, v, a),
                               rtol=0, atol=1e-12)
    d = lib["inverse_dynamics_derivatives"](q=q, v=v, a=a)
    for k, ref in zip(("dtau_dq", "dtau_dv", "dtau_da"),
                      ur5.evaluate("inverse_dynamics_derivatives", q, v, a)):
        np.testing.assert_allclose(np.asarray(d[k]), ref, rtol=0, atol=1e-11)
    np.testing.assert_allclose(np.asarray(lib["pose_tool0"](q)), ur5.pose("tool0", q),
                               rtol=0, atol=1e-14)
    again = ur5.generate(tmp_path / "ur5", derivative_symbols=False, functions=["inverse_dynamics", "pose:tool0"],
                         derivatives=True, cflags="-O1", prefix="cd_")
    assert again.cached and set(again) == set(lib)
    # compile=False: the .casadi files; a model read from text generates too
    text = casadyn.Robot.from_string(UR5.read_text())
    plain = text.generate(tmp_path / "text", derivative_symbols=False, functions=["mass_matrix"], compile=False)
    assert plain.library is None and plain.manifest["urdf"] == "<string>"
    M = plain["mass_matrix"]
    assert isinstance(M, casadi.Function)
    np.testing.assert_allclose(np.asarray(M(q)), ur5.mass_matrix(q), rtol=0, atol=1e-13)
    assert text.generate(tmp_path / "text", derivative_symbols=False, functions=["mass_matrix"], compile=False).cached
    other = casadyn.Robot.from_string(UR5.read_text().replace('mass value="3.7"',
                                                              'mass value="3.8"'))
    assert not other.generate(tmp_path / "text", derivative_symbols=False, functions=["mass_matrix"],
                              compile=False).cached  # the text is in the cache key


def test_dense_option(ur5):
    f = ur5.function("jacobian:tool0", dense=True)
    assert all(f.sparsity_out(i).is_dense() for i in range(f.n_out()))
    g = ur5.function("mass_matrix", prefix="my_")
    assert g.name() == "my_mass_matrix"
    # the values: the sparse function's densified, and Pinocchio's (the reference)
    pr = peers.PinocchioRobot(peers.robot_by_name("ur5_mod"))
    sparse = ur5.function("jacobian:tool0")
    assert not sparse.sparsity_out(0).is_dense()
    for q in peers.random_q(pr.info, np.random.default_rng(8), 3):
        J = np.array(f(q))
        np.testing.assert_array_equal(J, np.array(casadi.densify(sparse(q))))
        np.testing.assert_allclose(J, pr.evaluate("jacobian", {"q": q}, "tool0"), rtol=0,
                                   atol=1e-10)
        np.testing.assert_allclose(np.array(g(q)), pr.evaluate("mass_matrix", {"q": q}), rtol=0,
                                   atol=1e-10)

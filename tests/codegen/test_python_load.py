"""`casadyn generate` used from Python: lib<robot>.so through casadi.external and a .casadi
file through casadi.Function.load, against `casadyn eval`; the cache, the exit statuses.

Run with the project's Python: .venv/bin/python -m pytest tests/codegen
The binary is $CASADYN_BIN (tests/conftest.py's `casadyn` fixture; default build/casadyn).
"""
import json

import casadi
import numpy as np
import pytest

from oracles import crosscheck as peers  # tests/oracles/crosscheck.py

FUNCTIONS = "inverse_dynamics,forward_dynamics,mass_matrix"


@pytest.fixture(scope="module")
def casadyn(casadyn):
    """The conftest's casadyn, with room for a generate (300 s)."""
    return lambda *args, stdin="": casadyn(*args, stdin=stdin, timeout=300)


def test_library_and_casadi_files_agree_with_eval(tmp_path, casadyn, ur5, sampler):
    out = tmp_path / "ur5"
    r = casadyn("generate", "--no-derivative-symbols", ur5, "--out", out, "--functions", FUNCTIONS, "--frames", "tool0")
    assert r.returncode == 0, r.stderr
    assert "inverse_dynamics" in r.stdout and "n_nodes" in r.stdout
    manifest = json.loads((out / "manifest.json").read_text())
    assert [f["name"] for f in manifest["functions"]] == [
        "inverse_dynamics", "forward_dynamics", "mass_matrix",
        "pose_tool0", "jacobian_tool0", "jacobian_local_tool0"]
    assert manifest["urdf"] == ur5 and manifest["library"] == "libur5.so"

    state = sampler(json.loads(casadyn("info", ur5, "--json").stdout)).state()
    q, v, a = (np.array(state[k]) for k in ("q", "v", "a"))
    r = casadyn("eval", ur5, "--function", "inverse_dynamics",
                stdin=json.dumps({"q": q.tolist(), "v": v.tolist(), "a": a.tolist()}) + "\n")
    assert r.returncode == 0, r.stderr
    tau = np.array(json.loads(r.stdout)["tau"], dtype=float).ravel()

    compiled = casadi.external("inverse_dynamics", str(out / "libur5.so"))
    loaded = casadi.Function.load(str(out / "inverse_dynamics.casadi"))
    assert loaded.name_in() == ["q", "v", "a"] and loaded.name_out() == ["tau"]
    for f in (compiled, loaded):
        got = np.array(f(q, v, a)).ravel()
        assert np.max(np.abs(got - tau)) <= 1e-10 * (1 + np.max(np.abs(tau)))

    M = np.array(casadi.external("mass_matrix", str(out / "libur5.so"))(q))
    r = casadyn("eval", ur5, "--function", "mass_matrix", stdin=json.dumps({"q": q.tolist()}) + "\n")
    assert np.max(np.abs(M - np.array(json.loads(r.stdout)["M"]))) <= 1e-10 * (1 + np.max(np.abs(M)))

    # References: Pinocchio's rnea, crba and frame pose; forward dynamics inverts them
    pr = peers.PinocchioRobot(peers.robot_by_name("ur5_mod"))
    s = {"q": q, "v": v, "a": a}
    tau_pin = pr.evaluate("inverse_dynamics", s)
    assert np.max(np.abs(tau - tau_pin)) <= 1e-9 * (1 + np.max(np.abs(tau_pin)))
    assert np.max(np.abs(M - pr.evaluate("mass_matrix", s))) <= 1e-10 * (1 + np.max(np.abs(M)))
    fd = casadi.external("forward_dynamics", str(out / "libur5.so"))
    assert np.max(np.abs(np.array(fd(q, v, tau_pin)).ravel() - a)) <= 1e-8
    pose = np.array(casadi.external("pose_tool0", str(out / "libur5.so"))(q))
    assert np.max(np.abs(pose - pr.evaluate("pose", s, "tool0"))) <= 1e-10
    for name, kind in (("jacobian_tool0", "jacobian"), ("jacobian_local_tool0", "jacobian_local")):
        J = np.array(casadi.external(name, str(out / "libur5.so"))(q))
        assert np.max(np.abs(J - pr.evaluate(kind, s, "tool0"))) <= 1e-10, name

    # the same command again: the cache, nothing rewritten
    before = {p.name: p.stat().st_mtime_ns for p in out.iterdir()}
    r = casadyn("generate", "--no-derivative-symbols", ur5, "--out", out, "--functions", FUNCTIONS, "--frames", "tool0")
    assert r.returncode == 0, r.stderr
    assert "up to date" in r.stderr
    assert {p.name: p.stat().st_mtime_ns for p in out.iterdir()} == before


def test_cflags_and_prefix(tmp_path, casadyn, ur5):
    r = casadyn("generate", "--no-derivative-symbols", ur5, "--out", tmp_path, "--functions", "gravity", "--cflags", "-O1",
                "--prefix", "ur5_")
    assert r.returncode == 0, r.stderr
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    assert manifest["cflags"] == "-O1"
    assert manifest["functions"][0]["symbol"] == "ur5_gravity"
    g = casadi.external("ur5_gravity", str(tmp_path / "libur5.so"))
    assert g.size1_out(0) == 6
    # Reference: Pinocchio's computeGeneralizedGravity at seeded configurations
    pr = peers.PinocchioRobot(peers.robot_by_name("ur5_mod"))
    for q in peers.random_q(pr.info, np.random.default_rng(21), 3):
        want = pr.evaluate("gravity", {"q": q})
        got = np.array(g(q)).ravel()
        assert np.max(np.abs(got - want)) <= 1e-9 * (1 + np.max(np.abs(want)))


def test_no_compile(tmp_path, casadyn, ur5):
    r = casadyn("generate", "--no-derivative-symbols", ur5, "--out", tmp_path, "--functions", "gravity", "--no-compile")
    assert r.returncode == 0, r.stderr
    assert not (tmp_path / "libur5.so").exists()
    assert (tmp_path / "ur5.c").exists() and (tmp_path / "ur5.h").exists()
    assert json.loads((tmp_path / "manifest.json").read_text())["library"] is None
    # the .casadi file it writes against Pinocchio's computeGeneralizedGravity
    g = casadi.Function.load(str(tmp_path / "gravity.casadi"))
    pr = peers.PinocchioRobot(peers.robot_by_name("ur5_mod"))
    for q in peers.random_q(pr.info, np.random.default_rng(22), 3):
        want = pr.evaluate("gravity", {"q": q})
        assert np.max(np.abs(np.array(g(q)).ravel() - want)) <= 1e-9 * (1 + np.max(np.abs(want)))


def test_exit_statuses(tmp_path, casadyn, ur5):
    assert casadyn("generate", ur5).returncode == 2  # no --out
    r = casadyn("generate", "--no-derivative-symbols", ur5, "--out", tmp_path, "--functions", "no_such_function")
    assert r.returncode == 2 and "no_such_function" in r.stderr
    r = casadyn("generate", "--no-derivative-symbols", ur5, "--out", tmp_path, "--frames", "no_such_link")
    assert r.returncode == 2 and "no_such_link" in r.stderr
    r = casadyn("generate", "--no-derivative-symbols", ur5, "--out", tmp_path, "--prefix", "1bad")
    assert r.returncode == 2
    bad = tmp_path / "bad.urdf"
    bad.write_text("<robot name='x'>\n<link name='a'/>\n<joint name='j' type='revolute'>\n</robot>\n")
    r = casadyn("generate", bad, "--out", tmp_path / "o")
    assert r.returncode == 1 and "error:" in r.stderr
    assert casadyn("generate", tmp_path / "missing.urdf", "--out", tmp_path / "o").returncode == 1
    assert not (tmp_path / "o").exists() or not any((tmp_path / "o").iterdir())


def test_target_clones(tmp_path, casadyn, ur5):
    """GCC's target clones (docs/generate.md "Target clones"): by default each function's body
    is compiled for x86-64-v3 and for any x86-64 (an ifunc in the library; the manifest says
    so), with --no-target-clones the generic body only; <robot>.c carries the attribute behind
    its GCC test. Both libraries give Pinocchio's values."""
    import subprocess
    libs = {}
    for flag in ([], ["--no-target-clones"]):
        out = tmp_path / ("generic" if flag else "clones")
        r = casadyn("generate", "--no-derivative-symbols", ur5, "--out", out, "--functions",
                    "inverse_dynamics,mass_matrix", *flag)
        assert r.returncode == 0, r.stderr
        manifest = json.loads((out / "manifest.json").read_text())
        want = "" if flag else "arch=x86-64-v3,default"
        assert [f["target_clones"] for f in manifest["functions"]] == [want, want]
        symbols = subprocess.run(["nm", str(out / "libur5.so")], capture_output=True,
                                 text=True, check=True).stdout
        assert (".arch_x86_64_v3" in symbols) == (not flag)
        source = (out / "ur5.c").read_text()
        assert ("CASADYN_TARGET_CLONES static int casadi_f0(" in source) == (not flag)
        libs[out.name] = out / "libur5.so"
    pr = peers.PinocchioRobot(peers.robot_by_name("ur5_mod"))
    rng = np.random.default_rng(7)
    for _ in range(3):
        s = {"q": rng.uniform(-2, 2, 6), "v": rng.uniform(-2, 2, 6), "a": rng.uniform(-3, 3, 6)}
        tau_pin = pr.evaluate("inverse_dynamics", s)
        M_pin = pr.evaluate("mass_matrix", s)
        for lib in libs.values():
            tau = np.array(casadi.external("inverse_dynamics", str(lib))(s["q"], s["v"], s["a"]))
            assert np.max(np.abs(tau.ravel() - tau_pin)) <= 1e-9 * (1 + np.max(np.abs(tau_pin)))
            M = np.array(casadi.external("mass_matrix", str(lib))(s["q"]))
            assert np.max(np.abs(M - M_pin)) <= 1e-10 * (1 + np.max(np.abs(M_pin)))

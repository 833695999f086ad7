"""`--lock JOINT=VALUE,...` (and `--mimic`'s cache key) on the command line (docs/design.md
"Reduced models"): bad usage (exit 2, one clear line), the limit warning, the manifest's
model_options and generate's cache key. The values against Pinocchio:
tests/peers/test_pinocchio_reduced.py."""
import json

import pytest

MIXED = "tests/models/mixed_joints.urdf"


@pytest.fixture(scope="module")
def root():
    from conftest import ROOT
    return ROOT


@pytest.mark.parametrize("lock, message", [
    ("nope=1", "no joint 'nope' in the URDF"),
    ("shoulder_pan_joint", "'shoulder_pan_joint' is not JOINT=VALUE"),
    ("=1", "'=1' is not JOINT=VALUE"),
    ("shoulder_pan_joint=1,,elbow_joint=0", "'' is not JOINT=VALUE"),
    ("shoulder_pan_joint=x", "'x' is not a number"),
    ("shoulder_pan_joint=nan", "is not a finite number"),
    ("shoulder_pan_joint=1,shoulder_pan_joint=2", "'shoulder_pan_joint' is given twice"),
    ("root_joint=0", "no joint 'root_joint'"),
])
@pytest.mark.parametrize("command", ["info", "eval", "generate"])
def test_bad_lock_is_bad_usage(casadyn, ur5, tmp_path, lock, message, command):
    extra = {"info": [], "eval": ["--function", "inverse_dynamics"],
             "generate": ["--out", tmp_path / "out", "--no-compile", "--no-derivative-symbols"]}[command]
    r = casadyn(command, ur5, "--floating", "--lock", lock, *extra)
    assert r.returncode == 2, r.stderr
    assert message in r.stderr and "casadyn: error: --lock" in r.stderr, r.stderr
    assert not (tmp_path / "out").exists()


@pytest.mark.parametrize("joint, kind", [("j_planar", "planar"), ("j_free", "floating")])
def test_lock_refuses_planar_and_floating_joints(casadyn, root, joint, kind):
    r = casadyn("info", root / MIXED, "--lock", f"{joint}=0")
    assert r.returncode == 2
    assert f"joint '{joint}' is {kind}; only revolute, continuous and prismatic" in r.stderr


def test_lock_refuses_fixed_joints(casadyn, ur5):
    r = casadyn("info", ur5, "--lock", "wrist_3_link-tool0_fixed_joint=0")
    assert r.returncode == 2 and "is fixed; only revolute" in r.stderr, r.stderr


def test_lock_outside_limits_warns(casadyn, ur5):
    info = json.loads(casadyn.ok("info", ur5, "--json", "--lock", "elbow_joint=7"))
    assert info["nv"] == 5
    assert info["model_options"] == {"lock": {"elbow_joint": 7.0}, "mimic": False}
    assert any("joint 'elbow_joint' locked at 7, outside its limits" in w
               for w in info["warnings"]), info["warnings"]
    r = casadyn("info", ur5, "--strict", "--lock", "elbow_joint=7")
    assert r.returncode == 1 and "outside its limits" in r.stderr
    # inside the limits: no warning; an empty list locks nothing
    info = json.loads(casadyn.ok("info", ur5, "--json", "--lock", "elbow_joint=-1.5"))
    assert not any("locked" in w for w in info["warnings"])
    assert json.loads(casadyn.ok("info", ur5, "--json", "--lock", ""))["nv"] == 6


def test_locked_generate_is_not_an_unlocked_cache_hit(casadyn, ur5, tmp_path):
    out = tmp_path / "out"
    args = ["generate", "--no-derivative-symbols", ur5, "--out", out, "--functions", "inverse_dynamics", "--no-compile"]
    casadyn.ok(*args)
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["model_options"] == {"lock": {}, "mimic": False} and manifest["nv"] == 6
    r = casadyn(*args, "--lock", "wrist_3_joint=0.5,elbow_joint=-1")
    assert r.returncode == 0 and "up to date" not in r.stderr, r.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["model_options"]["lock"] == {"wrist_3_joint": 0.5, "elbow_joint": -1.0}
    assert manifest["nv"] == 4
    assert manifest["functions"][0]["inputs"][0]["rows"] == 4
    assert "up to date" in casadyn(*args, "--lock", "wrist_3_joint=0.5,elbow_joint=-1").stderr
    r = casadyn(*args)
    assert "up to date" not in r.stderr and json.loads(
        (out / "manifest.json").read_text())["nv"] == 6
    # --mimic is a model option too (ur5 has no mimic joints: the same functions)
    r = casadyn(*args, "--mimic")
    assert "up to date" not in r.stderr
    assert json.loads((out / "manifest.json").read_text())["model_options"] == {
        "lock": {}, "mimic": True, "mimic_joints": []}

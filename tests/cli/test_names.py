"""Function names (docs/catalogue.md "Names"): one parser for `eval` and `generate`.

On tests/models/names.urdf: links foo and local_foo make `jacobian_local_foo` read two ways;
both commands refuse it (exit 2) listing both KIND:FRAME readings, and both accept the two
spellings, with the same values from the numeric path (`eval`) and the generated functions.
Links a-b and a_b share a C identifier: the later gets a_b_2, in the manifest's frames.
Links foo and dot_foo make `jacobian_dot_foo` read two ways (jacobian_dot at foo, jacobian at
dot_foo), and `velocity_local_foo` likewise.
"""
import json
import os
import pathlib
import subprocess

import casadi as ca
import numpy as np
import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("CASADYN_BIN", str(ROOT / "build" / "casadyn"))
URDF = str(ROOT / "tests" / "models" / "names.urdf")
Q = [0.4, -0.7]
READINGS = ["jacobian:local_foo", "jacobian_local:foo"]


def casadyn(*args, stdin=""):
    return subprocess.run([BIN, *map(str, args)], input=stdin, capture_output=True, text=True,
                          timeout=120)


def evaluate(function):
    r = casadyn("eval", URDF, "--function", function, stdin=json.dumps({"q": Q}) + "\n")
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)


@pytest.mark.parametrize("command", ["eval", "generate"])
def test_ambiguous_plain_name_is_refused_with_every_reading(command, tmp_path):
    args = (["eval", URDF, "--function", "jacobian_local_foo"] if command == "eval" else
            ["generate", "--no-derivative-symbols", URDF, "--out", tmp_path, "--functions", "jacobian_local_foo"])
    r = casadyn(*args, stdin=json.dumps({"q": Q}) + "\n")
    assert r.returncode == 2, r.stderr
    assert "reads more than one way" in r.stderr
    for reading in READINGS:
        assert reading in r.stderr
    assert list(tmp_path.iterdir()) == []  # generate wrote nothing


def test_link_named_like_a_suffix_is_ambiguous_too():
    r = casadyn("eval", URDF, "--function", "pose_tool_derivatives", stdin="")
    assert r.returncode == 2
    assert "pose:tool_derivatives" in r.stderr and "pose:tool:derivatives" in r.stderr


def test_eval_and_generate_agree_on_both_spellings(tmp_path):
    r = casadyn("generate", "--no-derivative-symbols", URDF, "--out", tmp_path, "--no-compile",
                "--functions", ",".join(READINGS))
    assert r.returncode == 0, r.stderr
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    by_spelling = {f["spelling"]: f for f in manifest["functions"]}
    assert sorted(by_spelling) == sorted(READINGS)
    # both are jacobian_local_foo by their plain names: the later symbol gets _2
    assert sorted(f["symbol"] for f in manifest["functions"]) == [
        "jacobian_local_foo", "jacobian_local_foo_2"]
    values = {}
    for spelling in READINGS:
        numeric = np.array(evaluate(spelling)["J"])
        f = ca.Function.load(str(tmp_path / (by_spelling[spelling]["symbol"] + ".casadi")))
        generated = np.array(f(Q))
        np.testing.assert_allclose(generated, numeric, atol=1e-12)
        values[spelling] = numeric
    # and they are different functions: the world Jacobian of local_foo, the local one of foo
    assert np.max(np.abs(values[READINGS[0]] - values[READINGS[1]])) > 0.1


def test_colliding_identifiers_get_suffixes(tmp_path):
    r = casadyn("info", URDF, "--json")
    assert r.returncode == 0, r.stderr
    identifiers = {f["name"]: f["identifier"] for f in json.loads(r.stdout)["frames"]}
    assert identifiers["a-b"] == "a_b" and identifiers["a_b"] == "a_b_2"
    # a_b_2 is the pose of link a_b, a_b the pose of a-b (0.1 apart along the body's z)
    pose_ab = np.array(evaluate("pose_a_b")["T"])
    pose_ab2 = np.array(evaluate("pose_a_b_2")["T"])
    np.testing.assert_allclose(pose_ab2, np.array(evaluate("pose:a_b")["T"]), atol=0)
    np.testing.assert_allclose(pose_ab, np.array(evaluate("pose:a-b")["T"]), atol=0)
    assert abs(np.linalg.norm(pose_ab2[:3, 3] - pose_ab[:3, 3]) - 0.1) < 1e-12


def test_derivative_spellings(tmp_path):
    r = casadyn("generate", "--no-derivative-symbols", URDF, "--out", tmp_path, "--no-compile", "--functions",
                "inverse_dynamics:derivatives,jacobian:tool:derivatives_raw,pose_tool_derivatives_raw")
    assert r.returncode == 0, r.stderr
    names = [f["name"] for f in json.loads((tmp_path / "manifest.json").read_text())["functions"]]
    assert names == ["inverse_dynamics_derivatives", "jacobian_tool_derivatives_raw",
                     "pose_tool_derivatives_raw"]


def test_eval_answers_every_derivative():
    """Analytical derivatives on the numeric path, the others through CasADi: both equal
    central differences of `eval` itself (fixed base, so raw = tangent)."""
    h = 1e-6
    q = np.array(Q)
    for name, out in (("jacobian:foo:derivatives", "J"), ("mass_matrix_derivatives", "M"),
                      ("gravity_derivatives", "g")):
        base, derivative = name.replace(":derivatives", "").replace("_derivatives", ""), name
        d = json.loads(casadyn("eval", URDF, "--function", derivative,
                               stdin=json.dumps({"q": Q}) + "\n").stdout)
        dq = np.array(next(iter(d.values())))
        columns = []
        for k in range(len(Q)):
            e = np.zeros(len(Q))
            e[k] = h
            plus, minus = (np.array(json.loads(casadyn("eval", URDF, "--function", base, stdin=json.dumps(
                {"q": (q + s * e).tolist()}) + "\n").stdout)[out]).flatten(order="F") for s in (1, -1))
            columns.append((plus - minus) / (2 * h))
        np.testing.assert_allclose(dq, np.array(columns).T, atol=1e-7, err_msg=name)


@pytest.mark.parametrize("name,readings", [
    ("jacobian_dot_foo", ["jacobian:dot_foo", "jacobian_dot:foo"]),
    ("velocity_local_foo", ["velocity:local_foo", "velocity_local:foo"]),
    ("jacobian_dot_local_foo", ["jacobian_dot:local_foo", "jacobian_dot_local:foo"]),
])
def test_frame_kinematics_prefixes_are_ambiguous_where_links_make_them(name, readings):
    r = casadyn("eval", URDF, "--function", name, stdin="")
    assert r.returncode == 2, r.stderr
    assert "reads more than one way" in r.stderr
    for reading in readings:
        assert reading in r.stderr


def test_jacobian_dot_spellings_are_two_functions():
    sample = json.dumps({"q": Q, "v": [0.3, -0.2]}) + "\n"
    outputs = {}
    for spelling in ("jacobian:dot_foo", "jacobian_dot:foo", "jacobian_dot_local:foo:derivatives"):
        r = casadyn("eval", URDF, "--function", spelling, stdin=sample if "dot:" in spelling or
                    "derivatives" in spelling else json.dumps({"q": Q}) + "\n")
        assert r.returncode == 0, r.stderr
        outputs[spelling] = json.loads(r.stdout)
    assert list(outputs["jacobian:dot_foo"]) == ["J"]
    assert list(outputs["jacobian_dot:foo"]) == ["dJ"]
    # and the derivatives of a frame kinematics function (CasADi's AD)
    assert sorted(outputs["jacobian_dot_local:foo:derivatives"]) == ["ddJ_dq", "ddJ_dv"]

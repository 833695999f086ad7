"""Every compiled catalogue function equals the numeric path (`casadyn eval`) on the robots of
the core issue up to about 20 DOF, fixed and floating base: `casadyn generate` (default
function set, the leaf links' frame functions, -O1 to keep CI short), then each function of
lib<robot>.so through `casadi.external` at 3 seeded samples, to 1e-10 (1 + |value|inf).
Larger robots (Talos, Baxter) are left to the benchmark runs; `generate` itself checks every
library it writes against the symbolic functions."""
import json
import math
import os
import subprocess
import sysconfig
from pathlib import Path

import casadi as ca
import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
CLI = os.environ.get("CASADYN_BIN", str(ROOT / "build" / "casadyn"))
DATA = Path(sysconfig.get_paths()["purelib"]) / "cmeel.prefix/share/example-robot-data/robots"
ROBOTS = [
    ("pantilt", ROOT / "models/paper/pantilt.urdf", False),
    ("snake", ROOT / "models/paper/snake_robot.urdf", False),
    ("panda", DATA / "panda_description/urdf/panda.urdf", False),
    ("double_pendulum", DATA / "double_pendulum_description/urdf/double_pendulum.urdf", False),
    ("solo12_floating", DATA / "solo_description/robots/solo12.urdf", True),
    ("anymal_floating", DATA / "anymal_b_simple_description/robots/anymal.urdf", True),
]


def run(*args, stdin=""):
    r = subprocess.run([CLI, *map(str, args)], input=stdin, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return r.stdout


def sample(info, rng):
    q = np.zeros(info["nq"])
    for j in info["joints"]:
        i = j["idx_q"]
        if j["type"] == "floating":
            quat = rng.normal(size=4)
            q[i:i + 7] = [*rng.uniform(-1, 1, 3), *(quat / np.linalg.norm(quat))]
        else:
            lo, hi = j["lower"], j["upper"]
            if lo is None or hi is None or not hi > lo:
                lo, hi = -math.pi, math.pi
            q[i] = rng.uniform(lo, hi)
    nv, nb = info["nv"], len(info["bodies"])
    return {"q": q, "v": rng.uniform(-2, 2, nv), "a": rng.uniform(-3, 3, nv),
            "tau": rng.uniform(-5, 5, nv), "f_ext": rng.uniform(-5, 5, (nb, 6))}


@pytest.mark.parametrize("label,path,floating", ROBOTS, ids=[r[0] for r in ROBOTS])
def test_compiled_functions_equal_the_numeric_path(label, path, floating, tmp_path):
    flag = ["--floating"] if floating else []
    run("generate", path, "--out", tmp_path, "--cflags", "-O1", *flag)
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    info = json.loads(run("info", path, "--json", *flag))
    rng = np.random.default_rng(5)
    samples = [sample(info, rng) for _ in range(3)]
    library = str(tmp_path / manifest["library"])
    assert len(manifest["functions"]) >= 12
    for f in manifest["functions"]:
        compiled = ca.external(f["symbol"], library)
        inputs = [i["name"] for i in f["inputs"]]
        lines = "".join(json.dumps({k: s[k].tolist() for k in inputs}) + "\n" for s in samples)
        expected = [json.loads(line) for line in run("eval", path, "--function", f["name"], *flag,
                                                       stdin=lines).splitlines()]
        for s, e in zip(samples, expected):
            args = [ca.DM(s[k].T) if k == "f_ext" else ca.DM(s[k]) for k in inputs]
            out = compiled(*args)
            out = out if isinstance(out, (list, tuple)) else [out]
            for o, spec in zip(out, f["outputs"]):
                got = np.array(ca.DM(o)).reshape(spec["rows"], spec["cols"])
                want = np.array(e[spec["name"]], dtype=float).reshape(spec["rows"], spec["cols"])
                err = np.max(np.abs(got - want)) / (1 + np.max(np.abs(want)))
                assert err <= 1e-10, f"{label} {f['name']}.{spec['name']}: {err:.2e}"

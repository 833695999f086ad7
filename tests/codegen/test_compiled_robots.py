"""Every compiled catalogue function equals the numeric path (`casadyn eval`) on the robots of
the core issue up to about 20 DOF, fixed and floating base: `casadyn generate` (default
function set, the leaf links' frame functions, -O1 to keep CI short), then each function of
lib<robot>.so through `casadi.external` at 3 seeded samples, to 1e-10 (1 + |value|inf); and
the compiled dynamics (PINOCCHIO below) against Pinocchio's, the independent reference, to 1e-9.
Larger robots (Talos, Baxter) are left to the benchmark runs; `generate` itself checks every
library it writes against the symbolic functions."""
import json

import casadi as ca
from oracles import crosscheck  # tests/oracles/crosscheck.py
import numpy as np
import pytest

ROBOTS = [  # (label, crosscheck robot)
    ("pantilt", "pantilt"),
    ("snake", "snake_robot"),
    ("panda", "panda"),
    ("double_pendulum", "double_pendulum"),
    ("solo12_floating", "solo12_floating"),
    ("anymal_floating", "anymal_floating"),
]
# The compiled functions also compared with Pinocchio (crosscheck.PinocchioRobot.evaluate).
PINOCCHIO = ("inverse_dynamics", "inverse_dynamics_fext", "forward_dynamics",
             "forward_dynamics_crba", "mass_matrix", "gravity", "coriolis", "kinetic_energy",
             "center_of_mass")


@pytest.mark.parametrize("label,name", ROBOTS, ids=[r[0] for r in ROBOTS])
def test_compiled_functions_equal_the_numeric_path(label, name, tmp_path, casadyn):
    robot = crosscheck.robot_by_name(name)
    path, run = robot.path, casadyn.ok
    flag = ["--floating"] if robot.floating else []
    run("generate", "--no-derivative-symbols", path, "--out", tmp_path, "--cflags", "-O1", *flag, timeout=600)
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    info = json.loads(run("info", path, "--json", *flag))
    samples = crosscheck.make_samples(info, 3, seed=5, tau=True)
    library = str(tmp_path / manifest["library"])
    assert len(manifest["functions"]) >= 12
    pr = crosscheck.PinocchioRobot(robot)
    compared = set()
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
            if f["name"] in PINOCCHIO:
                ref = np.asarray(pr.evaluate(f["name"], s), dtype=float).reshape(got.shape)
                err = np.max(np.abs(got - ref)) / (1 + np.max(np.abs(ref)))
                assert err <= crosscheck.TOL, f"{label} {f['name']} vs Pinocchio: {err:.2e}"
                compared.add(f["name"])
    assert compared == set(PINOCCHIO) & {f["name"] for f in manifest["functions"]}
    assert {"inverse_dynamics", "forward_dynamics", "mass_matrix"} <= compared

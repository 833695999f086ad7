"""The derivative symbols of generated libraries (docs/derivative_symbols.md):
casadi.external objects from robot.generate() differentiated by CasADi (jacobian, jtimes both
ways, hessian, IPOPT's exact Hessian through Opti and nlpsol) against CasADi's own AD of the SX
function robot.function(name) with the same options, on a fixed-base arm (the paper's UR5) and a
floating tree with planar, prismatic and revolute joints (tests/models/mixed_joints.urdf), at
unit and non-unit quaternions. Tolerances of the issue: first order 1e-9, second order 1e-8,
relative as max|a - b| / (1 + max|b|)."""
import ctypes
import json
import os
import subprocess
from pathlib import Path

import casadi as cs
import numpy as np
import pytest

import casadyn

ROOT = Path(__file__).resolve().parents[2]
UR5 = ROOT / "models/paper/ur5_mod.urdf"
MIXED = ROOT / "tests/models/mixed_joints.urdf"
FUNCTIONS = ["inverse_dynamics", "forward_dynamics", "coriolis", "gravity", "mass_matrix",
             "kinetic_energy", "forward_dynamics_fext"]


def relative(a, b):
    a, b = np.array(cs.DM(a)), np.array(cs.DM(b))
    return float(np.max(np.abs(a - b), initial=0.0) / (1.0 + np.max(np.abs(b), initial=0.0)))


def random_point(f, rng, robot, quaternion_norm=1.0):
    """Random inputs of f; every floating joint's quaternion of norm quaternion_norm."""
    args = []
    for i in range(f.n_in()):
        x = rng.uniform(-1.0, 1.0, f.size_in(i))
        if f.name_in(i) == "q":
            for joint in robot.joints:
                if joint["type"] == "floating":
                    k = joint["idx_q"] + 3
                    quat = rng.normal(size=4)
                    x[k:k + 4, 0] = quaternion_norm * quat / np.linalg.norm(quat)
        args.append(cs.DM(x))
    return args


# The models: the UR5 with every function of FUNCTIONS; the UR5 on a floating base (the
# analytical derivatives chained to raw q, the quaternion's fourth direction included); the mixed
# tree (planar and prismatic joints, a floating joint below the root, where jac_ is AD).
CASES = {"ur5": (UR5, False, FUNCTIONS),
         "ur5_floating": (UR5, True, ["inverse_dynamics", "forward_dynamics", "coriolis"]),
         "mixed": (MIXED, False, ["forward_dynamics", "gravity", "mass_matrix"])}


@pytest.fixture(scope="module", params=list(CASES))
def generated(request, tmp_path_factory):
    path, floating, functions = CASES[request.param]
    robot = casadyn.Robot(path, floating_base=floating)
    out = tmp_path_factory.mktemp(f"symbols_{request.param}")
    lib = robot.generate(out, functions=functions + ["pose:" + robot.frames[-1]["name"]])
    return robot, lib


def both(robot, lib, name):
    """The external and the SX function, with MX and SX symbols of their inputs and outputs."""
    ext, sx = lib[name], robot.function(name)
    mx_in = [cs.MX.sym(sx.name_in(i), sx.sparsity_in(i)) for i in range(sx.n_in())]
    sx_in = [cs.SX.sym(sx.name_in(i), sx.sparsity_in(i)) for i in range(sx.n_in())]
    return ext, sx, mx_in, ext.call(mx_in), sx_in, sx.call(sx_in)


def test_manifest_lists_the_symbols_and_the_library_exports_them(generated):
    robot, lib = generated
    library = ctypes.CDLL(os.fspath(lib.library))
    for f in lib.manifest["functions"]:
        symbol = f["symbol"]
        assert f["derivative_symbols"] == [f"jac_{symbol}", f"adj1_{symbol}",
                                           f"jac_adj1_{symbol}"]
        for s, size in zip(f["derivative_symbols"], f["derivative_symbol_sizes"]):
            assert size["symbol"] == s and size["n_nodes"] > 0
            assert size["method"] in ("analytical", "ad")
            getattr(library, s)  # AttributeError where it is not exported
    methods = {f["name"]: f["derivative_symbol_sizes"][0]["method"]
               for f in lib.manifest["functions"]}
    # jac_ of inverse and forward dynamics is their analytical derivatives, except with a
    # floating joint below the root; on smaller functions AD is kept where it is smaller
    below_root = any(j["type"] == "floating" for j in robot.joints[1:])
    assert methods["forward_dynamics"] == ("ad" if below_root else "analytical")
    if not below_root:
        assert methods["inverse_dynamics"] == "analytical"


@pytest.mark.parametrize("name", FUNCTIONS + ["pose"])
@pytest.mark.parametrize("norm", [1.0, 1.3], ids=["unit", "nonunit"])
def test_first_and_second_order_equal_casadis_ad(generated, name, norm):
    robot, lib = generated
    if name == "pose":
        name = [k for k in lib if k.startswith("pose_")][0]
    if name not in lib:
        pytest.skip(f"{name} is not generated for this model")
    if norm != 1.0 and not any(j["type"] == "floating" for j in robot.joints):
        pytest.skip("no quaternion in this model's q")
    ext, sx, mx_in, mx_out, sx_in, sx_out = both(robot, lib, name)
    rng = np.random.default_rng(11)
    point = random_point(sx, rng, robot, norm)
    weights = [cs.DM(rng.uniform(-1, 1, sx.size_out(o))) for o in range(sx.n_out())]
    lam_mx = sum(cs.dot(w, cs.densify(y)) for w, y in zip(weights, mx_out))
    lam_sx = sum(cs.dot(w, cs.densify(y)) for w, y in zip(weights, sx_out))
    for i in range(sx.n_in()):
        for o in range(sx.n_out()):
            Jm = cs.Function("Jm", mx_in, [cs.jacobian(mx_out[o], mx_in[i])])
            Js = cs.Function("Js", sx_in, [cs.jacobian(sx_out[o], sx_in[i])])
            assert Jm.sparsity_out(0) == Js.sparsity_out(0), (name, o, i)
            assert relative(Jm(*point), Js(*point)) <= 1e-9, (name, o, i)
        # jtimes, forward and reverse, with a random seed
        seed = cs.DM(rng.uniform(-1, 1, sx.size_in(i)))
        out_seed = cs.DM(rng.uniform(-1, 1, sx.size_out(0)))
        fm = cs.Function("fm", mx_in, [cs.jtimes(mx_out[0], mx_in[i], seed),
                                       cs.jtimes(mx_out[0], mx_in[i], out_seed, True)])
        fs = cs.Function("fs", sx_in, [cs.jtimes(sx_out[0], sx_in[i], seed),
                                       cs.jtimes(sx_out[0], sx_in[i], out_seed, True)])
        for a, b in zip(fm.call(point), fs.call(point)):
            assert relative(a, b) <= 1e-9, (name, i)
        # the Hessian of a weighted sum of the outputs, with respect to each input and all
        Hm = cs.Function("Hm", mx_in, [cs.hessian(lam_mx, mx_in[i])[0]])
        Hs = cs.Function("Hs", sx_in, [cs.hessian(lam_sx, sx_in[i])[0]])
        assert relative(Hm(*point), Hs(*point)) <= 1e-8, (name, i)
    xm, xs = cs.vertcat(*[cs.vec(x) for x in mx_in]), cs.vertcat(*[cs.vec(x) for x in sx_in])
    Hm = cs.Function("Hm", mx_in, [cs.hessian(lam_mx, xm)[0]])
    Hs = cs.Function("Hs", sx_in, [cs.hessian(lam_sx, xs)[0]])
    assert relative(Hm(*point), Hs(*point)) <= 1e-8, name


def test_compiled_library_is_actually_called(generated):
    """The jac_ of the external is the library's: CasADi reports calls to an External."""
    robot, lib = generated
    ext = lib["forward_dynamics"]
    jac = ext.jacobian()
    assert jac.is_a("External")
    assert jac.name() == "jac_" + ext.name()
    assert ext.reverse(1).is_a("External") and ext.reverse(1).jacobian().is_a("External")


def ur5_ocp(fd, solver_kind, n_intervals=6, expand=False):
    """A small UR5 point-to-point OCP, RK4 multiple shooting on forward dynamics, least
    torque; IPOPT with the exact Hessian. Returns (cost, iterations, status)."""
    nq, dt = 6, 0.1
    q_goal = np.array([0.6, -0.5, 0.7, -0.3, 0.5, 0.2])

    def step(x, u):
        def f(x):
            return cs.vertcat(x[nq:], fd(x[:nq], x[nq:], u))
        k1 = f(x)
        k2 = f(x + dt / 2 * k1)
        k3 = f(x + dt / 2 * k2)
        k4 = f(x + dt * k3)
        return x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)

    if solver_kind == "opti":
        opti = cs.Opti()
        X, U = opti.variable(2 * nq, n_intervals + 1), opti.variable(nq, n_intervals)
        opti.minimize(cs.sumsqr(U) * dt)
        for k in range(n_intervals):
            opti.subject_to(X[:, k + 1] == step(X[:, k], U[:, k]))
        opti.subject_to(X[:, 0] == 0)
        opti.subject_to(X[:, n_intervals] == cs.vertcat(q_goal, np.zeros(nq)))
        opti.set_initial(X, np.tile(np.concatenate([q_goal / 2, np.zeros(nq)]),
                                    (n_intervals + 1, 1)).T)
        opti.solver("ipopt", {"print_time": False, "expand": expand},
                    {"print_level": 0, "sb": "yes", "tol": 1e-10})
        sol = opti.solve()
        return sol.value(opti.f), sol.stats()["iter_count"], sol.stats()["return_status"]
    w = cs.MX.sym("w", 2 * nq * (n_intervals + 1) + nq * n_intervals)
    X = cs.reshape(w[:2 * nq * (n_intervals + 1)], 2 * nq, n_intervals + 1)
    U = cs.reshape(w[2 * nq * (n_intervals + 1):], nq, n_intervals)
    g = [X[:, k + 1] - step(X[:, k], U[:, k]) for k in range(n_intervals)]
    g += [X[:, 0], X[:, n_intervals] - cs.vertcat(q_goal, np.zeros(nq))]
    nlp = {"x": w, "f": cs.sumsqr(U) * dt, "g": cs.vertcat(*g)}
    solver = cs.nlpsol("s", "ipopt", nlp, {"print_time": False, "expand": expand,
                                            "ipopt": {"print_level": 0, "sb": "yes",
                                                      "tol": 1e-10}})
    x0 = np.concatenate([np.tile(np.concatenate([q_goal / 2, np.zeros(nq)]), n_intervals + 1),
                         np.zeros(nq * n_intervals)])
    r = solver(x0=x0, lbg=0, ubg=0)
    return float(r["f"]), solver.stats()["iter_count"], solver.stats()["return_status"]


@pytest.fixture(scope="module")
def ur5_fd(tmp_path_factory):
    robot = casadyn.Robot(UR5)
    lib = robot.generate(tmp_path_factory.mktemp("ur5_fd"), functions=["forward_dynamics"])
    return robot.function("forward_dynamics"), lib["forward_dynamics"]


@pytest.mark.parametrize("kind", ["opti", "nlpsol"])
@pytest.mark.parametrize("expand", [False, True], ids=["mx", "expand"])
def test_ipopt_exact_hessian_with_the_compiled_function(ur5_fd, kind, expand):
    symbolic, compiled = ur5_fd
    cost_sx, iterations_sx, status_sx = ur5_ocp(symbolic, kind, expand=expand)
    cost, iterations, status = ur5_ocp(compiled, kind, expand=expand)
    assert status == status_sx == "Solve_Succeeded"
    assert iterations == iterations_sx
    assert abs(cost - cost_sx) <= 1e-8 * abs(cost_sx)


def test_no_derivative_symbols_leaves_them_out_and_the_cache_regenerates(tmp_path):
    robot = casadyn.Robot(UR5)
    lib = robot.generate(tmp_path, functions=["inverse_dynamics"], derivative_symbols=False)
    f = lib.manifest["functions"][0]
    assert f["derivative_symbols"] == [] and lib.manifest["derivative_symbols"] is False
    library = ctypes.CDLL(os.fspath(lib.library))
    with pytest.raises(AttributeError):
        getattr(library, "jac_inverse_dynamics")
    q = cs.MX.sym("q", 6)
    with pytest.raises(RuntimeError):
        cs.Function("J", [q], [cs.jacobian(lib["inverse_dynamics"](q, q, q), q)])
    again = robot.generate(tmp_path, functions=["inverse_dynamics"])
    assert not again.cached  # a library without them is never reused when they are asked for
    assert again.manifest["functions"][0]["derivative_symbols"] == [
        "jac_inverse_dynamics", "adj1_inverse_dynamics", "jac_adj1_inverse_dynamics"]
    # exported now (a copy: dlopen would return the first library loaded from that path)
    copy = tmp_path / "copy" / again.library.name
    copy.parent.mkdir()
    copy.write_bytes(again.library.read_bytes())
    ctypes.CDLL(os.fspath(copy)).jac_adj1_inverse_dynamics
    assert robot.generate(tmp_path, functions=["inverse_dynamics"]).cached


def test_cli_no_derivative_symbols(tmp_path):
    cli = os.environ.get("CASADYN_BIN", str(ROOT / "build/casadyn"))
    subprocess.run([cli, "generate", str(UR5), "--out", str(tmp_path), "--functions", "gravity",
                    "--no-derivative-symbols"], check=True, capture_output=True)
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    assert manifest["derivative_symbols"] is False
    assert manifest["functions"][0]["derivative_symbols"] == []


def test_the_pages_python_snippet_runs(tmp_path):
    """docs/derivative_symbols.md's Python snippet, run as written (in a copy of the paths it
    names, so that its out/ folder lands in tmp_path)."""
    page = (ROOT / "docs/derivative_symbols.md").read_text()
    snippet = page.split("```python\n", 1)[1].split("```", 1)[0]
    (tmp_path / "models").symlink_to(ROOT / "models")
    r = subprocess.run([os.sys.executable, "-c", snippet], cwd=tmp_path, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "(6, 6)"


def test_the_readmes_optimiser_snippet_runs(tmp_path):
    """The README's quick start of a compiled function inside Opti, run as written."""
    blocks = (ROOT / "README.md").read_text().split("```python\n")[1:]
    snippet = [b.split("```", 1)[0] for b in blocks if "opti.solve()" in b][0]
    (tmp_path / "models").symlink_to(ROOT / "models")
    r = subprocess.run([os.sys.executable, "-c", snippet], cwd=tmp_path, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split() == ["Solve_Succeeded", "(1000,", "6)"]


def floating_statics(robot, id_function, kind, expand):
    """A floating-base NLP: the UR5 on a free base, the configuration q (raw, the quaternion's
    four entries free) that least needs joint torques to hold still, near a reference, its
    quaternion of unit norm; IPOPT with the exact Hessian through Opti or nlpsol."""
    nq, nv = robot.nq, robot.nv
    reference = np.array([0.1, -0.2, 0.3, 0.0, 0.0, 0.0, 1.0, 0.3, -0.6, 0.9, -0.2, 0.4, 0.1])
    q = cs.MX.sym("q", nq)
    tau = id_function(q, cs.DM.zeros(nv), cs.DM.zeros(nv))
    f = cs.sumsqr(tau[6:]) + 10 * cs.sumsqr(q - reference)
    g = cs.sumsqr(q[3:7]) - 1
    options = {"print_time": False, "expand": expand,
               "ipopt": {"print_level": 0, "sb": "yes", "tol": 1e-10}}
    if kind == "nlpsol":
        solver = cs.nlpsol("s", "ipopt", {"x": q, "f": f, "g": g}, options)
        r = solver(x0=reference + 0.05, lbg=0, ubg=0)
        return float(r["f"]), solver.stats()["iter_count"], solver.stats()["return_status"]
    opti = cs.Opti()
    x = opti.variable(nq)
    opti.minimize(cs.substitute(f, q, x))
    opti.subject_to(cs.substitute(g, q, x) == 0)
    opti.set_initial(x, reference + 0.05)
    opti.solver("ipopt", {"print_time": False, "expand": expand},
                {"print_level": 0, "sb": "yes", "tol": 1e-10})
    sol = opti.solve()
    return sol.value(opti.f), sol.stats()["iter_count"], sol.stats()["return_status"]


@pytest.fixture(scope="module")
def ur5_floating_id(tmp_path_factory):
    robot = casadyn.Robot(UR5, floating_base=True)
    lib = robot.generate(tmp_path_factory.mktemp("ur5_floating_id"),
                         functions=["inverse_dynamics"])
    return robot, lib


@pytest.mark.parametrize("kind", ["opti", "nlpsol"])
@pytest.mark.parametrize("expand", [False, True], ids=["mx", "expand"])
def test_ipopt_on_a_floating_base(ur5_floating_id, kind, expand):
    robot, lib = ur5_floating_id
    cost_sx, iterations_sx, status_sx = floating_statics(
        robot, robot.function("inverse_dynamics"), kind, expand)
    cost, iterations, status = floating_statics(robot, lib["inverse_dynamics"], kind, expand)
    assert status == status_sx == "Solve_Succeeded"
    assert iterations == iterations_sx
    assert abs(cost - cost_sx) <= 1e-8 * abs(cost_sx)


def test_symbols_left_out_under_max_instructions_never_refuse(tmp_path):
    """Symbols that would take the functions over max_instructions are left out (second order
    first), with a message; the functions are generated."""
    robot = casadyn.Robot(UR5)
    full = robot.generate(tmp_path / "full", functions=["forward_dynamics"], compile=False)
    sizes = full.manifest["functions"][0]["derivative_symbol_sizes"]
    # the function itself, or the estimate generate checks before building it where larger
    function = max(full.manifest["functions"][0]["n_instructions"],
                   full.manifest["functions"][0]["n_instructions_estimate"])
    first_order = function + sizes[0]["n_instructions"] + sizes[1]["n_instructions"]
    limit = first_order + sizes[2]["n_instructions"] // 2  # room for jac_ and adj1_ only
    lib = robot.generate(tmp_path / "limited", functions=["forward_dynamics"], compile=False,
                         max_instructions=limit)
    f = lib.manifest["functions"][0]
    assert f["derivative_symbols"] == ["jac_forward_dynamics", "adj1_forward_dynamics"]
    assert any("would take the functions over --max-instructions" in m and
               "jac_adj1_ of forward_dynamics" in m for m in lib.left_out), lib.left_out
    none = robot.generate(tmp_path / "none", functions=["forward_dynamics"], compile=False,
                          max_instructions=function + 10)
    assert none.manifest["functions"][0]["derivative_symbols"] == []
    assert any("all three of forward_dynamics" in m for m in none.left_out), none.left_out

"""casadyn.dask on a LocalCluster of two worker processes: evaluate() on dask arrays equals
evaluate_batch bit for bit, each worker loads the library from the folder (no CasADi object in
the task graph), Zarr and Parquet files in and out, and many UR5 optimal control problems (the
problem of examples/ur5_min_torque.py) solved one per task with the NLP built once per worker;
the snippets of the docs that use it, run as written."""
import os
import subprocess
import sys
from pathlib import Path

import casadi as cs
import cloudpickle
import numpy as np
import pytest

import casadyn

dask = pytest.importorskip("dask")
import dask.array as da  # noqa: E402
import casadyn.dask  # noqa: E402
from dask.distributed import Client, LocalCluster  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
UR5 = ROOT / "models/paper/ur5_mod.urdf"
FUNCTIONS = ["forward_dynamics", "forward_dynamics_derivatives", "mass_matrix", "kinetic_energy",
             "inverse_dynamics_fext"]
# the workers unpickle this module's functions (solve's build) by value: they cannot import it
cloudpickle.register_pickle_by_value(sys.modules[__name__])


@pytest.fixture(scope="module")
def client():
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as c:
        yield c


@pytest.fixture(scope="module")
def folder(tmp_path_factory):
    out = tmp_path_factory.mktemp("dask") / "ur5"
    casadyn.Robot(UR5).generate(out, functions=FUNCTIONS, derivative_symbols=False)
    return out


def samples(lib, name, n, seed):
    f = lib[name]
    rng = np.random.default_rng(seed)
    return [rng.uniform(-1.0, 1.0, (n, f.size1_in(i)) if f.size2_in(i) == 1 else
                        (n, f.size1_in(i), f.size2_in(i))) for i in range(f.n_in())]


@pytest.mark.parametrize("name", FUNCTIONS)
def test_evaluate_equals_evaluate_batch(client, folder, name):
    lib = casadyn.dask.functions(folder)
    inputs = samples(lib, name, 1003, seed=21)
    chunked = [da.from_array(x, chunks=(250,) + x.shape[1:]) for x in inputs]
    got = casadyn.dask.evaluate(folder, name, *chunked)
    want = lib.evaluate_batch(name, *inputs)
    assert len(got) == len(want)
    for g, w in zip(got, want):
        assert g.shape == w.shape and g.chunks[0] == (250, 250, 250, 250, 3)
    for g, w in zip(dask.compute(*got), want):
        np.testing.assert_array_equal(g, w)


def test_workers_load_the_library_themselves(client, folder):
    lib = casadyn.dask.functions(folder)
    q, v, tau = samples(lib, "forward_dynamics", 40, seed=22)
    a, = casadyn.dask.evaluate(folder, "forward_dynamics", da.from_array(q, chunks=10), v, tau)
    # the graph holds the folder's path, the name and numbers: no CasADi object to pickle
    assert b"casadi" not in cloudpickle.dumps(dict(a.__dask_graph__()))
    a = a.compute()
    loaded = client.run(lambda: [str(p) for p in casadyn.dask._loaded])
    assert len(loaded) == 2 and all(str(folder.resolve()) in v for v in loaded.values())
    np.testing.assert_array_equal(a, lib.evaluate_batch("forward_dynamics", q, v, tau)[0])


def test_threads_within_a_task_and_numpy_inputs(client, folder):
    lib = casadyn.dask.functions(folder)
    q, v, tau = samples(lib, "forward_dynamics", 64, seed=23)
    a, = casadyn.dask.evaluate(folder, "forward_dynamics", q, v, tau, threads=2)
    np.testing.assert_array_equal(a.compute(), lib.evaluate_batch("forward_dynamics", q, v, tau)[0])


def test_errors(client, folder, tmp_path):
    q = np.zeros((4, 6))
    with pytest.raises(ValueError, match="no function 'gravity'"):
        casadyn.dask.evaluate(folder, "gravity", q)
    with pytest.raises(ValueError, match="takes 3 inputs"):
        casadyn.dask.evaluate(folder, "forward_dynamics", q, q)
    with pytest.raises(ValueError, match=r"input v of forward_dynamics: an array \(N, 6\)"):
        casadyn.dask.evaluate(folder, "forward_dynamics", q, q[:, :5], q)
    with pytest.raises(ValueError, match="threads"):
        casadyn.dask.evaluate(folder, "forward_dynamics", q, q, q, threads=0)
    casadyn.Robot(UR5).generate(tmp_path, functions=["gravity"], compile=False,
                                derivative_symbols=False)
    with pytest.raises(ValueError, match="compile=False"):
        casadyn.dask.evaluate(tmp_path, "gravity", q)


def test_zarr_in_and_out(client, folder, tmp_path):
    zarr = pytest.importorskip("zarr")
    lib = casadyn.dask.functions(folder)
    inputs = samples(lib, "forward_dynamics_derivatives", 500, seed=24)
    source = zarr.open_group(tmp_path / "states.zarr", mode="w")
    for x, name in zip(inputs, ["q", "v", "tau"]):
        source.create_array(name, shape=x.shape, chunks=(128, 6), dtype="f8")[:] = x
    casadyn.dask.evaluate_zarr(folder, "forward_dynamics_derivatives", tmp_path / "states.zarr",
                               tmp_path / "derivatives.zarr")
    result = zarr.open_group(tmp_path / "derivatives.zarr", mode="r")
    want = lib.evaluate_batch("forward_dynamics_derivatives", *inputs)
    for name, w in zip(["da_dq", "da_dv", "da_dtau"], want):
        assert result[name].chunks == (128, 6, 6)
        np.testing.assert_array_equal(result[name][:], w)
    with pytest.raises(ValueError, match="no array 'tau'"):
        missing = zarr.open_group(tmp_path / "missing.zarr", mode="w")
        for x, name in zip(inputs[:2], ["q", "v"]):
            missing.create_array(name, shape=x.shape, dtype="f8")[:] = x
        casadyn.dask.evaluate_zarr(folder, "forward_dynamics", tmp_path / "missing.zarr",
                                   tmp_path / "out.zarr")


def test_parquet_in_and_out(client, folder, tmp_path):
    pa = pytest.importorskip("pyarrow")
    import pyarrow.parquet as pq

    lib = casadyn.dask.functions(folder)
    parts = [samples(lib, "mass_matrix", n, seed=25 + n) for n in (7, 100, 31)]
    (tmp_path / "states").mkdir()
    for k, (q,) in enumerate(parts):
        columns = {f"q_{i}": q[:, i] for i in range(6)}
        columns["label"] = np.arange(len(q))  # not an input: ignored
        pq.write_table(pa.table(columns), tmp_path / "states" / f"part{k}.parquet")
    written = casadyn.dask.evaluate_parquet(folder, "mass_matrix", tmp_path / "states",
                                            tmp_path / "matrices")
    assert [p.name for p in written] == ["part0.parquet", "part1.parquet", "part2.parquet"]
    for path, (q,) in zip(written, parts):
        table = pq.read_table(path)
        assert table.column_names == [f"M_{i}_{j}" for i in range(6) for j in range(6)]
        M = np.stack([table.column(c).to_numpy() for c in table.column_names], axis=1)
        np.testing.assert_array_equal(M.reshape(-1, 6, 6),
                                      lib.evaluate_batch("mass_matrix", q)[0])
    with pytest.raises(FileNotFoundError):
        casadyn.dask.evaluate_parquet(folder, "mass_matrix", tmp_path / "none", tmp_path / "x")


# ------------------------------------------------------------------ many OCPs

INTERVALS, DURATION = 10, 2.0


def build_min_torque(lib):
    """examples/ur5_min_torque.py's problem on the library's inverse_dynamics (its exact Hessian
    from jac_adj1_inverse_dynamics), the goal a parameter: built once, solved per goal."""
    ID = lib["inverse_dynamics"]
    joints = lib.manifest["joints"]
    lower, upper = np.array([j["lower"] for j in joints]), np.array([j["upper"] for j in joints])
    effort = np.array([j["effort"] for j in joints])
    n, N = 6, INTERVALS
    dt = DURATION / N
    opti = cs.Opti()
    Q, V, A = opti.variable(n, N + 1), opti.variable(n, N + 1), opti.variable(n, N)
    goal = opti.parameter(n)
    tau = ID.map(N)(Q[:, :N], V[:, :N], A)
    opti.minimize((cs.sumsqr(tau) + cs.sumsqr(V)) * dt)
    opti.subject_to(Q[:, 1:] == Q[:, :N] + dt * V[:, :N] + 0.5 * dt**2 * A)
    opti.subject_to(V[:, 1:] == V[:, :N] + dt * A)
    opti.subject_to(Q[:, 0] == 0)
    opti.subject_to(Q[:, N] == goal)
    opti.subject_to(V[:, 0] == 0)
    opti.subject_to(V[:, N] == 0)
    for i in range(n):
        opti.subject_to(opti.bounded(-effort[i], tau[i, :], effort[i]))
        opti.subject_to(opti.bounded(lower[i], Q[i, :], upper[i]))
    opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "sb": "yes"})
    token = os.urandom(8).hex()  # this build's: a second build would give another

    def solve_one(q_goal):
        opti.set_value(goal, q_goal)
        opti.set_initial(Q, np.linspace(np.zeros(n), q_goal, N + 1).T)
        opti.set_initial(V, 0)
        opti.set_initial(A, 0)
        sol = opti.solve()
        return {"cost": float(sol.value(opti.f)), "iterations": sol.stats()["iter_count"],
                "status": sol.stats()["return_status"], "q": sol.value(Q), "pid": os.getpid(),
                "build": token}
    return solve_one


@pytest.fixture(scope="module")
def ocp_folder(tmp_path_factory):
    out = tmp_path_factory.mktemp("dask_ocp") / "ur5"
    casadyn.Robot(UR5).generate(out, functions=["inverse_dynamics"])  # with derivative symbols
    return out


def test_many_ocps_one_task_each(client, ocp_folder):
    goal = np.array([1.2, -1.0, 1.5, -0.5, 1.0, 0.5])
    goals = [goal * s for s in (1.0, 0.8, 0.6, 0.4, -0.5, 0.9)]
    results = casadyn.dask.solve(ocp_folder, build_min_torque, goals)
    assert [r["status"] for r in results] == ["Solve_Succeeded"] * len(goals)
    # the NLP built once per worker process, both workers used
    builds = {}
    for r in results:
        builds.setdefault(r["pid"], set()).add(r["build"])
    assert len(builds) == 2 and all(len(b) == 1 for b in builds.values()), builds
    # the same solves in this process, one after the other on one NLP
    here = build_min_torque(casadyn.dask.functions(ocp_folder))
    for r, g in zip(results, goals):
        s = here(g)
        assert r["iterations"] == s["iterations"]
        assert abs(r["cost"] - s["cost"]) <= 1e-9 * s["cost"]
        np.testing.assert_allclose(r["q"], s["q"], rtol=0, atol=1e-8)
        np.testing.assert_allclose(r["q"][:, -1], g, atol=1e-8)
    # example's goal: its --quick cost (docs/examples.md: 1596.321861)
    assert abs(results[0]["cost"] - 1596.321861) < 1e-5


# ------------------------------------------------------------------ the docs' snippets

def test_every_function_has_a_docstring():
    for name in casadyn.dask.__all__:
        assert getattr(casadyn.dask, name).__doc__, name


def run_snippet(snippet, cwd):
    (cwd / "models").symlink_to(ROOT / "models")
    r = subprocess.run([sys.executable, "-c", snippet], cwd=cwd, capture_output=True, text=True,
                       timeout=300)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_the_modules_snippet_runs(tmp_path):
    """casadyn.dask's docstring (docs/python_api.md) runs as written."""
    lines = casadyn.dask.__doc__.split("\n\n")[1].splitlines()
    snippet = "\n".join(line[4:] for line in lines)
    assert run_snippet(snippet, tmp_path).strip() == "(10000, 6)"


def test_the_readmes_threads_snippet_runs(tmp_path):
    """The README's lines on threads= after the evaluate_batch snippet, run as written."""
    blocks = [b.split("```", 1)[0] for b in
              (ROOT / "README.md").read_text().split("```python\n")[1:]]
    snippet = [b for b in blocks if "threads=2)" in b and "opti" not in b][0]
    assert run_snippet(snippet, tmp_path).split() == ["True", "True"]

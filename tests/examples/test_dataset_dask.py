"""examples/dataset_dask.py, small: on a LocalCluster of two worker processes, and on a cluster
started as docs/examples.md says (`dask scheduler`, `dask worker`, the example given the
scheduler's address and a Zarr group to write). The example checks its samples against the
single-process paths itself and prints one JSON line."""
import json
import socket
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from oracles import crosscheck as peers  # tests/oracles/crosscheck.py

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "examples/dataset_dask.py"
DASK = Path(sys.executable).parent / "dask"


def run_example(*args: str) -> dict:
    r = subprocess.run([sys.executable, str(EXAMPLE), *args], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    lines = [line for line in r.stdout.splitlines() if line.startswith("{")]
    assert len(lines) == 1, r.stdout
    return json.loads(lines[0])


def test_local_cluster(tmp_path):
    result = run_example("--samples", "20000", "--workers", "2", "--out", str(tmp_path / "ur5"))
    assert result["samples"] == 20000 and result["workers"] == 2 and result["tasks"] == 8
    assert result["equal_to_evaluate_batch"] and result["relative_difference_numeric"] < 1e-12
    assert result["samples_per_second"] > 0


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_scheduler_address_and_zarr(tmp_path):
    zarr = pytest.importorskip("zarr")
    port = free_port()
    address = f"tcp://127.0.0.1:{port}"
    started = [subprocess.Popen([str(DASK), "scheduler", "--host", "127.0.0.1", "--port",
                                 str(port), "--no-dashboard"], cwd=tmp_path,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)]
    try:
        for _ in range(2):
            started.append(subprocess.Popen(
                [str(DASK), "worker", address, "--nthreads", "1", "--no-dashboard",
                 "--local-directory", str(tmp_path / "workers")], cwd=tmp_path,
                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        from dask.distributed import Client
        with Client(address, timeout=60) as client:  # both workers up before the example
            client.wait_for_workers(2, timeout=60)
        result = run_example("--scheduler", address, "--samples", "5000",
                             "--out", str(tmp_path / "shared/ur5_dataset"),
                             "--zarr", str(tmp_path / "shared/ur5.zarr"))
    finally:
        for p in reversed(started):
            p.terminate()
        for p in started:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()
    assert result["workers"] == 2 and result["equal_to_evaluate_batch"]
    group = zarr.open_group(tmp_path / "shared/ur5.zarr", mode="r")
    shapes = {k: group[k].shape for k in group.array_keys()}
    assert shapes == {"q": (5000, 6), "v": (5000, 6), "tau": (5000, 6), "a": (5000, 6),
                      "da_dq": (5000, 6, 6), "da_dv": (5000, 6, 6), "da_dtau": (5000, 6, 6)}
    # the written accelerations are those of this process's library on the written states
    import casadyn.dask
    lib = casadyn.dask.functions(tmp_path / "shared/ur5_dataset")
    a, = lib.evaluate_batch("forward_dynamics", group["q"][:100], group["v"][:100],
                            group["tau"][:100])
    np.testing.assert_array_equal(group["a"][:100], a)
    # Reference: Pinocchio's aba and its derivatives (computeABADerivatives) on a few rows
    pr = peers.PinocchioRobot(peers.robot_by_name("ur5_mod"))
    for k in (0, 1, 4999):
        s = {name: np.asarray(group[name][k]) for name in ("q", "v", "tau")}
        want = pr.evaluate("forward_dynamics", s)
        np.testing.assert_allclose(group["a"][k], want, rtol=0,
                                   atol=1e-9 * (1 + np.max(np.abs(want))))
        d = pr.derivatives("forward_dynamics", s)
        for name, key in (("da_dq", "da_dq"), ("da_dv", "da_dv"), ("da_dtau", "da_dtau")):
            np.testing.assert_allclose(group[name][k], d[key], rtol=0,
                                       atol=1e-9 * (1 + np.max(np.abs(d[key]))), err_msg=name)

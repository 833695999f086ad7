"""UR5 forward dynamics and its derivatives for N random states, on a Dask cluster.

Generates the library once (forward_dynamics and forward_dynamics_derivatives, compiled), starts
a LocalCluster of K worker processes (one thread each), draws the states on the workers (q
uniform within the URDF's joint limits, v and tau uniform in [-1, 1], dask's random generator
with a fixed seed: the same states for the same --samples and --chunk), and maps
casadyn.dask.evaluate over the chunks: each worker loads lib<robot>.so from the folder itself.
Then checks a few samples against the single-process paths (GeneratedFunctions.evaluate_batch:
the same code, equal bit for bit; robot.forward_dynamics: the library's double path, equal to
rounding) and prints one JSON line with the samples per second.

    python examples/dataset_dask.py --samples 1000000 --workers 2
    python examples/dataset_dask.py --samples 100000 --zarr ur5_dataset.zarr   # keep the dataset
    python examples/dataset_dask.py --scheduler tcp://HOST:8786 --out /shared/ur5_dataset

On a real cluster, --scheduler names the scheduler (dask-scheduler, dask-worker on the
machines) in place of the LocalCluster, and --out (and --zarr) must be folders that this
machine and every worker see under the same path.
"""
import argparse
import json
import os
import tempfile
import time
from pathlib import Path

import dask
import dask.array as da
import numpy as np

import casadyn
import casadyn.dask

URDF = Path(__file__).resolve().parents[1] / "models/paper/ur5_mod.urdf"
SEED = 26


def states(robot, n, chunk):
    """q within the joint limits, v and tau in [-1, 1]: (n, 6) dask arrays of `chunk` rows."""
    lower = np.array([j["lower"] for j in robot.joints])
    upper = np.array([j["upper"] for j in robot.joints])
    rng = da.random.default_rng(SEED)
    shape, chunks = (n, robot.nv), (chunk, robot.nv)
    q = lower + (upper - lower) * rng.uniform(0.0, 1.0, shape, chunks=chunks)
    v = rng.uniform(-1.0, 1.0, shape, chunks=chunks)
    tau = rng.uniform(-1.0, 1.0, shape, chunks=chunks)
    return q, v, tau


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--samples", type=int, default=1_000_000)
    p.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes")
    p.add_argument("--chunk", type=int, default=0,
                   help="samples per task (default: four tasks per worker, at most 100 000 "
                   "samples each)")
    p.add_argument("--scheduler", help="a running cluster's scheduler address, e.g. "
                   "tcp://HOST:8786 (default: a LocalCluster of --workers processes)")
    p.add_argument("--urdf", default=str(URDF))
    p.add_argument("--out", default=str(Path(tempfile.gettempdir()) / "casadyn-ur5-dataset"),
                   help="folder of the generated library (reused while up to date)")
    p.add_argument("--zarr", help="also write the states and results to this Zarr group")
    p.add_argument("--check", type=int, default=16, help="samples checked in this process")
    args = p.parse_args()
    if args.samples < 1 or args.workers < 1:
        p.error("--samples and --workers must be at least 1")

    from dask.distributed import Client, LocalCluster, wait

    robot = casadyn.Robot(args.urdf)
    lib = robot.generate(args.out, functions=["forward_dynamics"], derivatives=True,
                         derivative_symbols=False)
    cluster = None if args.scheduler else LocalCluster(
        n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None)
    client = Client(args.scheduler or cluster)
    workers = len(client.nthreads())
    chunk = args.chunk or max(1, min(100_000, -(-args.samples // (4 * workers))))

    q, v, tau = states(robot, args.samples, chunk)
    a, = casadyn.dask.evaluate(args.out, "forward_dynamics", q, v, tau)
    da_dq, da_dv, da_dtau = casadyn.dask.evaluate(args.out, "forward_dynamics_derivatives",
                                                  q, v, tau)
    arrays = {"q": q, "v": v, "tau": tau, "a": a, "da_dq": da_dq, "da_dv": da_dv,
              "da_dtau": da_dtau}
    start = time.perf_counter()
    if args.zarr:
        dask.compute(*[da.to_zarr(x, args.zarr, component=k, compute=False, mode="w")
                       for k, x in arrays.items()])
        arrays = {k: da.from_zarr(args.zarr, component=k) for k in arrays}
    else:
        arrays = dict(zip(arrays, client.persist(list(arrays.values()))))
        wait(list(arrays.values()))
    seconds = time.perf_counter() - start

    # a few samples, spread over the chunks, against this process's paths
    rows = np.unique(np.linspace(0, args.samples - 1, min(args.check, args.samples)).astype(int))
    got = {k: np.asarray(x) for k, x in zip(arrays, dask.compute(*[x[rows]
                                                                      for x in arrays.values()]))}
    batch = lib.evaluate_batch("forward_dynamics", got["q"], got["v"], got["tau"])
    batch += lib.evaluate_batch("forward_dynamics_derivatives", got["q"], got["v"], got["tau"])
    for name, want in zip(["a", "da_dq", "da_dv", "da_dtau"], batch):
        if not np.array_equal(got[name], want):
            raise SystemExit(f"dataset_dask: {name} differs from evaluate_batch in this process")
    numeric = robot.forward_dynamics(got["q"], got["v"], got["tau"])
    difference = float(np.max(np.abs(numeric - got["a"])) / (1.0 + np.max(np.abs(numeric))))
    if difference > 1e-9:
        raise SystemExit(f"dataset_dask: a differs from robot.forward_dynamics by {difference}")
    print(json.dumps({
        "example": "dataset_dask", "samples": args.samples, "workers": workers, "chunk": chunk,
        "tasks": -(-args.samples // chunk), "seconds": round(seconds, 4),
        "samples_per_second": round(args.samples / seconds, 1), "checked": len(rows),
        "equal_to_evaluate_batch": True, "relative_difference_numeric": difference,
        "zarr": args.zarr, "load_average": [round(x, 2) for x in os.getloadavg()]}))
    client.close()
    if cluster is not None:
        cluster.close()


if __name__ == "__main__":
    main()

"""casadyn.dask: compiled functions on the chunks of Dask arrays, Zarr and Parquet files, and
many optimal control problems at once, on every core of a machine or on a cluster.

    from dask.distributed import Client, LocalCluster
    import dask.array as da
    import casadyn, casadyn.dask
    casadyn.Robot("models/paper/ur5_mod.urdf").generate("out/ur5_dask", functions=[
        "forward_dynamics"], derivative_symbols=False)   # a folder that every worker sees
    client = Client(LocalCluster(n_workers=2, threads_per_worker=1))
    rng = da.random.default_rng(0)
    q, v, tau = (rng.uniform(-1, 1, (10000, 6), chunks=(2500, 6)) for _ in range(3))
    a, = casadyn.dask.evaluate("out/ur5_dask", "forward_dynamics", q, v, tau)
    print(a.compute().shape)                                 # (10000, 6)

(In a script, start the cluster under `if __name__ == "__main__":`: Dask starts its worker
processes by spawning Python anew, which imports the script's module.)

Each worker loads the generated library itself, from the folder `generate` wrote
(GeneratedFunctions.load: manifest.json, lib<robot>.so), once per process; tasks carry the
folder's path, the function's name and numpy arrays, never a pickled CasADi object. The same
code runs on a cluster: `Client("tcp://SCHEDULER:8786")` in place of the LocalCluster, with the
folder on a file system that the client and every worker see under the same path (generate
on one machine, then copy the folder where needed; the library runs on CPUs like the one it
was compiled for: generate without `march` for a mixed cluster).

Every function here computes on Dask's current scheduler: the Client made last (a
distributed cluster), else Dask's local threads.
"""
from __future__ import annotations

import functools
import hashlib
import json
import os
import threading
from pathlib import Path
from typing import Any, Callable, Iterable

import cloudpickle
import dask
import dask.array as da
import numpy as np

from ._robot import GeneratedFunctions, PathLike, _threads

__all__ = ["functions", "evaluate", "evaluate_zarr", "evaluate_parquet", "solve"]

_loaded: dict = {}
_loading = threading.Lock()
_built = threading.local()  # the NLPs of solve(), per worker thread: CasADi is not thread-safe


def functions(out_dir: PathLike) -> GeneratedFunctions:
    """This process's GeneratedFunctions of the folder `out_dir` (GeneratedFunctions.load),
    loaded once per process and reused by every task that names the folder (reloaded where
    its manifest.json changed). What the workers call; the client may call it too."""
    out = Path(out_dir).resolve()
    stamp = (out / "manifest.json").stat().st_mtime_ns
    with _loading:
        entry = _loaded.get(out)
        if entry is None or entry[0] != stamp:
            entry = _loaded[out] = (stamp, GeneratedFunctions.load(out))
        return entry[1]


def _manifest_function(out_dir: PathLike, name: str) -> dict:
    """The function `name`'s entry in the folder's manifest.json (its inputs' and outputs'
    names and sizes), read on the client: no library loaded there."""
    manifest = json.loads((Path(out_dir) / "manifest.json").read_text())
    if not manifest.get("library"):
        raise ValueError(f"{out_dir} was generated with compile=False: casadyn.dask needs the "
                         "compiled library")
    entries = {f["name"]: f for f in manifest["functions"]}
    if name not in entries:
        raise ValueError(f"no function {name!r} in {out_dir}: {sorted(entries)}")
    return entries[name]


def _core_shape(argument: dict) -> tuple:
    """A sample's shape as evaluate_batch takes and returns it: (n,) for an n x 1 (or 1 x 1)
    argument, (rows, cols) for a matrix."""
    return (argument["rows"],) if argument["cols"] == 1 else (argument["rows"], argument["cols"])


def _evaluate_blocks(out_dir: str, name: str, threads: int, *blocks: np.ndarray) -> Any:
    """One chunk, on a worker: evaluate_batch on this process's library (the outputs as a
    tuple; one output as such, as apply_gufunc wants them)."""
    outputs = functions(out_dir).evaluate_batch(name, *blocks, threads=threads)
    return tuple(outputs) if len(outputs) > 1 else outputs[0]


def evaluate(out_dir: PathLike, name: str, *arrays: Any, threads: int = 1) -> list:
    """The compiled function `name` of the folder `out_dir` (what Robot.generate wrote, seen by
    every worker) on the chunks of dask arrays: one array per input, in the function's input
    order, each (N, n) for an n x 1 input or (N, rows, cols), chunked along N only (the other
    axes are made one chunk); other arrays go through da.asarray (Dask's default chunks: one
    for an array under 128 MiB). Returns a list of dask arrays, one per output, (N, n) or
    (N, rows, cols) with the inputs' chunks along N: each chunk is one task,
    GeneratedFunctions.evaluate_batch on the worker's own load of the library (in `threads`
    threads per task), computed once for all the outputs. Lazy: call .compute(), or store
    them (da.to_zarr). Raises ValueError for an unknown name, a folder
    without the compiled library, a wrong number of inputs or wrong shapes, threads < 1."""
    threads = _threads(threads)
    entry = _manifest_function(out_dir, name)
    inputs, outputs = entry["inputs"], entry["outputs"]
    if len(arrays) != len(inputs):
        raise ValueError(f"{name} takes {len(inputs)} inputs "
                         f"({', '.join(a['name'] for a in inputs)}), not {len(arrays)}")
    blocks, cores_in = [], []
    for k, (x, argument) in enumerate(zip(arrays, inputs)):
        x = da.asarray(x, dtype=np.float64)
        core = _core_shape(argument)
        if x.ndim != 1 + len(core) or x.shape[1:] != core:
            raise ValueError(f"input {argument['name']} of {name}: an array "
                             f"(N, {', '.join(map(str, core))}), not shape {x.shape}")
        blocks.append(x)
        cores_in.append("(" + ",".join(f"i{k}_{d}" for d in range(len(core))) + ")")
    sizes, cores_out = {}, []
    for k, argument in enumerate(outputs):
        dims = [f"o{k}_{d}" for d in range(len(_core_shape(argument)))]
        sizes.update(zip(dims, _core_shape(argument)))
        cores_out.append("(" + ",".join(dims) + ")")
    signature = ",".join(cores_in) + "->" + ",".join(cores_out)
    result = da.apply_gufunc(
        functools.partial(_evaluate_blocks, os.fspath(out_dir), name, threads), signature,
        *blocks, output_dtypes=[np.float64] * len(outputs) if len(outputs) > 1 else np.float64,
        output_sizes=sizes, allow_rechunk=True, vectorize=False)
    return list(result) if len(outputs) > 1 else [result]


def evaluate_zarr(out_dir: PathLike, name: str, source: Any, destination: Any,
                  threads: int = 1) -> None:
    """evaluate() on a Zarr group: `source` (a path or store) holds one array per input of
    `name`, named as the function's inputs (forward_dynamics: `q`, `v`, `tau`), each (N, n) or
    (N, rows, cols); its chunks along N are the tasks. Writes each output as an array of the
    group `destination` named as the output (`a`; forward_dynamics_derivatives: `da_dq`,
    `da_dv`, `da_dtau`), with the same chunks along N (an array of that name there is
    replaced). Computes on the current scheduler; the workers read and write the stores
    themselves (a path all of them see). Raises ValueError as evaluate(), and for an input
    missing from the group."""
    entry = _manifest_function(out_dir, name)
    arrays = []
    for argument in entry["inputs"]:
        try:
            arrays.append(da.from_zarr(source, component=argument["name"]))
        except (KeyError, FileNotFoundError) as e:
            raise ValueError(f"the Zarr group {source} has no array {argument['name']!r} "
                             f"(an input of {name})") from e
    results = evaluate(out_dir, name, *arrays, threads=threads)
    stores = [da.to_zarr(y, destination, component=argument["name"], compute=False, mode="w")
              for y, argument in zip(results, entry["outputs"])]
    dask.compute(*stores)


def _columns(argument: dict) -> list:
    """The Parquet columns of an argument: `<name>_<i>` for a vector's entry i, `<name>_<i>_<j>`
    for a matrix's row i, column j (row-major)."""
    core = _core_shape(argument)
    if len(core) == 1:
        return [f"{argument['name']}_{i}" for i in range(core[0])]
    return [f"{argument['name']}_{i}_{j}" for i in range(core[0]) for j in range(core[1])]


def _evaluate_parquet_file(out_dir: str, name: str, threads: int, source: str,
                           target: str) -> str:
    """One Parquet file, on a worker: read the inputs' columns, evaluate, write the outputs'."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    entry = _manifest_function(out_dir, name)
    table = pq.read_table(source, columns=[c for a in entry["inputs"] for c in _columns(a)])
    blocks = []
    for argument in entry["inputs"]:
        columns = [table.column(c).to_numpy() for c in _columns(argument)]
        blocks.append(np.stack(columns, axis=1).reshape((table.num_rows,) +
                                                        _core_shape(argument)))
    results = functions(out_dir).evaluate_batch(name, *blocks, threads=threads)
    out = {}
    for y, argument in zip(results, entry["outputs"]):
        flat = y.reshape(table.num_rows, -1)
        for c, column in enumerate(_columns(argument)):
            out[column] = flat[:, c]
    pq.write_table(pa.table(out), target)
    return target


def evaluate_parquet(out_dir: PathLike, name: str, source: PathLike, destination: PathLike,
                     threads: int = 1) -> list:
    """The compiled function `name` on Parquet files, one task per file: `source` a file or a
    folder of `*.parquet` files whose columns hold the inputs, `<input>_<i>` for entry i of a
    vector (forward_dynamics: q_0 ... q_5, v_0 ..., tau_0 ...), `<input>_<i>_<j>` for row i,
    column j of a matrix (other columns are ignored). Writes `destination/<file name>` for
    each, the outputs' columns named likewise (a_0 ... a_5; da_dq_0_0 ...), the rows in the
    same order; returns their paths, in the sorted order of the source files. Computes on the
    current scheduler; the workers read and write the files themselves (paths all of them
    see). Raises ValueError as evaluate(), FileNotFoundError where there is no source file."""
    threads = _threads(threads)
    _manifest_function(out_dir, name)
    source, destination = Path(source), Path(destination)
    files = sorted(source.glob("*.parquet")) if source.is_dir() else [source]
    if not files or not files[0].exists():
        raise FileNotFoundError(f"no Parquet file at {source}")
    destination.mkdir(parents=True, exist_ok=True)
    tasks = [dask.delayed(_evaluate_parquet_file, pure=False)(
        os.fspath(out_dir), name, threads, os.fspath(f), os.fspath(destination / f.name))
        for f in files]
    return [Path(p) for p in dask.compute(*tasks)]


def _solve_one(out_dir: str, build: Callable, key: str, problem: Any) -> Any:
    """One problem, on a worker: the NLP of (out_dir, build) built on this worker thread's
    first such task, then solved for `problem`."""
    cache = getattr(_built, "solvers", None)
    if cache is None:
        cache = _built.solvers = {}
    solver = cache.get((out_dir, key))
    if solver is None:
        solver = cache[(out_dir, key)] = build(functions(out_dir))
    return solver(problem)


def solve(out_dir: PathLike, build: Callable[[GeneratedFunctions], Callable[[Any], Any]],
          problems: Iterable[Any]) -> list:
    """Many optimal control problems (or any NLPs) solved in parallel, one task per problem.
    `build(functions)` takes the GeneratedFunctions of `out_dir` (the worker's own load of the
    compiled library: casadi.external functions, with their jac_/adj1_/jac_adj1_ symbols
    where generated, so IPOPT's exact Hessian runs the compiled code) and returns
    `solve_one(problem) -> result`; it runs once per worker thread (once per worker with
    threads_per_worker=1: the NLP is built once there and reused by every task), and
    `solve_one` once per problem. `build` and the problems travel by cloudpickle (a function
    defined in a script is sent by value; one in a module the workers import by reference),
    the results back likewise: return numbers and numpy arrays, not CasADi objects. Returns
    the results in the problems' order."""
    build_key = hashlib.sha256(cloudpickle.dumps(build)).hexdigest()
    tasks = [dask.delayed(_solve_one, pure=False)(os.fspath(out_dir), build, build_key, p)
             for p in problems]
    return list(dask.compute(*tasks))

"""GeneratedFunctions.evaluate_batch: compiled functions on N samples in one call (the loop in
C++ over the library's code, python/src/batch.cpp), against the same external called sample by
sample; shapes, threads, errors."""
import numpy as np
import pytest

import casadyn
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
UR5 = ROOT / "models/paper/ur5_mod.urdf"
FUNCTIONS = ["forward_dynamics", "mass_matrix", "pose:tool0", "forward_dynamics_derivatives",
             "kinetic_energy"]


@pytest.fixture(scope="module")
def lib(tmp_path_factory):
    robot = casadyn.Robot(UR5, floating_base=True)  # q: 13 entries, a quaternion among them
    return robot.generate(tmp_path_factory.mktemp("batch"), functions=FUNCTIONS,
                          derivative_symbols=False)


def samples(f, n, rng):
    return [rng.uniform(-1.0, 1.0, (n, f.size1_in(i)) if f.size2_in(i) == 1 else
                        (n, f.size1_in(i), f.size2_in(i))) for i in range(f.n_in())]


def one_by_one(f, inputs):
    """Each output as an (N, rows, cols) array from N single calls of the external."""
    n = inputs[0].shape[0]
    calls = [f.call([x[k] for x in inputs]) for k in range(n)]
    return [np.array([np.array(c[o].full()) for c in calls]) for o in range(f.n_out())]


@pytest.mark.parametrize("name", ["forward_dynamics", "mass_matrix", "pose_tool0",
                                  "forward_dynamics_derivatives", "kinetic_energy"])
@pytest.mark.parametrize("threads", [1, 2, 7])
def test_equals_single_calls(lib, name, threads):
    f = lib[name]
    rng = np.random.default_rng(3)
    inputs = samples(f, 5, rng)
    got = lib.evaluate_batch(name, *inputs, threads=threads)
    want = one_by_one(f, inputs)
    assert len(got) == f.n_out()
    for o, (g, w) in enumerate(zip(got, want)):
        rows, cols = f.size_out(o)
        assert g.shape == ((5, rows) if cols == 1 else (5, rows, cols))
        np.testing.assert_array_equal(g.reshape(w.shape), w)  # the same code: bit for bit


def test_many_samples_on_two_threads_equal_one_thread(lib):
    rng = np.random.default_rng(4)
    inputs = samples(lib["forward_dynamics"], 2001, rng)
    one = lib.evaluate_batch("forward_dynamics", *inputs)
    two = lib.evaluate_batch("forward_dynamics", *inputs, threads=2)
    np.testing.assert_array_equal(one[0], two[0])
    # a sample of them against single calls
    f = lib["forward_dynamics"]
    for k in (0, 1000, 2000):
        np.testing.assert_array_equal(one[0][k], np.array(f(*[x[k] for x in inputs])).ravel())


def test_shapes_and_empty_batches(lib):
    f = lib["forward_dynamics"]
    inputs = samples(f, 3, np.random.default_rng(5))
    column = lib.evaluate_batch("forward_dynamics", *[x[:, :, None] for x in inputs])
    np.testing.assert_array_equal(column[0], lib.evaluate_batch("forward_dynamics", *inputs)[0])
    empty = lib.evaluate_batch("forward_dynamics", *[x[:0] for x in inputs], threads=2)
    assert empty[0].shape == (0, f.size1_out(0))


def test_errors(lib, tmp_path):
    f = lib["forward_dynamics"]
    q, v, tau = samples(f, 4, np.random.default_rng(6))
    with pytest.raises(ValueError, match="no function"):
        lib.evaluate_batch("no_such_function", q)
    with pytest.raises(ValueError, match="takes 3 inputs"):
        lib.evaluate_batch("forward_dynamics", q, v)
    with pytest.raises(ValueError, match=r"input v of forward_dynamics: an array \(N, 12\)"):
        lib.evaluate_batch("forward_dynamics", q, v[:, :5], tau)
    with pytest.raises(ValueError, match="same number of samples"):
        lib.evaluate_batch("forward_dynamics", q, v[:3], tau)
    with pytest.raises(ValueError, match="threads"):
        lib.evaluate_batch("forward_dynamics", q, v, tau, threads=0)
    robot = casadyn.Robot(UR5)
    plain = robot.generate(tmp_path, functions=["gravity"], compile=False,
                           derivative_symbols=False)
    with pytest.raises(ValueError, match="compile=True"):
        plain.evaluate_batch("gravity", np.zeros((2, 6)))


def test_out_writes_in_place_in_either_layout(lib):
    name = "forward_dynamics_derivatives"  # (N, 12, 13) and (N, 12, 12) matrices
    f = lib[name]
    inputs = samples(f, 6, np.random.default_rng(7))
    want = lib.evaluate_batch(name, *inputs)
    # a previous call's outputs (dense matrices column-major per sample), then C-ordered ones
    reused = lib.evaluate_batch(name, *samples(f, 6, np.random.default_rng(8)))
    c_order = [np.full(w.shape, np.nan) for w in want]
    for out in (reused, c_order):
        got = lib.evaluate_batch(name, *inputs, out=out, threads=2)
        assert all(g is o for g, o in zip(got, out))
        for g, w in zip(got, want):
            np.testing.assert_array_equal(g, w)
    # vectors and a sparse matrix (the pose: structural zeros written as 0 over the NaNs)
    for name in ("forward_dynamics", "pose_tool0", "kinetic_energy"):
        inputs = samples(lib[name], 4, np.random.default_rng(9))
        want = lib.evaluate_batch(name, *inputs)
        out = [np.full(w.shape, np.nan) for w in want]
        lib.evaluate_batch(name, *inputs, out=out)
        for o, w in zip(out, want):
            np.testing.assert_array_equal(o, w)


def test_out_errors(lib):
    q, v, tau = samples(lib["forward_dynamics"], 4, np.random.default_rng(10))
    with pytest.raises(ValueError, match="1 outputs, out holds 2"):
        lib.evaluate_batch("forward_dynamics", q, v, tau, out=[np.empty((4, 12))] * 2)
    with pytest.raises(ValueError, match=r"out\[0\] \(a of forward_dynamics\)"):
        lib.evaluate_batch("forward_dynamics", q, v, tau, out=[np.empty((3, 12))])
    with pytest.raises(ValueError, match="float64"):
        lib.evaluate_batch("forward_dynamics", q, v, tau, out=[np.empty((4, 12), np.float32)])
    readonly = np.empty((4, 12))
    readonly.flags.writeable = False
    with pytest.raises(ValueError, match="writable"):
        lib.evaluate_batch("forward_dynamics", q, v, tau, out=[readonly])
    with pytest.raises(ValueError, match="C-ordered or column-major"):
        lib.evaluate_batch("forward_dynamics", q, v, tau, out=[np.empty((12, 4)).T])
    f = lib["mass_matrix"]
    (q,) = samples(f, 4, np.random.default_rng(11))
    with pytest.raises(ValueError, match="C-ordered or column-major"):  # samples not in a row
        lib.evaluate_batch("mass_matrix", q, out=[np.empty((12, 12, 4)).transpose(2, 0, 1)])

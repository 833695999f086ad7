"""robot.evaluate and its convenience methods with threads=: a batch split over worker threads,
each with its own Data workspace (python/src/robot.cpp), gives the values of threads=1 bit for
bit and of single calls; errors (threads < 1, the first failing sample named whatever the
threads)."""
import numpy as np
import pytest

import casadyn
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
UR5 = ROOT / "models/paper/ur5_mod.urdf"
N = 37  # not a multiple of the thread counts below: uneven ranges


@pytest.fixture(scope="module")
def robot():
    return casadyn.Robot(UR5, floating_base=True)  # q: 13 entries, a quaternion among them


def batch(robot, name, n, seed):
    rng = np.random.default_rng(seed)
    inputs = []
    for s in robot.describe(name)["inputs"]:
        shape = (n, s["rows"]) if s["shape"] != "matrix" else (n, s["rows"], s["cols"])
        x = rng.uniform(-1.0, 1.0, shape)
        if s["name"] == "q":
            x[:, 3:7] /= np.linalg.norm(x[:, 3:7], axis=1, keepdims=True)  # unit quaternions
        inputs.append(x)
    return inputs


def as_tuple(y):
    return y if isinstance(y, tuple) else (y,)


# analytical functions (threads) and two on CasADi's virtual machine (one thread, same values)
@pytest.mark.parametrize("name", ["inverse_dynamics", "forward_dynamics", "mass_matrix",
                                  "kinetic_energy", "pose:tool0", "inverse_dynamics_fext",
                                  "forward_dynamics_derivatives", "mass_matrix_derivatives",
                                  "jacobian:tool0:derivatives"])
@pytest.mark.parametrize("threads", [2, 3, 8, 64])
def test_threads_equal_one_thread_and_single_calls(robot, name, threads):
    inputs = batch(robot, name, N, seed=11)
    one = as_tuple(robot.evaluate(name, *inputs))
    many = as_tuple(robot.evaluate(name, *inputs, threads=threads))
    assert len(one) == len(many)
    for y1, yt in zip(one, many):
        assert y1.shape == yt.shape and y1.shape[0] == N
        np.testing.assert_array_equal(y1, yt)
    for k in (0, N // 2, N - 1):
        single = as_tuple(robot.evaluate(name, *[x[k] for x in inputs]))
        for y, s in zip(many, single):
            np.testing.assert_array_equal(y[k], s)


def test_both_paths_are_covered(robot):
    assert robot.describe("forward_dynamics_derivatives")["analytical"]
    assert not robot.describe("mass_matrix_derivatives")["analytical"]  # CasADi's VM


def test_convenience_methods_take_threads(robot):
    q, v, a = batch(robot, "inverse_dynamics", 1001, seed=12)
    tau = robot.inverse_dynamics(q, v, a, threads=2)
    np.testing.assert_array_equal(tau, robot.inverse_dynamics(q, v, a))
    np.testing.assert_array_equal(robot.forward_dynamics(q, v, tau, threads=2),
                                  robot.forward_dynamics(q, v, tau))
    np.testing.assert_array_equal(robot.mass_matrix(q, threads=3), robot.mass_matrix(q))
    np.testing.assert_array_equal(robot.jacobian("tool0", q, threads=2), robot.jacobian("tool0", q))
    np.testing.assert_array_equal(robot.kinetic_energy(q, v, threads=2),
                                  robot.kinetic_energy(q, v))
    # one sample with many threads: one thread's worth of work, the single-sample shapes
    assert robot.inverse_dynamics(q[0], v[0], a[0], threads=4).shape == (robot.nv,)
    assert isinstance(robot.kinetic_energy(q[0], v[0], threads=4), float)
    # an empty batch
    assert robot.inverse_dynamics(q[:0], v[:0], a[:0], threads=2).shape == (0, robot.nv)


def test_bad_threads(robot):
    q, v, a = batch(robot, "inverse_dynamics", 3, seed=13)
    for bad in (0, -1):
        with pytest.raises(ValueError, match="threads must be 1 or more"):
            robot.evaluate("inverse_dynamics", q, v, a, threads=bad)
        with pytest.raises(ValueError, match="threads must be 1 or more"):
            robot.inverse_dynamics(q, v, a, threads=bad)
    for bad in (1.5, True, "2"):
        with pytest.raises(TypeError):
            robot.inverse_dynamics(q, v, a, threads=bad)


def test_the_first_failing_sample_is_named_whatever_the_threads(robot):
    q, v, tau = batch(robot, "forward_dynamics", 30, seed=14)
    q[20, 8] = q[5, 8] = np.nan  # ranges of 8 on 4 threads: samples 5 and 20 in two of them
    messages = set()
    for threads in (1, 4):
        with pytest.raises(casadyn.NumericError, match="sample 5:") as e:
            robot.forward_dynamics(q, v, tau, threads=threads)
        messages.add(str(e.value))
    assert len(messages) == 1

"""Resource limits of `casadyn generate` (issue 5, item 4; docs/generate.md "Resource limits"):
a request whose C code would be too big to compile is refused with exit 1 and a message naming
--max-instructions, before anything is built where the model's size alone says so.

Run with the project's Python: .venv/bin/python -m pytest tests/hostile
The binary is $CASADYN_BIN (tests/conftest.py's `casadyn` fixture; default build/casadyn).
"""
import time

import pytest

from urdf_chains import write_chain


@pytest.fixture(scope="module")
def run(casadyn):
    def run(*args, timeout=60):
        return casadyn(*args, stdin=None, timeout=timeout, text=False)
    return run




def assert_refused(r, out):
    stderr = r.stderr.decode(errors="replace")
    assert r.returncode == 1, f"exit {r.returncode}: {stderr[-2000:]}"
    assert "--max-instructions" in stderr and "instructions (limit" in stderr, stderr[-2000:]
    assert not out.exists() or not any(out.iterdir()), "a refused run wrote files"
    return stderr


def test_long_chain_with_derivatives_is_refused_fast(tmp_path, run):
    urdf = write_chain(tmp_path / "chain.urdf", 2000)
    out = tmp_path / "out"
    t = time.monotonic()
    r = run("generate", "--no-derivative-symbols", urdf, "--derivatives", "--out", out, timeout=20)
    assert time.monotonic() - t < 10
    stderr = assert_refused(r, out)
    assert "limit 5000000" in stderr  # the documented default


def test_ur5_over_an_explicit_limit(tmp_path, run, ur5):
    out = tmp_path / "out"
    stderr = assert_refused(run("generate", "--no-derivative-symbols", ur5, "--out", out, "--no-compile",
                                "--max-instructions", "1000"), out)
    assert "about " in stderr  # refused by the estimate, before building


def test_real_count_over_the_limit(tmp_path, run, models):
    panda = models.robot_data / "panda_description/urdf/panda.urdf"
    if not panda.exists():
        pytest.skip(f"{panda}: example-robot-data not installed")
    # Panda's inverse_dynamics: estimated 1260, really 1318 instructions: the estimate lets it
    # through, the count after building refuses it.
    out = tmp_path / "out"
    stderr = assert_refused(run("generate", "--no-derivative-symbols", panda, "--functions", "inverse_dynamics", "--out", out,
                                "--no-compile", "--max-instructions", "1300"), out)
    assert "at least" in stderr and "after building inverse_dynamics" in stderr


def test_no_limit_and_limit_in_cache_key(tmp_path, run, ur5):
    out = tmp_path / "out"
    args = ["generate", "--no-derivative-symbols", ur5, "--functions", "gravity", "--out", out, "--no-compile"]
    r = run(*args, "--max-instructions", "0")
    assert r.returncode == 0, r.stderr.decode()[-2000:]
    r = run(*args, "--max-instructions", "0")
    assert b"up to date" in r.stderr
    r = run(*args)  # another limit: another cache key
    assert r.returncode == 0 and b"up to date" not in r.stderr, r.stderr.decode()[-2000:]


def test_negative_limit_is_bad_usage(tmp_path, run, ur5):
    r = run("generate", "--no-derivative-symbols", ur5, "--out", tmp_path / "out", "--max-instructions", "-1")
    assert r.returncode == 2 and b"--max-instructions" in r.stderr

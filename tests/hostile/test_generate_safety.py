"""`casadyn generate` outputs are safe (issue 5, item 5): a generate killed at any point never
leaves a library that the cache later trusts, and the generated functions are re-entrant.

Run with the project's Python: .venv/bin/python -m pytest tests/hostile
The binary is $CASADYN_BIN (tests/conftest.py's `casadyn` fixture; default build/casadyn).
"""
import pathlib
import shutil
import signal
import subprocess
import time

import casadi
import numpy as np
import pytest

ARGS = ["--functions", "inverse_dynamics,mass_matrix"]
TEXT_FILES = ["manifest.json", "ur5.c", "ur5.h", "inverse_dynamics.casadi", "mass_matrix.casadi"]


@pytest.fixture(scope="module")
def generate_command(casadyn_bin, ur5):
    """generate_command(out, *extra): the command line of a generate of the UR5 (ARGS)."""
    def command(out, *extra):
        return [str(casadyn_bin), "generate", "--no-derivative-symbols", ur5, "--out", str(out), *ARGS, *extra]
    return command


@pytest.fixture(scope="module")
def generate(generate_command):
    def run(out, *extra, timeout=300):
        return subprocess.run(generate_command(out, *extra), capture_output=True, text=True,
                              timeout=timeout)
    return run


@pytest.fixture(scope="module")
def reference(tmp_path_factory, generate):
    """A generate run to completion, and how long it took."""
    out = tmp_path_factory.mktemp("reference") / "ur5"
    start = time.monotonic()
    r = generate(out)
    assert r.returncode == 0, r.stderr
    return out, time.monotonic() - start


def library_result(out):
    """inverse_dynamics and mass_matrix from lib<robot>.so at a fixed point."""
    x = [0.1, -0.4, 0.7, 0.2, -0.3, 0.5]
    f = casadi.external("inverse_dynamics", str(out / "libur5.so"))
    m = casadi.external("mass_matrix", str(out / "libur5.so"))
    return np.concatenate([np.array(f(x, x, x)).ravel(), np.array(m(x)).ravel()])


@pytest.mark.parametrize("fraction", [0.05, 0.2, 0.4, 0.6, 0.8, 0.95])
def test_killed_generate_is_never_trusted(reference, tmp_path, fraction, generate,
                                          generate_command):
    ref_out, duration = reference
    out = tmp_path / "ur5"
    # The folder holds a complete output of other options first, and a file of the user's.
    assert generate(out, "--prefix", "old_").returncode == 0
    (out / "notes.txt").write_text("mine")
    p = subprocess.Popen(generate_command(out),
                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    time.sleep(fraction * duration)
    p.send_signal(signal.SIGKILL)
    p.wait(timeout=60)
    # Whatever state the kill left, a rerun ends with the reference output: the cache never
    # vouches for a half-written folder.
    r = generate(out)
    assert r.returncode == 0, r.stderr
    for name in TEXT_FILES:
        assert (out / name).read_bytes() == (ref_out / name).read_bytes(), name
    assert np.array_equal(library_result(out), library_result(ref_out))
    assert (out / "notes.txt").read_text() == "mine"
    # and a second rerun trusts the cache
    r = generate(out)
    assert r.returncode == 0 and "up to date" in r.stderr, r.stderr


def test_killed_generate_into_fresh_folder_leaves_nothing_trusted(reference, tmp_path, generate,
                                                                 generate_command):
    ref_out, duration = reference
    for i, fraction in enumerate([0.3, 0.7]):
        out = tmp_path / f"ur5_{i}"
        p = subprocess.Popen(generate_command(out),
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(fraction * duration)
        p.send_signal(signal.SIGKILL)
        p.wait(timeout=60)
        r = generate(out)
        assert r.returncode == 0, r.stderr
        if "up to date" in r.stderr:  # the kill came after the cache key was written
            for name in TEXT_FILES:
                assert (out / name).read_bytes() == (ref_out / name).read_bytes(), name
        assert np.array_equal(library_result(out), library_result(ref_out))


def test_generated_function_is_reentrant(reference, tmp_path):
    ref_out, _ = reference
    cc = shutil.which("cc")
    if cc is None:
        pytest.skip("no C compiler")
    prog = tmp_path / "reentrant"
    build = subprocess.run(
        [cc, "-O1", "-pthread", '-DROBOT_HEADER="ur5.h"', "-I", str(ref_out),
         str(pathlib.Path(__file__).with_name("reentrant_main.c")), "-L", str(ref_out), "-lur5",
         "-lm", f"-Wl,-rpath,{ref_out}", "-o", str(prog)], capture_output=True, text=True)
    assert build.returncode == 0, build.stderr
    r = subprocess.run([str(prog), "8", "2000"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0 and r.stdout.strip() == "ok", r.stderr

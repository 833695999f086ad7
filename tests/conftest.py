"""Shared fixtures of the Python tests (tests/cli, tests/codegen, tests/hostile, tests/peers).

pytest loads this file for any of those folders: tests/pytest.ini makes tests/ the rootdir, and
so the conftest cut-off, whatever folder ctest hands pytest. As the rootdir conftest it has pytest
(default import mode, prepend) put tests/ on sys.path, so the tests import their oracle as the
package `oracles` (`from oracles import crosscheck`: paths, the sampler, casadyn's command line
from Python, the peers), which tests/oracles/validate.py shares.

Environment (ctest sets all three; the defaults suit a checkout built into build/):
  CASADYN_BIN          the casadyn binary (default build/casadyn)
  CASADYN_BUILD_DIR    the build folder, for the generated chains (default build/)
  CASADYN_ROBOT_DATA   example-robot-data's robots/ (default: from the installed wheel)
"""
from __future__ import annotations

import subprocess
from pathlib import Path
from types import SimpleNamespace

import pytest

from oracles import crosscheck

ROOT = Path(__file__).resolve().parents[1]

# The seed of the `sampler` fixture when a test gives none.
SEED = 7

# The model files of the tests; the cross-checks' robots are crosscheck.ROBOTS.
MODELS = SimpleNamespace(
    ur5=ROOT / "models/paper/ur5_mod.urdf",             # 6 revolute joints, nq = nv = 6
    single_link=ROOT / "tests/models/single_link.urdf",  # one revolute joint: nq = nv = 1
    corpus=ROOT / "tests/urdf/corpus",                   # bad/ and warn/ URDFs
    robot_data=crosscheck.ROBOT_DATA,                    # example-robot-data's robots/
)


class Casadyn:
    """The built command line: casadyn(*args, stdin=..., timeout=...) runs it and returns the
    CompletedProcess; text in and out unless stdin is bytes (or text=False)."""

    def __init__(self, path: Path):
        self.path = Path(path)

    def __str__(self) -> str:
        return str(self.path)

    def __call__(self, *args, stdin="", timeout: float = 60, text: bool | None = None):
        if text is None:
            text = not isinstance(stdin, bytes)
        return subprocess.run([str(self.path), *map(str, args)], input=stdin,
                              capture_output=True, text=text, timeout=timeout)

    def ok(self, *args, **kwargs) -> str:
        """stdout of a run that must succeed."""
        r = self(*args, **kwargs)
        err = r.stderr if isinstance(r.stderr, str) else r.stderr.decode(errors="replace")
        command = " ".join(map(str, args))
        assert r.returncode == 0, f"casadyn {command}: exit {r.returncode}: {err[-2000:]}"
        return r.stdout


@pytest.fixture(scope="session")
def casadyn_bin() -> Path:
    """The casadyn binary under test ($CASADYN_BIN)."""
    return crosscheck.CLI


@pytest.fixture(scope="session")
def casadyn(casadyn_bin) -> Casadyn:
    return Casadyn(casadyn_bin)


@pytest.fixture(scope="session")
def models() -> SimpleNamespace:
    """The model files of the tests (MODELS)."""
    return MODELS


@pytest.fixture(scope="session")
def ur5(models) -> str:
    """The paper's UR5 (models/paper/ur5_mod.urdf), the command-line tests' workhorse."""
    return str(models.ur5)


@pytest.fixture
def sampler():
    """sampler(model_info, seed=SEED): crosscheck.Sampler, the shared seeded sampler. Each test
    that asks for it starts from its own fixed seed, whatever ran before."""
    def make(model_info: dict, seed: int = SEED) -> crosscheck.Sampler:
        return crosscheck.Sampler(model_info, seed)
    return make

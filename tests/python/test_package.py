"""The package as installed: the extension's shared-library dependencies, the casadi version
check, and a wheel (`pip wheel . --no-build-isolation`, incremental in the build folder that
setup.sh's install used) installed into a fresh venv that gets only casadi and numpy, running
DESIGN.md's three lines on an example-robot-data robot."""
from __future__ import annotations

import os
import re
import subprocess
import sys
import sysconfig
import zipfile
from pathlib import Path

import casadi

import casadyn
from oracles import crosscheck as peers

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("CASADYN_BUILD_DIR", ROOT / "build"))
# The C and C++ runtime: what every Linux has (the manylinux policy's libraries).
RUNTIME = re.compile(r"^(linux-vdso|ld-linux[-\w]*|libc|libm|libstdc\+\+|libgcc_s|libpthread|"
                     r"libdl|librt)\.so")


def ldd(path: Path) -> list[tuple[str, str]]:
    out = subprocess.run(["ldd", str(path)], capture_output=True, text=True, check=True).stdout
    deps = []
    for line in out.splitlines():
        parts = line.strip().split(" => ")
        name = parts[0].split()[0]
        target = parts[1].split(" (")[0].strip() if len(parts) > 1 else name
        deps.append((name, target))
    return deps


def check_dependencies(extension: Path, site_packages: Path) -> None:
    deps = ldd(extension)
    assert any(n.startswith("libcasadi.so") for n, _ in deps), deps
    for name, target in deps:
        assert target != "not found", f"{name} not found ({deps})"
        if RUNTIME.match(Path(name).name):
            continue
        # anything else (libcasadi) must resolve into site-packages (the casadi wheel)
        assert Path(target).resolve().is_relative_to(site_packages.resolve()), (name, target)


def test_extension_resolves_only_into_site_packages_and_the_runtime():
    extension = Path(casadyn._casadyn.__file__)
    check_dependencies(extension, Path(sysconfig.get_paths()["purelib"]))
    needed = subprocess.run(["readelf", "-d", str(extension)], capture_output=True, text=True,
                            check=True).stdout
    assert "$ORIGIN/../casadi" in needed
    assert "tinyxml2" not in needed  # linked statically


def test_casadi_version_mismatch_names_both_versions(tmp_path):
    fake = tmp_path / "casadi"
    fake.mkdir()
    (fake / "__init__.py").write_text('__version__ = "3.0.1"\n')
    r = subprocess.run([sys.executable, "-c", "import casadyn"], capture_output=True, text=True,
                       env={**os.environ, "PYTHONPATH": str(tmp_path)})
    assert r.returncode != 0
    assert "ImportError" in r.stderr and "3.0.1" in r.stderr
    assert f"built against CasADi {casadyn.casadi_version}" in r.stderr
    assert casadyn.casadi_version == casadi.__version__


THREE_LINES = """
import sys, numpy as np, casadyn
robot = casadyn.Robot(sys.argv[1])
print(robot.nq, robot.nv, len(robot.joints), len(robot.frames))
fd = robot.function("forward_dynamics")
lib = robot.generate(sys.argv[2], derivative_symbols=False, functions=["forward_dynamics"], derivatives=True, cflags="-O1")
q = np.linspace(-1, 1, robot.nq); v = np.zeros(robot.nv); a = np.ones(robot.nv)
tau = robot.inverse_dynamics(q, v, a)
assert np.allclose(np.asarray(fd(q, v, tau)).ravel(), a, atol=1e-9)
assert np.allclose(np.asarray(lib["forward_dynamics"](q, v, tau)).ravel(), a, atol=1e-9)
print(casadyn.__file__)
"""


def test_wheel_installs_into_a_fresh_venv(tmp_path):
    wheels = tmp_path / "wheels"
    env = {**os.environ, "CMAKE_BUILD_PARALLEL_LEVEL": str(os.cpu_count() or 1)}
    subprocess.run([sys.executable, "-m", "pip", "wheel", "--disable-pip-version-check", "-q",
                    "--no-build-isolation", "--no-deps", "-C", f"build-dir={BUILD / 'python'}",
                    "-w", str(wheels), str(ROOT)], check=True, env=env, timeout=900)
    [wheel] = wheels.glob("casadyn-*.whl")
    names = zipfile.ZipFile(wheel).namelist()
    assert not [n for n in names if "libcasadi" in n or "tinyxml2" in n], names
    assert "casadyn/py.typed" in names and "casadyn/__init__.pyi" in names
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    python = venv / "bin" / "python"
    # this venv's pip installs into the fresh one: casadi, numpy and the wheel, nothing else
    subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "-q",
                    "--disable-pip-version-check", f"casadi=={casadi.__version__}", "numpy",
                    str(wheel)], check=True, timeout=600)
    listed = subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "list",
                             "--format=freeze"], capture_output=True, text=True,
                            check=True).stdout
    assert sorted(line.split("==")[0].lower() for line in listed.split()) == [
        "casadi", "casadyn", "numpy"]
    robot = peers.robot_by_name("panda").path
    r = subprocess.run([str(python), "-c", THREE_LINES, str(robot), str(tmp_path / "out")],
                       capture_output=True, text=True, cwd=tmp_path, timeout=300)
    assert r.returncode == 0, r.stderr
    assert r.stdout.split()[:2] == ["9", "9"] and str(venv) in r.stdout
    site = subprocess.run([str(python), "-c", "import sysconfig; print(sysconfig.get_paths()"
                           "['purelib'])"], capture_output=True, text=True,
                          check=True).stdout.strip()
    check_dependencies(next(Path(site, "casadyn").glob("_casadyn*.so")), Path(site))

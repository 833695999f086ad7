"""docs/python_api.md is what tools/python_api_doc.py writes from the installed package's
docstrings (rerun the script after changing a docstring)."""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_api_reference_is_up_to_date():
    r = subprocess.run([sys.executable, str(ROOT / "tools/python_api_doc.py"), "--check"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr


def test_every_public_method_has_a_docstring():
    import casadyn
    for name, value in vars(casadyn.Robot).items():
        if not name.startswith("_"):
            target = value.fget if isinstance(value, property) else value
            assert getattr(target, "__doc__", None), name

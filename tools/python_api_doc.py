#!/usr/bin/env python3
"""Writes docs/python_api.md, the Python package's API reference, from the docstrings of the
installed `casadyn` and `casadyn.dask` (inspect: signatures and docstrings, in source order).
Rerun after changing a docstring and commit the output; tests/python/test_api_doc.py checks it
is up to date.

    .venv/bin/python tools/python_api_doc.py [--check] [--out docs/python_api.md]
"""
from __future__ import annotations

import argparse
import inspect
import sys
from pathlib import Path

import casadyn
import casadyn.dask
from casadyn._robot import GeneratedFunctions

ROOT = Path(__file__).resolve().parents[1]
EXCEPTIONS = ["Error", "URDFError", "ModelError", "NumericError", "CodegenError",
              "InstructionLimitError"]


def doc(obj) -> str:
    return inspect.cleandoc(obj.__doc__ or "").strip()


def members(cls) -> list:
    """Public methods and properties in source order (the class's __dict__ order)."""
    out = []
    for name, value in vars(cls).items():
        if name.startswith("_") and name != "__init__":
            continue
        if isinstance(value, (property, classmethod, staticmethod)) or inspect.isfunction(value):
            out.append((name, value))
    return out


def signature(name: str, value, owner: str = "Robot") -> str:
    if isinstance(value, property):
        return f"{owner}.{name}"
    fn = value.__func__ if isinstance(value, (classmethod, staticmethod)) else value
    sig = str(inspect.signature(fn)).replace("(self, ", "(").replace("(self)", "()")
    sig = sig.replace("(cls, ", "(").replace("'", "")  # annotations are strings (PEP 563)
    return f"{owner}{sig}" if name == "__init__" else f"{owner}.{name}{sig}"


def render() -> str:
    lines = ["# casadyn Python API", "",
             "Generated from the docstrings by `tools/python_api_doc.py`; do not edit by hand.",
             f"casadyn {casadyn.__version__}, built against CasADi {casadyn.casadi_version}.",
             "", "## Module `casadyn`", "", "```text", doc(casadyn), "```", "",
             "## Exceptions", ""]
    for name in EXCEPTIONS:
        exc = getattr(casadyn, name)
        bases = ", ".join(b.__name__ for b in exc.__bases__)
        lines += [f"- `casadyn.{name}({bases})`: {doc(exc)}"]
    lines += ["", "## `casadyn.Robot`", "", doc(casadyn.Robot), ""]
    for name, value in members(casadyn.Robot):
        target = value.fget if isinstance(value, property) else value
        lines += [f"### `{signature(name, value)}`", "", doc(target) or "(no docstring)", ""]
    lines += ["## `casadyn.FunctionOptions` (the keywords `**options`)", "",
              doc(casadyn.FunctionOptions), ""]
    lines += ["## `casadyn.GeneratedFunctions` (what `Robot.generate` returns)", "",
              doc(GeneratedFunctions), ""]
    for name, value in members(GeneratedFunctions):
        target = value.__func__ if isinstance(value, classmethod) else value
        lines += [f"### `{signature(name, value, 'GeneratedFunctions')}`", "",
                  doc(target) or "(no docstring)", ""]
    lines += ["## Module `casadyn.dask`", "", "```text", doc(casadyn.dask), "```", ""]
    for name in casadyn.dask.__all__:
        value = getattr(casadyn.dask, name)
        lines += [f"### `{signature(name, value, 'casadyn.dask')}`", "",
                  doc(value) or "(no docstring)", ""]
    return "\n".join(lines)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--out", default=str(ROOT / "docs/python_api.md"))
    p.add_argument("--check", action="store_true", help="exit 1 where --out differs")
    args = p.parse_args()
    text = render()
    out = Path(args.out)
    if args.check:
        if not out.exists() or out.read_text() != text:
            print(f"{out} is out of date: run tools/python_api_doc.py", file=sys.stderr)
            return 1
        return 0
    out.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())

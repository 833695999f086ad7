"""casadyn: the rigid-body dynamics of a URDF or MJCF robot as CasADi functions and generated C
code.

    import casadyn
    robot = casadyn.Robot("ur5.urdf")                  # or MJCF ("ant.xml"); Robot.from_string(xml)
    robot.nq, robot.nv, robot.joints, robot.frames     # the model (manifest.json's fields)
    fd = robot.function("forward_dynamics")            # a casadi.Function (SX): a = fd(q, v, tau)
    lib = robot.generate("out/ur5", derivatives=True)  # generated C, compiled: casadi.external
    tau = robot.inverse_dynamics(q, v, a)              # numeric, on numpy arrays (or (N, n) batches)

Batches: robot.evaluate, its convenience methods and GeneratedFunctions.evaluate_batch take
`threads=` (C++ threads, the GIL released); the module `casadyn.dask` (imported apart: it needs
dask[distributed]) maps compiled functions over Dask arrays, Zarr and Parquet files and solves
many OCPs at once, on every core or on a cluster.

Function names are those of the catalogue (docs/catalogue.md and "Names"):
`inverse_dynamics`, `forward_dynamics`, `mass_matrix`, ..., `pose_<frame>`, `jacobian_<frame>`,
`jacobian_local_<frame>`, each optionally with `_derivatives` (q in the tangent space) or
`_derivatives_raw`, and the spelling `KIND:FRAME[:derivatives]` with the raw link name.

Exceptions: `URDFError` (the URDF cannot be read or built: 'FILE:LINE: error: ...'),
`ModelError` (forward dynamics of a structurally singular model), `NumericError` (a sample that
makes the numeric dynamics singular), `CodegenError` and its `InstructionLimitError`
(generate), all subclasses of `casadyn.Error`; `ValueError` for an unknown or ambiguous function
name, a bad option, and arrays of the wrong shape; `FileNotFoundError` never: a missing URDF is
a `URDFError`.
"""
from __future__ import annotations

import casadi as _casadi

from . import _build_info

if _casadi.__version__ != _build_info.casadi_version:
    raise ImportError(
        f"casadyn {_build_info.casadyn_version} was built against CasADi "
        f"{_build_info.casadi_version}, but this environment has CasADi {_casadi.__version__} "
        f"(from {_casadi.__file__}); install casadi=={_build_info.casadi_version} or rebuild "
        "casadyn against this CasADi")

from ._casadyn import (  # noqa: E402  (after the version check, on purpose)
    CodegenError,
    Error,
    InstructionLimitError,
    ModelError,
    NumericError,
    URDFError,
)
from ._robot import FunctionOptions, GeneratedFunctions, Robot  # noqa: E402

__version__ = _build_info.casadyn_version
casadi_version = _build_info.casadi_version

__all__ = ["Robot", "FunctionOptions", "GeneratedFunctions", "Error", "URDFError", "ModelError",
           "NumericError", "CodegenError", "InstructionLimitError", "__version__",
           "casadi_version"]

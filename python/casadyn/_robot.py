"""casadyn.Robot: one robot model and its catalogue of functions (docs/python.md)."""
from __future__ import annotations

import json
import operator
import os
from pathlib import Path
from typing import Any, Mapping, Optional, Sequence, TypedDict, Union

import casadi
import numpy as np

from . import _casadyn

PathLike = Union[str, "os.PathLike[str]"]



def _options(floating_base: bool, gravity: Optional[Sequence[float]], mimic: bool = False,
             lock: Optional[Mapping[str, float]] = None) -> Any:
    options = _casadyn.RobotOptions()
    options.mimic = bool(mimic)
    options.floating_base = bool(floating_base)
    if gravity is not None:  # None: the model's (MJCF's <option gravity>, or 0 0 -9.81)
        g = tuple(float(x) for x in gravity)
        if len(g) != 3:
            raise ValueError(f"gravity must have 3 entries [gx, gy, gz], got {len(g)}")
        options.gravity = g
    if lock is not None:
        if not isinstance(lock, Mapping):
            raise TypeError(f"lock must be a dict {{joint: value}}, not {type(lock).__name__}")
        for joint, value in lock.items():
            if not isinstance(joint, str):
                raise TypeError(f"lock: joint names are str, not {type(joint).__name__}")
            if isinstance(value, bool) or not isinstance(value, (int, float, np.floating,
                                                                 np.integer)):
                raise TypeError(f"lock: the value of joint {joint!r} is not a number")
        options.lock_joints = list(lock.keys())
        options.lock_values = [float(v) for v in lock.values()]
    return options


def _contact_spec(c: Any) -> str:
    """'LINK:3d' / 'LINK:6d' as given, or (link, dim) with dim 3, 6, '3d' or '6d'."""
    if isinstance(c, str):
        return c
    if isinstance(c, (tuple, list)) and len(c) == 2 and isinstance(c[0], str):
        dim = c[1]
        if isinstance(dim, (int, np.integer)) and not isinstance(dim, bool):
            dim = f"{int(dim)}d"
        if isinstance(dim, str):
            return f"{c[0]}:{dim}"
    raise ValueError(f"a contact is 'LINK:3d', 'LINK:6d' or (link, 3|6), not {c!r}")


def _names(value: Any, what: str) -> list:
    """None -> [], a str -> its comma-separated items (as the CLI's lists), else a list."""
    if value is None:
        return []
    if isinstance(value, str):
        return [x for x in value.split(",")]
    if not isinstance(value, (list, tuple)):
        raise ValueError(f"{what} is a list (or a comma-separated str), not "
                         f"{type(value).__name__}")
    return list(value)


class FunctionOptions(TypedDict, total=False):
    """The function options: the keywords of Robot.describe, function, evaluate and generate,
    the CLI's flags of the same names (`--payload` for payloads), parsed and checked by the
    same library code (casadyn::CallOptions).

    - `fext_frames` [link, ...] (or one comma-separated str): the links of the wrenches
      f_frames of *_fext_frames.
    - `contacts` ['LINK:3d', 'LINK:6d', ...] (or (link, 3|6) pairs, or one comma-separated
      str): the contacts of forward_dynamics_contact and impulse_dynamics.
    - `payloads` [link, ...] (or one comma-separated str): a 10-block each after the bodies'
      in pi, a rigid body at the link in its axes about its origin (zero in the model's
      values), also in the regressors' columns and the base parameters.
    - `friction_parameters`: per 1-dof joint viscous fv, Coulomb fc (fc tanh(v / 0.01)) and
      armature Ia, three blocks [fv; fc; Ia] after the payloads in pi (URDF values: <dynamics
      damping friction>, Ia 0), in inverse and forward dynamics, the mass matrix, the kinetic
      energy and the regressors.
    - `symbolic_parameters`: pi (10 nb, Pinocchio's dynamicParameters layout, then the
      payloads' and friction parameters) as the last input of every function that depends on
      inertia (derivatives then also have d<out>_dpi).
    - `symbolic_gravity`: the gravity vector as the input gravity_vector (3, after pi) of
      every function gravity enters (inverse and forward dynamics, gravity, potential_energy,
      regressor, potential_energy_regressor, base_regressor).

    Unknown links, bad or rank-deficient contact sets, and a function without the options it
    needs raise ValueError; an unknown keyword TypeError.
    """
    fext_frames: Union[str, Sequence[str], None]
    contacts: Union[str, Sequence[Union[str, tuple]], None]
    payloads: Union[str, Sequence[str], None]
    friction_parameters: bool
    symbolic_parameters: bool
    symbolic_gravity: bool


# The function options as the library lists them (casadyn::call_option_table): (name, "list"
# or "flag"), in its order.
_OPTION_KINDS = tuple(_casadyn.call_options())


def _call_options(options: Mapping[str, Any]) -> tuple:
    """The function options (keywords; the Robot class's text), normalised into a hashable key
    in the library's order: lists as tuples of str (a str: its comma-separated items), flags
    as bools. Parsed and checked by the library (CallOptions::resolve), as the CLI's. Raises
    TypeError for an unknown keyword, ValueError for a list holding other than names."""
    unknown = [k for k in options if k not in dict(_OPTION_KINDS)]
    if unknown:
        raise TypeError(f"unexpected keyword argument {unknown[0]!r} (the function options: "
                        f"{', '.join(name for name, _ in _OPTION_KINDS)})")
    key = []
    for name, kind in _OPTION_KINDS:
        value = options.get(name)
        if kind == "flag":
            key.append(bool(value))
            continue
        items = _names(value, name)
        if name == "contacts":  # also (link, 3|6) pairs
            items = [_contact_spec(c) for c in items]
        for item in items:
            if not isinstance(item, str):
                raise ValueError(f"{name} holds link names (str), not {item!r}")
        key.append(tuple(items))
    return tuple(key)


def _core_options(key: tuple) -> Any:
    return _casadyn.CallOptions({name: list(value) if kind == "list" else value
                                 for (name, kind), value in zip(_OPTION_KINDS, key)})


def _threads(threads: Any) -> int:
    """The `threads` keyword: an int of 1 or more (ValueError below; TypeError for a non-int)."""
    if isinstance(threads, bool):
        raise TypeError("threads is an int, not a bool")
    count = operator.index(threads)
    if count < 1:
        raise ValueError(f"threads must be 1 or more, not {count}")
    return count


class GeneratedFunctions(dict):
    """What Robot.generate returns: a dict of the plain function name (no prefix) -> the
    generated casadi.Function (casadi.external on lib<robot>.so, or the .casadi file loaded
    where compile=False). Also:

    - `manifest`: manifest.json as a dict;
    - `out_dir`: the output folder (pathlib.Path);
    - `library`: the path of lib<robot>.so, None where compile=False;
    - `cached`: True where the folder was up to date and nothing was regenerated;
    - `left_out`: the messages on functions left out of the default set.
    """

    manifest: dict
    out_dir: Path
    library: Optional[Path]
    cached: bool
    left_out: list

    @classmethod
    def load(cls, out_dir: PathLike) -> "GeneratedFunctions":
        """The folder `out_dir` that Robot.generate (or `casadyn generate`) wrote, loaded from
        its manifest.json alone, without the model: the same dict generate returns (each
        function a casadi.external on lib<robot>.so, or its .casadi file where compiled
        without), with cached True and left_out the manifest's. This is how another process
        (a Dask worker: casadyn.dask) takes the functions: from a folder it sees, never as
        pickled CasADi objects. Raises FileNotFoundError where there is no manifest.json."""
        out = Path(out_dir)
        manifest = json.loads((out / "manifest.json").read_text())
        library = out / manifest["library"] if manifest.get("library") else None
        generated = cls()
        for f in manifest["functions"]:
            key = f["name"] if f["name"] not in generated else f["symbol"]
            generated[key] = (casadi.external(f["symbol"], os.fspath(library)) if library
                              else casadi.Function.load(os.fspath(out / f["file"])))
        generated.manifest = manifest
        generated.out_dir = out
        generated.library = library
        generated.cached = True
        generated.left_out = list(manifest.get("left_out", []))
        return generated

    def evaluate_batch(self, name: str, *arrays: Any, threads: int = 1,
                       out: Optional[Sequence[np.ndarray]] = None) -> list:
        """The compiled function `name` (a key of this dict) on N samples at once: one array
        per input, in the function's input order, each (N, rows, cols), or (N, n) for an
        n x 1 input; returns a list of its outputs, (N, rows, cols) for matrices and (N, n)
        for vectors and scalars, dense (structural zeros written as 0; a matrix without
        structural zeros is returned in the layout the code writes, each sample's block
        column-major: numpy strides, the same values; np.ascontiguousarray gives C order).
        The loop over the samples runs in C++ on the library's code, with the GIL released,
        in `threads` threads (each with its own work buffers).
        `out`: one array per output, of the shape it is returned in (float64, writable, each
        sample's block C-ordered or column-major, the samples one after another: a previous
        call's outputs, or np.empty arrays), written in place and returned; what a loop over
        many batches uses to write into the same buffers, without the page faults of fresh
        memory. Raises ValueError for an unknown name, wrong shapes or sample counts, an
        unfit `out`, threads < 1, or a folder generated with compile=False; RuntimeError where
        the function fails on a sample."""
        if name not in self:
            raise ValueError(f"no function {name!r} in this library: {sorted(self)}")
        if self.library is None:
            raise ValueError("evaluate_batch needs the compiled library (compile=True)")
        threads = _threads(threads)
        f = self[name]
        if len(arrays) != f.n_in():
            raise ValueError(f"{name} takes {f.n_in()} inputs ({', '.join(f.name_in())}), "
                             f"not {len(arrays)}")
        inputs = []
        for i, a in enumerate(arrays):
            x = np.ascontiguousarray(a, dtype=np.float64)
            rows, cols = f.size_in(i)
            if x.ndim == 2 and cols == 1:
                x = x.reshape(x.shape[0], x.shape[1], 1)
            if x.ndim != 3 or x.shape[1:] != (rows, cols):
                want = f"(N, {rows})" if cols == 1 else f"(N, {rows}, {cols})"
                raise ValueError(f"input {f.name_in(i)} of {name}: an array {want}, not "
                                 f"shape {np.shape(a)}")
            inputs.append(x)
        targets = None
        if out is not None:
            n = inputs[0].shape[0] if inputs else 1
            if len(out) != f.n_out():
                raise ValueError(f"{name} has {f.n_out()} outputs, out holds {len(out)}")
            targets = []
            for o, y in enumerate(out):
                rows, cols = f.size_out(o)
                want = (n, rows) if cols == 1 else (n, rows, cols)
                if (not isinstance(y, np.ndarray) or y.dtype != np.float64 or y.shape != want
                        or not y.flags.writeable):
                    raise ValueError(f"out[{o}] ({f.name_out(o)} of {name}): a writable float64 "
                                     f"array {want}, not {getattr(y, 'dtype', type(y))} "
                                     f"{np.shape(y)}")
                targets.append(y[:, :, None] if cols == 1 else y)
        outputs = _casadyn.evaluate_batch(os.fspath(self.library), f.name(), inputs, threads,
                                          targets)
        if out is not None:
            return list(out)
        return [y.reshape(y.shape[0], y.shape[1]) if y.shape[2] == 1 else y for y in outputs]


class Robot:
    """A robot model read from a URDF or MJCF file, and its catalogue of dynamics functions.

    Robot(path, floating_base=False, gravity=None, mimic=False, lock=None) reads the URDF file
    `path`, or the MJCF file (MuJoCo's XML, root element <mujoco>: q is MuJoCo's qpos, v its
    qvel; bodies, joints and sites are MuJoCo's, docs/mjcf.md; floating_base and mimic
    raise ModelError there); Robot.from_string(xml, ...) reads URDF or MJCF text.
    `floating_base` adds a floating joint `root_joint` between the world and the root link (q:
    `[x y z qx qy qz qw]`, v: the body-frame twist `[v_linear, v_angular]`, first in q and
    v); `gravity` is the gravity vector in the world frame (default `[0, 0, -9.81]`; MJCF: the
    file's <option gravity>). `lock` {joint: value} holds revolute, continuous and prismatic
    joints (MJCF: hinge and slide, at a value of their qpos) at those values (angle in rad,
    displacement in m), the CLI's `--lock`: they become fixed joints and leave q, v, `joints`
    and `bodies`; a value outside the joint's limits is a warning. An unknown joint, a fixed, floating or planar joint raise ModelError (a
    ValueError). `mimic=True` (the CLI's `--mimic`) resolves mimic joints: q_mimic =
    multiplier · q_target + offset, v and a likewise, torques mapped back (tau_target +=
    multiplier · tau_mimic); the mimic joints leave q, v and `joints` (they are listed in
    model_options["mimic_joints"]); forward_dynamics_contact, impulse_dynamics, base_regressor
    and contacts are refused (ValueError). Without it mimic joints are independent joints,
    with a warning.

    Raises URDFError (message 'FILE:LINE: error: ...') where the file cannot be read or is no
    valid robot, ValueError for a gravity that is not 3 numbers.

    Attributes: name, nq, nv, nb (moving bodies), floating_base, gravity, model_options, joints,
    bodies, frames (lists of dicts with the fields of manifest.json), warnings (list of str),
    urdf (the path, or None for a model read from text), catalogue (the catalogue for this
    model, as `casadyn info --json` gives it), inertial_parameters (the URDF's pi) and
    base_parameters (manifest.json's, for system identification).

    Function options: the keywords of describe, function, evaluate and generate, as the
    class FunctionOptions lists them.
    """

    def __init__(self, path: PathLike, floating_base: bool = False,
                 gravity: Optional[Sequence[float]] = None, mimic: bool = False,
                 lock: Optional[Mapping[str, float]] = None):
        """Reads the URDF or MJCF file `path` (str or path-like); options as in the class's
        text."""
        self._init(_casadyn.Robot.from_file(os.fspath(path),
                                            _options(floating_base, gravity, mimic, lock)),
                   Path(path))

    @classmethod
    def from_string(cls, xml: str, floating_base: bool = False,
                    gravity: Optional[Sequence[float]] = None, mimic: bool = False,
                    lock: Optional[Mapping[str, float]] = None) -> "Robot":
        """A Robot from URDF or MJCF text (diagnostics name it '<string>'; an MJCF text's
        includes and meshes are relative to the current directory); options as Robot(...)."""
        if not isinstance(xml, str):
            raise TypeError(f"from_string takes the model's text as str, not {type(xml).__name__}")
        robot = cls.__new__(cls)
        robot._init(_casadyn.Robot.from_string(xml, _options(floating_base, gravity, mimic,
                                                                   lock)), None)
        return robot

    def _init(self, core: Any, urdf: Optional[Path]) -> None:
        self._core = core
        self._urdf = urdf
        self._manifest = json.loads(core.manifest_json())
        self._catalogue = None
        self._described: dict = {}
        self._serialized: dict = {}

    # ------------------------------------------------------------------ the model
    @property
    def name(self) -> str:
        """The URDF's robot name."""
        return self._core.name

    @property
    def nq(self) -> int:
        """Size of the configuration q."""
        return self._core.nq

    @property
    def nv(self) -> int:
        """Size of the velocity v (and of a, tau)."""
        return self._core.nv

    @property
    def nb(self) -> int:
        """Number of moving bodies (the columns of f_ext)."""
        return self._core.nb

    @property
    def floating_base(self) -> bool:
        """Whether the model has the floating joint root_joint."""
        return self._core.floating_base

    @property
    def gravity(self) -> tuple:
        """The gravity vector in the world frame, (gx, gy, gz)."""
        return tuple(self._manifest["gravity"])

    @property
    def urdf(self) -> Optional[Path]:
        """The URDF file the model was read from; None for Robot.from_string."""
        return self._urdf

    @property
    def joints(self) -> list:
        """The moving joints in q order: dicts with name, type, idx_q, nq, idx_v, nv, lower,
        upper, velocity, effort (None where the URDF gives none), damping, friction."""
        return self._manifest["joints"]

    @property
    def bodies(self) -> list:
        """The moving bodies: dicts with name, parent (index in bodies, -1: the world), joint,
        mass."""
        return self._manifest["bodies"]

    @property
    def frames(self) -> list:
        """Every link, in file order: dicts with name, identifier (its C identifier, used in
        function names), body (-1: the world), xyz and rpy (its placement in the body)."""
        return self._manifest["frames"]

    @property
    def warnings(self) -> list:
        """The reader's and the model's warnings, 'FILE:LINE: warning: message'."""
        return self._manifest["warnings"]

    @property
    def model_options(self) -> dict:
        """The model options the model was built with, manifest.json's model_options:
        {"lock": {joint: value}}."""
        return self._manifest["model_options"]

    @property
    def inertial_parameters(self) -> np.ndarray:
        """The URDF's inertial parameters pi, (10 nb,): per moving body (bodies order)
        [m, m cx, m cy, m cz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz] in the body frame about its origin
        (Pinocchio's dynamicParameters); tau = regressor(q, v, a) @ pi."""
        return np.array(self._manifest["inertial_parameters"], dtype=np.float64)

    @property
    def base_parameters(self) -> Optional[dict]:
        """The base (identifiable) parameters, manifest.json's `base_parameters`: a dict with
        count, tolerance, samples, smallest_kept, largest_dropped, columns (the indices in pi
        of the independent columns) and matrix K ((count, 10 nb) numpy array, pi_b = K pi,
        tau = base_regressor(q, v, a) @ pi_b). None for a model too large for them."""
        base = self._manifest.get("base_parameters")
        if base is None:
            return None
        out = dict(base)
        out["matrix"] = np.array(base["matrix"], dtype=np.float64).reshape(
            base["count"], 10 * self.nb)
        return out

    @property
    def catalogue(self) -> list:
        """The catalogue for this model (`casadyn info --json`'s "catalogue"): per kind its
        name, per_frame, inputs and outputs (name, rows, cols), needs_forward_dynamics,
        default, analytical_derivatives."""
        if self._catalogue is None:
            self._catalogue = json.loads(self._core.catalogue_json())
        return self._catalogue

    def __repr__(self) -> str:
        base = ", floating_base=True" if self.floating_base else ""
        return f"<casadyn.Robot {self.name!r}: nq={self.nq}, nv={self.nv}, nb={self.nb}{base}>"

    # ------------------------------------------------------------------ names
    def describe(self, name: str, **options: Any) -> dict:
        """The function `name` (any spelling) with these function options (the class's text):
        a dict with name (the plain name), spelling (KIND:FRAME[:derivatives]), inputs and
        outputs (each: name, rows, cols, shape 'scalar', 'vector' or 'matrix', configuration),
        per_frame, derivative, and analytical (whether the numeric path runs the library's
        double code; else CasADi's virtual machine). The sizes follow the options (f_frames:
        (6, len(fext_frames)); lambda: the contact rows; pi: (10 nb,)).
        Raises ValueError for an unknown or ambiguous name or bad options."""
        return self._describe(name, _call_options(options))

    def _describe(self, name: str, options: tuple) -> dict:
        key = (name, options)
        info = self._described.get(key)
        if info is None:
            info = self._described[key] = self._core.describe(name, _core_options(options))
        return info

    def function_names(self, derivatives: bool = False) -> list:
        """The plain names of the frame-less functions of generate's default set, then
        pose_, jacobian_ and jacobian_local_ of every link (frames order); each followed by its
        `_derivatives` where `derivatives`."""
        return list(self._core.function_names(bool(derivatives)))

    # ------------------------------------------------------------------ symbolic
    def function(self, name: str, dense: bool = False, prefix: str = "",
                 **options: Any) -> casadi.Function:
        """The catalogue function `name` as a casadi.Function (SX), with the catalogue's input
        and output names (`robot.function("forward_dynamics")`: a = f(q, v, tau)); its name is
        `prefix` + the plain name. It crosses from C++ by CasADi's serialisation.

        dense: every output as a dense matrix (by default matrix outputs carry their structural
        sparsity, as generate's: a floating humanoid's M stores about half its entries).
        **options: the function options (the class's text;
        `robot.function("forward_dynamics_contact", contacts=["FL_FOOT:3d"])`: a, lambda =
        f(q, v, tau)).
        Raises ValueError for an unknown or ambiguous name or bad options, ModelError for
        forward dynamics of a structurally singular model."""
        key = (name, prefix, _call_options(options))
        text = self._serialized.get(key)
        if text is None:
            text = self._serialized[key] = self._core.serialized_function(
                name, prefix, _core_options(key[2]))
        f = casadi.Function.deserialize(text)
        if dense and not all(f.sparsity_out(i).is_dense() for i in range(f.n_out())):
            args = [casadi.SX.sym(f.name_in(i), f.sparsity_in(i)) for i in range(f.n_in())]
            outs = [casadi.densify(y) for y in f.call(args)]
            f = casadi.Function(f.name(), args, outs, f.name_in(), f.name_out())
        return f

    # ------------------------------------------------------------------ numeric
    def evaluate(self, name: str, *inputs: Any, threads: int = 1, **options: Any) -> Any:
        """Evaluates the catalogue function `name` (any spelling, derivatives included) on
        numbers, through the library's double path (the analytical code; a derivative without
        analytical form through the symbolic function on CasADi's virtual machine).

        Inputs in the catalogue's order (robot.describe(name)["inputs"]). One sample: each
        vector input a 1-D array (q: (nq,)), a matrix input 2-D (f_ext: (6, nb), column j the
        wrench [f; n] on body j in its frame). A batch of N samples: a leading axis N on every
        input ((N, nq), (N, 6, nb)); the loop runs in C++ without the GIL (for the analytical
        functions), in `threads` threads (each with its own workspace, on a contiguous range of
        the samples: the same values as threads=1; the functions on CasADi's virtual machine
        run in the calling thread whatever `threads`). Outputs: a vector (n,) (or (N, n)), a
        matrix (rows, cols) (or (N, rows, cols)), a scalar a float (or (N,)); one output
        returned as such, several as a tuple in the catalogue's order.

        **options: the function options (the class's text), as robot.function's; where they
        add inputs (pi, gravity_vector) the function runs on CasADi's virtual machine.

        Raises ValueError for an unknown name, bad options, a wrong number of inputs, ragged
        batches or shapes, threads < 1; ModelError for forward dynamics of a structurally
        singular model; NumericError where a sample makes the dynamics singular (the message
        names the first such sample, whatever `threads`). Values are not checked: a NaN in
        gives NaN out (forward dynamics: NumericError)."""
        threads = _threads(threads)
        key = _call_options(options)
        info = self._describe(name, key)
        specs = info["inputs"]
        if len(inputs) != len(specs):
            names = ", ".join(s["name"] for s in specs)
            raise ValueError(f"{info['name']} takes {len(specs)} inputs ({names}), "
                             f"got {len(inputs)}")
        arrays, batch = [], None
        for x, s in zip(inputs, specs):
            a = np.asarray(x, dtype=np.float64)
            matrix = s["shape"] == "matrix"
            single = (s["rows"], s["cols"]) if matrix else (s["rows"],)
            if a.shape == single:
                n = None
            elif a.ndim == len(single) + 1 and a.shape[1:] == single:
                n = a.shape[0]
            else:
                want = f"{single} or (N, {', '.join(map(str, single))})"
                raise ValueError(f"input '{s['name']}' of {info['name']} has shape {a.shape}, "
                                 f"expected {want}")
            if arrays and n != batch:
                raise ValueError(f"input '{s['name']}' of {info['name']}: "
                                 + ("a single sample" if n is None else f"a batch of {n}")
                                 + " beside " + ("single samples" if batch is None
                                                 else f"a batch of {batch}"))
            batch = n
            arrays.append(np.ascontiguousarray(a.reshape(1 if n is None else n, s["rows"], s["cols"])))
        outs = self._core.evaluate(name, _core_options(key), arrays, threads)
        results = []
        for y, s in zip(outs, info["outputs"]):
            if s["shape"] == "scalar":
                y = y[:, 0, 0]
            elif s["shape"] == "vector":
                y = y[:, :, 0]
            if batch is None:
                y = float(y[0]) if s["shape"] == "scalar" else y[0]
            results.append(y)
        return results[0] if len(results) == 1 else tuple(results)

    def inverse_dynamics(self, q, v, a, *, threads=1):
        """tau = M(q) a + C(q, v) v + g(q) (RNEA). Arrays as in evaluate(): one sample, or
        (N, n) batches; every method below takes `threads` as evaluate() does."""
        return self.evaluate("inverse_dynamics", q, v, a, threads=threads)

    def inverse_dynamics_fext(self, q, v, a, f_ext, *, threads=1):
        """tau of RNEA with external wrenches f_ext (6, nb): column j [f; n] on body j, in
        its frame about its origin."""
        return self.evaluate("inverse_dynamics_fext", q, v, a, f_ext, threads=threads)

    def forward_dynamics(self, q, v, tau, *, threads=1):
        """a = M(q)^-1 (tau - C(q, v) v - g(q)) (ABA)."""
        return self.evaluate("forward_dynamics", q, v, tau, threads=threads)

    def forward_dynamics_fext(self, q, v, tau, f_ext, *, threads=1):
        """a of ABA with external wrenches f_ext (6, nb)."""
        return self.evaluate("forward_dynamics_fext", q, v, tau, f_ext, threads=threads)

    def forward_dynamics_crba(self, q, v, tau, *, threads=1):
        """a by CRBA and the tree-sparse L^T D L solve (equals forward_dynamics)."""
        return self.evaluate("forward_dynamics_crba", q, v, tau, threads=threads)

    def mass_matrix(self, q, *, threads=1):
        """M(q), nv x nv, both triangles (CRBA)."""
        return self.evaluate("mass_matrix", q, threads=threads)

    def coriolis(self, q, v, *, threads=1):
        """c = C(q, v) v (RNEA at a = 0 with gravity off)."""
        return self.evaluate("coriolis", q, v, threads=threads)

    def gravity_torques(self, q, *, threads=1):
        """g(q) = RNEA(q, 0, 0): the catalogue's `gravity` (named so beside the attribute
        `gravity`, the gravity vector)."""
        return self.evaluate("gravity", q, threads=threads)

    def coriolis_matrix(self, q, v, *, threads=1):
        """C(q, v), nv x nv, with dM/dt = C + C^T and C v = coriolis(q, v)."""
        return self.evaluate("coriolis_matrix", q, v, threads=threads)

    def kinetic_energy(self, q, v, *, threads=1):
        """T = 1/2 v^T M(q) v (a float; (N,) for a batch)."""
        return self.evaluate("kinetic_energy", q, v, threads=threads)

    def potential_energy(self, q, *, threads=1):
        """U = -m_total g^T com(q) of the moving bodies."""
        return self.evaluate("potential_energy", q, threads=threads)

    def passive_forces(self, q, v, *, threads=1):
        """The joints' springs and dampers, -stiffness (q - q_spring) - damping v (MuJoCo's
        qfrc_spring + qfrc_damper; URDF: -damping v), (nv,). Not in ID or FD."""
        return self.evaluate("passive_forces", q, v, threads=threads)

    def center_of_mass(self, q, *, threads=1):
        """The centre of mass of the moving bodies in the world frame, (3,)."""
        return self.evaluate("center_of_mass", q, threads=threads)

    def integrate(self, q, dv, *, threads=1):
        """q (+) dv (per joint: additive, SE(3) for floating joints, SE(2) for planar)."""
        return self.evaluate("integrate", q, dv, threads=threads)

    def difference(self, q0, q1, *, threads=1):
        """dv = q1 (-) q0, so that integrate(q0, dv) = q1."""
        return self.evaluate("difference", q0, q1, threads=threads)

    def pose(self, frame: str, q, *, threads=1):
        """The 4 x 4 pose of the link `frame` (its raw name) in the world."""
        return self.evaluate(f"pose:{frame}", q, threads=threads)

    def jacobian(self, frame: str, q, *, threads=1):
        """The 6 x nv Jacobian of the link `frame`, rows [linear; angular], at its origin,
        world axes (Pinocchio's LOCAL_WORLD_ALIGNED)."""
        return self.evaluate(f"jacobian:{frame}", q, threads=threads)

    def jacobian_local(self, frame: str, q, *, threads=1):
        """The 6 x nv Jacobian of the link `frame` in its own axes (Pinocchio's LOCAL)."""
        return self.evaluate(f"jacobian_local:{frame}", q, threads=threads)

    # ------------------------------------------------------------------ code generation
    def generate(self, out_dir: PathLike, functions: Optional[Sequence[str]] = None,
                 frames: Optional[Sequence[str]] = None, derivatives: bool = False,
                 compile: bool = True, cflags: Optional[str] = None,
                 prefix: Optional[str] = None, derivatives_method: str = "analytical",
                 cse: bool = True, max_instructions: int = 5_000_000,
                 jobs: int = 0, *, march: Optional[str] = None, target_clones: bool = True,
                 derivative_symbols: bool = True,
                 max_second_order_nodes: int = 1_000_000, **options: Any) -> GeneratedFunctions:
        """`casadyn generate` in-process (the library's casadyn::generate, not the CLI):
        writes manifest.json, <robot>.c/.h, lib<robot>.so (compile) and <symbol>.casadi into
        out_dir, with the CLI's options: functions (names, any spelling; None: the default
        set), frames (link names for pose_/jacobian_/jacobian_local_; None: the leaf links
        where functions is None), derivatives (add <name>_derivatives after each),
        compile, cflags (exactly these flags for every function; None: the compile policy),
        march (-march=MARCH on every function, e.g. "x86-64-v3" or "native": faster code that
        runs only on such CPUs; None: any x86-64), target_clones (default True, without march:
        GCC compiles each function for x86-64-v3, AVX2 and FMA, and for any x86-64, the CPU
        choosing at load time; False, the CLI's --no-target-clones: the generic body only),
        prefix (of every C symbol), derivatives_method ('analytical' or 'ad'), cse,
        max_instructions (0: no limit), jobs (compiler processes; 0: the hardware threads);
        **options, the function options (the class's text; those a function named in
        functions needs are required); derivative_symbols (default True): jac_<f>, adj1_<f> and
        jac_adj1_<f> in the library beside every function but the *_derivatives ones, so that
        the casadi.external objects returned are differentiable to second order (cs.jacobian,
        cs.jtimes, cs.hessian, IPOPT's exact Hessian) with casadyn's analytical derivatives;
        False (the CLI's --no-derivative-symbols) leaves them out; max_second_order_nodes: a
        jac_adj1_<f> over this many nodes is left out (a left_out message; 0: no limit), and
        IPOPT then needs hessian_approximation='limited-memory' for that function.
        A rerun with the same inputs is a cache hit (nothing rewritten).

        Returns a GeneratedFunctions: dict plain name -> casadi.Function (casadi.external on
        the library, or the .casadi file where compile=False), with .manifest, .library,
        .cached, .left_out. Raises ValueError for unknown names or options, ModelError,
        CodegenError, InstructionLimitError. Holds the GIL (CasADi is not thread-safe)."""
        key = _call_options(options)
        out = Path(out_dir)
        result = self._core.generate(
            os.fspath(out), list(functions or []), list(frames or []), bool(derivatives),
            bool(derivative_symbols), int(max_second_order_nodes), derivatives_method,
            bool(compile), cflags or "", cflags is not None, march or "", bool(target_clones),
            prefix or "",
            bool(cse), int(max_instructions), int(jobs), _core_options(key))
        generated = GeneratedFunctions.load(out)
        generated.cached = bool(result["cached"])
        generated.left_out = list(result["left_out"])
        return generated

"""urdf2casadi's ``URDFparser`` on casadyn.

A script written for urdf2casadi 1.0.0 runs unchanged with one import changed::

    from urdf2casadi import urdfparser as u2c      # before
    from casadyn import urdf2casadi as u2c         # after

    robot = u2c.URDFparser()
    robot.from_file("ur5_mod.urdf")
    tau = robot.get_inverse_dynamics_rnea("base_link", "wrist_3_link", gravity=[0, 0, -9.81])

The functions keep urdf2casadi's conventions: the chain root -> tip, q ordered along the chain
(its revolute, continuous and prismatic joints; fixed joints merged), ``gravity`` the gravity
vector in the root link's frame (``None``: no gravity), ``f_ext`` a list of one 6-vector
``[n; f]`` per chain body combined as urdf2casadi combines it, and the same casadi.Function
names, inputs and outputs. The dynamics come from casadyn's catalogue functions on a model of
the chain alone (the links root -> tip; links off the chain do not count, as in urdf2casadi).
``tip`` may also be a list of tips: the subtree spanned by root and those tips, which
urdf2casadi cannot do (q in casadyn's depth-first joint order). docs/examples.md lists every
difference from urdf2casadi.
"""

import copy
import xml.etree.ElementTree as ET

import casadi as cs
import numpy as np

from . import Robot

__all__ = ["URDFparser", "Joint", "Pose", "JointLimit", "JointDynamics", "JointMimic"]

_ACTUATED = ("prismatic", "revolute", "continuous")


class Pose:
    """A joint's ``<origin>``: ``xyz`` and ``rpy`` lists (urdf_parser_py's Pose fields)."""

    def __init__(self, xyz=None, rpy=None):
        self.xyz = [0.0, 0.0, 0.0] if xyz is None else list(xyz)
        self.rpy = [0.0, 0.0, 0.0] if rpy is None else list(rpy)

    def __repr__(self):
        return f"Pose(xyz={self.xyz}, rpy={self.rpy})"


class JointLimit:
    """``<limit>``: lower, upper, effort, velocity (None where the URDF omits them)."""

    def __init__(self, lower=None, upper=None, effort=None, velocity=None):
        self.lower, self.upper, self.effort, self.velocity = lower, upper, effort, velocity


class JointDynamics:
    """``<dynamics>``: damping, friction (None where the URDF omits them)."""

    def __init__(self, damping=None, friction=None):
        self.damping, self.friction = damping, friction


class JointMimic:
    """``<mimic>``: joint, multiplier, offset."""

    def __init__(self, joint=None, multiplier=None, offset=None):
        self.joint, self.multiplier, self.offset = joint, multiplier, offset


class Joint:
    """A URDF joint with urdf_parser_py's Joint attributes: name, type (and joint_type),
    parent, child, origin (Pose), axis (list or None), limit, dynamics, mimic (or None)."""

    def __init__(self, element, where):
        self.name = element.get("name")
        self.type = element.get("type")
        if not self.name or not self.type:
            raise ValueError(f"{where}: a <joint> needs a name and a type")
        parent, child = element.find("parent"), element.find("child")
        if parent is None or child is None or not parent.get("link") or not child.get("link"):
            raise ValueError(f"{where}: joint '{self.name}' needs <parent link> and <child link>")
        self.parent, self.child = parent.get("link"), child.get("link")
        origin = element.find("origin")
        self.origin = Pose(
            _numbers(origin, "xyz", where, self.name) if origin is not None else None,
            _numbers(origin, "rpy", where, self.name) if origin is not None else None,
        )
        axis = element.find("axis")
        self.axis = _numbers(axis, "xyz", where, self.name) if axis is not None else None
        if self.axis is None and self.type in _ACTUATED:
            self.axis = [1.0, 0.0, 0.0]  # URDF's default, as urdf2casadi sets it
        self.limit = _optional(element.find("limit"), JointLimit,
                               ("lower", "upper", "effort", "velocity"))
        self.dynamics = _optional(element.find("dynamics"), JointDynamics, ("damping", "friction"))
        mimic = element.find("mimic")
        self.mimic = None
        if mimic is not None:
            self.mimic = JointMimic(mimic.get("joint"), _float(mimic.get("multiplier")),
                                    _float(mimic.get("offset")))

    @property
    def joint_type(self):
        return self.type

    def __repr__(self):
        return (f"Joint(name={self.name!r}, type={self.type!r}, parent={self.parent!r}, "
                f"child={self.child!r})")


def _float(text):
    return None if text is None else float(text)


def _numbers(element, attribute, where, joint):
    text = element.get(attribute)
    if text is None:
        return None
    try:
        values = [float(x) for x in text.split()]
    except ValueError:
        values = []
    if len(values) != 3:
        raise ValueError(f"{where}: joint '{joint}': {attribute}=\"{text}\" is not three numbers")
    return values


def _optional(element, cls, attributes):
    if element is None:
        return None
    return cls(**{a: _float(element.get(a)) for a in attributes})


class _Description:
    """The URDF's links and joints, enough to find chains and write a sub-model (the parser's
    `robot_desc`): joint_map (name -> Joint), link_map (name -> the <link> XML element),
    get_chain(root, tip), get_root()."""

    def __init__(self, text, where):
        try:
            self.root_element = ET.fromstring(text)
        except ET.ParseError as e:
            raise ValueError(f"{where}: malformed XML: {e}") from None
        if self.root_element.tag != "robot":
            raise ValueError(f"{where}: the root element is <{self.root_element.tag}>, not <robot>")
        self.where = where
        self.link_map = {}
        self.joint_elements = {}
        self.joint_map = {}
        self.parent_map = {}  # child link -> (joint name, parent link)
        for element in self.root_element:
            name = element.get("name")
            if element.tag == "link":
                self.link_map[name] = element
            elif element.tag == "joint":
                joint = Joint(element, where)
                self.joint_elements[joint.name] = element
                self.joint_map[joint.name] = joint
                self.parent_map[joint.child] = (joint.name, joint.parent)

    def get_chain(self, root, tip):
        """[root, joint, link, ..., tip] from root down to tip (urdf_parser_py's get_chain)."""
        for link in (root, tip):
            if link not in self.link_map:
                raise ValueError(f"{self.where}: no link named '{link}'")
        chain = [tip]
        link = tip
        while link != root:
            if link not in self.parent_map:
                raise ValueError(f"{self.where}: link '{tip}' is not below link '{root}'")
            joint, link = self.parent_map[link]
            chain[:0] = [link, joint]
            if len(chain) > 2 * len(self.link_map) + 1:
                raise ValueError(f"{self.where}: the joints above '{tip}' form a cycle")
        return chain

    def get_root(self):
        """The link that is no joint's child (the first, where several are)."""
        roots = [link for link in self.link_map if link not in self.parent_map]
        if not roots:
            raise ValueError(f"{self.where}: no root link (every link is a joint's child)")
        return roots[0]

    def sub_model(self, root, tips):
        """The URDF text of the links and joints on the chains root -> each tip, in file order."""
        links, joints = set(), set()
        for tip in tips:
            chain = self.get_chain(root, tip)
            links.update(chain[0::2])
            joints.update(chain[1::2])
        for joint in joints:
            kind = self.joint_map[joint].type
            if kind not in _ACTUATED and kind != "fixed":
                raise ValueError(
                    f"{self.where}: joint '{joint}' is {kind}: urdf2casadi's chains take revolute, "
                    "continuous, prismatic and fixed joints (casadyn.Robot takes the whole model)"
                )
        robot = ET.Element("robot", {"name": self.root_element.get("name", "robot")})
        for element in self.root_element:
            name = element.get("name")
            keep = (element.tag == "link" and name in links) or (
                element.tag == "joint" and name in joints)
            if keep:
                robot.append(copy.deepcopy(element))
        return ET.tostring(robot, encoding="unicode"), joints


def _skew(r):
    return cs.vertcat(
        cs.horzcat(0, -r[2], r[1]),
        cs.horzcat(r[2], 0, -r[0]),
        cs.horzcat(-r[1], r[0], 0),
    )


def _quaternion_rpy(rpy):
    """[x, y, z, w] of an RPY rotation (urdf2casadi's quaternion.numpy_rpy)."""
    cr, sr = np.cos(rpy[0] / 2), np.sin(rpy[0] / 2)
    cp, sp = np.cos(rpy[1] / 2), np.sin(rpy[1] / 2)
    cy, sy = np.cos(rpy[2] / 2), np.sin(rpy[2] / 2)
    quat = np.array(
        [
            sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy,
        ]
    )
    return quat / np.linalg.norm(quat)


def _quaternion_product(a, b):
    """a b for quaternions [x, y, z, w]."""
    return cs.vertcat(
        a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
        a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
        a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
        a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
    )


class URDFparser:
    """urdf2casadi 1.0.0's URDFparser: CasADi functions of a chain root -> tip, on casadyn."""

    actuated_types = list(_ACTUATED)

    def __init__(self, func_opts=None):
        # urdf2casadi JIT-compiles every function by default; here the options are CasADi's
        # defaults (SX functions, no compiler needed) unless given.
        self.func_opts = dict(func_opts) if func_opts else {}
        self.robot_desc = None
        self._robots = {}

    # -- loading -----------------------------------------------------------------------------
    def from_file(self, filename):
        """Reads the robot description from a URDF file."""
        with open(filename, encoding="utf-8") as f:
            self._load(f.read(), str(filename))

    def from_string(self, urdfstring):
        """Reads the robot description from URDF text."""
        self._load(urdfstring, "<string>")

    def from_server(self, key="robot_description"):
        """urdf2casadi reads a ROS parameter server here; casadyn has no ROS."""
        raise NotImplementedError(
            f"from_server('{key}'): casadyn needs no ROS; read the text yourself and call "
            "from_string"
        )

    def _load(self, text, where):
        self.robot_desc = _Description(text, where)
        self._robots = {}

    def _description(self):
        if self.robot_desc is None:
            raise ValueError("Robot description not loaded from urdf")
        return self.robot_desc

    # -- joint information -------------------------------------------------------------------
    def _chain_joints(self, root, tip):
        desc = self._description()
        tips = [tip] if isinstance(tip, str) else list(tip)
        if not tips:
            raise ValueError("no tip given")
        if len(tips) == 1:
            chain = desc.get_chain(root, tips[0])
            return [desc.joint_map[j] for j in chain[1::2]]
        _, names = desc.sub_model(root, tips)
        return [desc.joint_map[j] for j in desc.joint_map if j in names]

    def _actuated(self, root, tip):
        joints = [j for j in self._chain_joints(root, tip) if j.type in _ACTUATED]
        if not isinstance(tip, str):  # a subtree: casadyn's joint order
            order = {j["name"]: k for k, j in enumerate(self._model(root, tip, None)[0].joints)}
            joints.sort(key=lambda j: order[j.name])
        return joints

    def get_joint_info(self, root, tip):
        """(joint_list, actuated_names, upper, lower): the chain's joints (fixed included), the
        names of its revolute, continuous and prismatic joints in q order, and their limits
        (continuous: -inf, inf)."""
        joint_list = self._chain_joints(root, tip)
        actuated = self._actuated(root, tip)
        upper, lower = [], []
        for joint in actuated:
            if joint.type == "continuous":
                upper.append(cs.inf)
                lower.append(-cs.inf)
            else:
                limit = joint.limit if joint.limit is not None else JointLimit()
                upper.append(limit.upper)
                lower.append(limit.lower)
        return joint_list, [j.name for j in actuated], upper, lower

    def get_n_joints(self, root, tip):
        """The number of revolute, continuous and prismatic joints of the chain."""
        return len(self._actuated(root, tip))

    def get_dynamics_limits(self, root, tip):
        """(max_effort, max_velocity) of the chain's actuated joints, inf where not given."""
        effort, velocity = [], []
        for joint in self._actuated(root, tip):
            limit = joint.limit if joint.limit is not None else JointLimit()
            effort.append(cs.inf if limit.effort is None else limit.effort)
            velocity.append(cs.inf if limit.velocity is None else limit.velocity)
        return effort, velocity

    def get_friction_matrices(self, root, tip):
        """(Fv, Fd): diagonal matrices of the chain's joint friction and damping (0 where not
        given). urdf2casadi 1.0.0 raises AttributeError here (a typo); this is what it meant."""
        friction, damping = [], []
        for joint in self._actuated(root, tip):
            dyn = joint.dynamics if joint.dynamics is not None else JointDynamics()
            friction.append(0.0 if dyn.friction is None else dyn.friction)
            damping.append(0.0 if dyn.damping is None else dyn.damping)
        return np.diag(friction), np.diag(damping)

    # -- the chain model ---------------------------------------------------------------------
    def _model(self, root, tip, gravity):
        """The casadyn Robot of the chain (or subtree) root -> tip(s) with this gravity, cached."""
        desc = self._description()
        tips = (tip,) if isinstance(tip, str) else tuple(tip)
        g = (0.0, 0.0, 0.0) if gravity is None else tuple(float(x) for x in np.ravel(gravity))
        if len(g) != 3:
            raise ValueError(f"gravity: expected 3 numbers, got {len(g)}")
        key = (root, tips, g)
        if key not in self._robots:
            text, _ = desc.sub_model(root, tips)
            self._robots[key] = (Robot.from_string(text, gravity=list(g)), {})
        return self._robots[key]

    def _function(self, root, tip, gravity, name):
        robot, functions = self._model(root, tip, gravity)
        if name not in functions:
            functions[name] = robot.function(name)
        return functions[name]

    def _symbols(self, root, tip, *names):
        n = self.get_n_joints(root, tip)
        return [cs.SX.sym(name, n) for name in names]

    def _external_forces(self, root, tip, f_ext, q):
        """casadyn's f_ext (6 x nb, [f; n] in each body's frame) from urdf2casadi's: a list of
        one [n; f] per chain body j, of which urdf2casadi subtracts i_X_p[j]^T f_ext[j] from the
        body's force, i_X_p[j] the Plücker transform from the parent body's frame to body j's."""
        robot, _ = self._model(root, tip, None)
        if len(f_ext) != robot.nb:
            raise ValueError(
                f"f_ext: expected {robot.nb} wrenches (one per chain body), got {len(f_ext)}")
        columns = []
        for j, body in enumerate(robot.bodies):
            wrench = f_ext[j]
            if not isinstance(wrench, cs.SX):
                wrench = cs.SX(np.asarray(wrench, dtype=float).reshape(-1))
            wrench = cs.reshape(wrench, -1, 1)
            if wrench.shape != (6, 1):
                raise ValueError(f"f_ext[{j}]: expected 6 numbers, got {wrench.numel()}")
            # body j relative to its parent depends on j's own joint only: the poses at q with
            # every other entry zero (CasADi folds the constants), the parent's a number
            joint = next(k for k in robot.joints if k["name"] == body["joint"])
            q_j = cs.SX.zeros(robot.nq)
            q_j[joint["idx_q"]] = q[joint["idx_q"]]
            T_j = self._function(root, tip, None, f"pose:{body['name']}")(q_j)
            if body["parent"] < 0:
                T_p = cs.DM.eye(4)
            else:
                parent = robot.bodies[body["parent"]]["name"]
                T_p = self._function(root, tip, None, f"pose:{parent}")(cs.DM.zeros(robot.nq))
            R = cs.mtimes(T_p[:3, :3].T, T_j[:3, :3])  # body j's axes in the parent's
            r = cs.mtimes(T_p[:3, :3].T, T_j[:3, 3] - T_p[:3, 3])  # body j's origin in the parent's
            # i_X_p^T = [[R, r x R], [0, R]] on [n; f]
            n = cs.mtimes(R, wrench[:3]) + cs.mtimes(_skew(r), cs.mtimes(R, wrench[3:]))
            f = cs.mtimes(R, wrench[3:])
            columns.append(cs.vertcat(f, n))
        return cs.horzcat(*columns)

    # -- dynamics ----------------------------------------------------------------------------
    def get_inverse_dynamics_rnea(self, root, tip, gravity=None, f_ext=None):
        """tau = C(q, q_dot, q_ddot): the inverse dynamics (casadyn's RNEA)."""
        q, q_dot, q_ddot = self._symbols(root, tip, "q", "q_dot", "q_ddot")
        if f_ext is None:
            tau = self._function(root, tip, gravity, "inverse_dynamics")(q, q_dot, q_ddot)
        else:
            F = self._external_forces(root, tip, f_ext, q)
            tau = self._function(root, tip, gravity, "inverse_dynamics_fext")(q, q_dot, q_ddot, F)
        return cs.Function("C", [q, q_dot, q_ddot], [tau], self.func_opts)

    def get_gravity_rnea(self, root, tip, gravity):
        """g = C(q): the joint torques of gravity."""
        (q,) = self._symbols(root, tip, "q")
        g = self._function(root, tip, gravity, "gravity")(q)
        return cs.Function("C", [q], [g], self.func_opts)

    def get_coriolis_rnea(self, root, tip, f_ext=None):
        """c = C(q, q_dot): the Coriolis and centrifugal torques C(q, q_dot) q_dot (no gravity;
        with f_ext, minus the torques of the external forces: urdf2casadi 1.0.0 raises
        NameError there)."""
        q, q_dot = self._symbols(root, tip, "q", "q_dot")
        if f_ext is None:
            c = self._function(root, tip, None, "coriolis")(q, q_dot)
        else:
            F = self._external_forces(root, tip, f_ext, q)
            rnea = self._function(root, tip, None, "inverse_dynamics_fext")
            c = rnea(q, q_dot, cs.SX.zeros(q.numel()), F)
        return cs.Function("C", [q, q_dot], [c], self.func_opts)

    def get_inertia_matrix_crba(self, root, tip):
        """M = M(q): the joint-space inertia matrix (dense, as urdf2casadi's)."""
        (q,) = self._symbols(root, tip, "q")
        M = cs.densify(self._function(root, tip, None, "mass_matrix")(q))
        return cs.Function("M", [q], [M], self.func_opts)

    def _forward_dynamics(self, root, tip, gravity, f_ext, name):
        q, q_dot, tau = self._symbols(root, tip, "q", "q_dot", "tau")
        if f_ext is None:
            q_ddot = self._function(root, tip, gravity, name)(q, q_dot, tau)
        else:
            F = self._external_forces(root, tip, f_ext, q)
            q_ddot = self._function(root, tip, gravity, "forward_dynamics_fext")(q, q_dot, tau, F)
        return cs.Function("q_ddot", [q, q_dot, tau], [q_ddot], self.func_opts)

    def get_forward_dynamics_crba(self, root, tip, gravity=None, f_ext=None):
        """q_ddot = q_ddot(q, q_dot, tau) by CRBA and casadyn's sparse L^T D L solve (with
        f_ext: by ABA; urdf2casadi 1.0.0 raises NameError there)."""
        return self._forward_dynamics(root, tip, gravity, f_ext, "forward_dynamics_crba")

    def get_forward_dynamics_aba(self, root, tip, gravity=None, f_ext=None):
        """q_ddot = q_ddot(q, q_dot, tau) by the articulated-body algorithm (f_ext: urdf2casadi
        1.0.0 raises TypeError there)."""
        return self._forward_dynamics(root, tip, gravity, f_ext, "forward_dynamics")

    # -- kinematics --------------------------------------------------------------------------
    def get_forward_kinematics(self, root, tip):
        """A dict: joint_names, upper, lower, joint_list (get_joint_info), q (the symbol),
        T_fk (the 4 x 4 pose of tip in root: casadyn's pose function), quaternion_fk ([x, y, z,
        w], composed joint by joint as urdf2casadi does, so its sign is urdf2casadi's) and
        dual_quaternion_fk ([real; dual], dual = 1/2 [p, 0] real)."""
        if not isinstance(tip, str):
            raise ValueError("get_forward_kinematics: tip is one link")
        joint_list, names, upper, lower = self.get_joint_info(root, tip)
        (q,) = self._symbols(root, tip, "q")
        T = self._function(root, tip, None, f"pose:{tip}")(q)
        quat = cs.SX(cs.DM([0.0, 0.0, 0.0, 1.0]))
        i = 0
        for joint in joint_list:
            step = _quaternion_rpy(joint.origin.rpy)
            if joint.type in ("revolute", "continuous"):
                axis = np.asarray(joint.axis, dtype=float)
                axis = axis / np.linalg.norm(axis)
                rotation = cs.vertcat(axis * cs.sin(q[i] / 2), cs.cos(q[i] / 2))
                step = _quaternion_product(step, rotation)
            if joint.type in _ACTUATED:
                i += 1
            quat = _quaternion_product(quat, step)
        dual = 0.5 * _quaternion_product(cs.vertcat(T[:3, 3], 0), quat)
        return {
            "joint_names": names,
            "upper": upper,
            "lower": lower,
            "joint_list": joint_list,
            "q": q,
            "quaternion_fk": cs.Function("quaternion_fk", [q], [quat], self.func_opts),
            "dual_quaternion_fk": cs.Function("dual_quaternion_fk", [q], [cs.vertcat(quat, dual)],
                                              self.func_opts),
            "T_fk": cs.Function("T_fk", [q], [T], self.func_opts),
        }

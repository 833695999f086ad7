"""The MJCF reader (casadyn_mjcf_dump's JSON) against MuJoCo's own compiler (mujoco.MjModel)
on every gymnasium model and on tests/models/mjcf/ (meshes in meshes/); then its errors and
warnings, the mesh files' included.

Every number is compared to 1e-9 relative (|a - b| <= 1e-9 (1 + |b|)). Orientations are
compared as rotation matrices (a quaternion's sign is arbitrary), inertias as the full tensor
about the COM in the body frame (the order of principal axes is arbitrary)."""

import json
import os
import pathlib
import re
import subprocess

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")
gymnasium = pytest.importorskip("gymnasium")

ROOT = pathlib.Path(__file__).resolve().parents[2]
DUMP = os.environ.get("CASADYN_MJCF_DUMP", str(ROOT / "build" / "tests" / "casadyn_mjcf_dump"))
MODELS = ROOT / "tests" / "models" / "mjcf"
GYMNASIUM = pathlib.Path(gymnasium.__file__).parent / "envs" / "mujoco" / "assets"
GYMNASIUM_MODELS = [
    "ant", "half_cheetah", "hopper", "humanoid", "humanoidstandup", "inverted_pendulum",
    "inverted_double_pendulum", "point", "pusher", "pusher_v5", "reacher", "swimmer",
    "walker2d", "walker2d_v5",
]
JOINT_TYPES = {"free": int(mujoco.mjtJoint.mjJNT_FREE), "ball": int(mujoco.mjtJoint.mjJNT_BALL),
               "slide": int(mujoco.mjtJoint.mjJNT_SLIDE), "hinge": int(mujoco.mjtJoint.mjJNT_HINGE)}
DOFS = {"free": 6, "ball": 3, "slide": 1, "hinge": 1}


def dump(path, *args):
    result = subprocess.run([DUMP, str(path), *args], capture_output=True, text=True, timeout=60)
    return result


def read(path):
    result = dump(path)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout)


def close(what, ours, theirs):
    ours, theirs = np.asarray(ours, dtype=float), np.asarray(theirs, dtype=float)
    assert ours.shape == theirs.shape, f"{what}: shape {ours.shape} != {theirs.shape}"
    bad = np.abs(ours - theirs) > 1e-9 * (1 + np.abs(theirs))
    assert not bad.any(), f"{what}: ours {ours.tolist()} MuJoCo {theirs.tolist()}"


def rotation(quat):
    matrix = np.zeros(9)
    mujoco.mju_quat2Mat(matrix, np.asarray(quat, dtype=float))
    return matrix.reshape(3, 3)


def tensor(quat, moments):
    r = rotation(quat)
    return r @ np.diag(moments) @ r.T


def compare(path):
    ours = read(path)
    model = mujoco.MjModel.from_xml_path(str(path))
    bodies = ours["bodies"]
    assert len(bodies) + 1 == model.nbody
    close("gravity", ours["gravity"], model.opt.gravity)
    assert ours["is_mjcf"]
    for i, body in enumerate(bodies, start=1):
        b = model.body(i)
        where = f"body {i} '{body['name']}'"
        assert body["name"] == b.name, where
        assert body["parent"] + 1 == model.body_parentid[i], where
        assert body["mocap"] == (model.body_mocapid[i] >= 0), where
        close(f"{where} pos", body["pos"], model.body_pos[i])
        close(f"{where} rotation", rotation(body["quat"]), rotation(model.body_quat[i]))
        close(f"{where} mass", body["mass"], model.body_mass[i])
        close(f"{where} ipos", body["ipos"], model.body_ipos[i])
        close(f"{where} inertia", tensor(body["iquat"], body["inertia"]),
              tensor(model.body_iquat[i], model.body_inertia[i]))
        assert len(body["joints"]) == model.body_jntnum[i], where
        for k, joint in enumerate(body["joints"]):
            j = model.body_jntadr[i] + k
            jw = f"{where} joint {j} '{joint['name']}'"
            assert joint["name"] == model.joint(j).name, jw
            assert JOINT_TYPES[joint["type"]] == model.jnt_type[j], jw
            close(f"{jw} pos", joint["pos"], model.jnt_pos[j])
            close(f"{jw} axis", joint["axis"], model.jnt_axis[j])
            q = model.jnt_qposadr[j]
            if joint["type"] in ("hinge", "slide"):
                close(f"{jw} qpos0", joint["ref"], model.qpos0[q])
                close(f"{jw} qpos_spring", joint["springref"], model.qpos_spring[q])
            elif joint["type"] == "ball":
                close(f"{jw} qpos0", [1, 0, 0, 0], model.qpos0[q:q + 4])
            else:
                close(f"{jw} qpos0", body["pos"] + body["quat"], model.qpos0[q:q + 7])
            close(f"{jw} stiffness", joint["stiffness"], model.jnt_stiffness[j])
            d = model.jnt_dofadr[j]
            n = DOFS[joint["type"]]
            close(f"{jw} damping", [joint["damping"]] * n, model.dof_damping[d:d + n])
            close(f"{jw} armature", [joint["armature"]] * n, model.dof_armature[d:d + n])
            close(f"{jw} frictionloss", [joint["frictionloss"]] * n,
                  model.dof_frictionloss[d:d + n])
            assert joint["limited"] == bool(model.jnt_limited[j]), jw
            close(f"{jw} range", joint["range"], model.jnt_range[j])
        compare_sites(where, body["sites"], model, i)
    compare_sites("the world", ours["world_sites"], model, 0)
    return ours


def compare_sites(where, sites, model, body):
    ids = [s for s in range(model.nsite) if model.site_bodyid[s] == body]
    assert len(sites) == len(ids), where
    for site, s in zip(sites, ids):
        sw = f"{where} site {s} '{site['name']}'"
        assert site["name"] == model.site(s).name, sw
        close(f"{sw} pos", site["pos"], model.site_pos[s])
        close(f"{sw} rotation", rotation(site["quat"]), rotation(model.site_quat[s]))


def test_every_gymnasium_model_is_covered():
    assert sorted(p.stem for p in GYMNASIUM.glob("*.xml")) == sorted(GYMNASIUM_MODELS)


@pytest.mark.parametrize("name", GYMNASIUM_MODELS)
def test_gymnasium(name):
    ours = compare(GYMNASIUM / f"{name}.xml")
    # MuJoCo names a model without one "MuJoCo Model"; the reader leaves it empty
    theirs = mujoco.MjModel.from_xml_path(str(GYMNASIUM / f"{name}.xml")).names.split(b"\0")[0]
    assert ours["name"] == ("" if theirs == b"MuJoCo Model" else theirs.decode())


@pytest.mark.parametrize("path", sorted(MODELS.glob("*.xml")), ids=lambda p: p.stem)
def test_model(path):
    compare(path)


def test_include_files():
    ours = read(MODELS / "include_main.xml")
    files = [pathlib.Path(f).resolve() for f in ours["files"]]
    expected = ["include_main.xml", "include/options.xml", "include/classes.xml",
                "include/arm.xml", "include/more/forearm.xml"]
    assert files == [(MODELS / f).resolve() for f in expected]


def test_mesh_files():
    # the mesh files are listed (they are hashed into the cache key), each once
    ours = read(MODELS / "mesh_inertia.xml")
    files = [pathlib.Path(f).resolve() for f in ours["files"]]
    assert files == [(MODELS / f).resolve() for f in
                     ["mesh_inertia.xml", "meshes/box.stl", "meshes/lshape.stl",
                      "meshes/lshape.obj", "meshes/tetra.obj"]]


def test_mesh_read_only_where_needed(tmp_path):
    # a mesh whose geom's mass does not count (an <inertial>, a group outside
    # inertiagrouprange) is not read: a missing file is no error here (MuJoCo reads every mesh)
    path = tmp_path / "unread.xml"
    path.write_text(wrap('<body><joint/><inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>'
                         '<geom type="mesh" mesh="m"/></body><body><joint/><geom size="1"/>'
                         '<geom type="mesh" mesh="m" group="3"/></body>',
                         '<compiler inertiagrouprange="0 2"/>'
                         '<asset><mesh name="m" file="missing.stl"/></asset>'))
    ours = read(path)
    assert len(ours["bodies"]) == 2
    # References: the closed forms (the <inertial>: 1 kg, diag(1, 1, 1); the sphere of radius
    # 1 at MuJoCo's default density 1000: m = 4000 pi / 3, I = 2/5 m r^2), and MuJoCo on the
    # same model without the meshes, which count for nothing here
    sphere = 4000 * np.pi / 3
    close("masses", [b["mass"] for b in ours["bodies"]], [1.0, sphere])
    close("inertial", tensor(ours["bodies"][0]["iquat"], ours["bodies"][0]["inertia"]), np.eye(3))
    close("sphere", tensor(ours["bodies"][1]["iquat"], ours["bodies"][1]["inertia"]),
          0.4 * sphere * np.eye(3))
    without = tmp_path / "without.xml"
    without.write_text(wrap('<body><joint/><inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>'
                            '</body><body><joint/><geom size="1"/></body>'))
    model = mujoco.MjModel.from_xml_path(str(without))
    for i, body in enumerate(ours["bodies"], start=1):
        close(f"body {i} mass", body["mass"], model.body_mass[i])
        close(f"body {i} ipos", body["ipos"], model.body_ipos[i])
        close(f"body {i} inertia", tensor(body["iquat"], body["inertia"]),
              tensor(model.body_iquat[i], model.body_inertia[i]))


def binary_stl(triangles):
    import struct
    data = b"binary STL".ljust(80, b" ") + struct.pack("<I", len(triangles))
    for t in triangles:
        data += struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *p) for p in t) + b"\0\0"
    return data


TETRA = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TETRA_FACES = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
ASCII_STL = "solid t\n" + "".join(
    "facet normal 0 0 0\nouter loop\n" + "".join(f"vertex {x} {y} {z}\n" for x, y, z in
                                                 (TETRA[i] for i in f)) + "endloop\nendfacet\n"
    for f in TETRA_FACES) + "endsolid t\n"
MESH_FILES = {
    # name: file contents, expected in the message
    "ascii.stl": (ASCII_STL, r"it looks like ASCII STL, which MuJoCo does not read"),
    "short.stl": (b"\0" * 40, r"invalid header in STL file"),
    "truncated.stl": (binary_stl([[TETRA[i] for i in f] for f in TETRA_FACES])[:-10],
                      r"STL file has wrong size: 4 triangles take 284 bytes, the file has 274"),
    "empty.stl": (b"", r"the STL file is empty"),
    "flat.stl": (binary_stl([[(0, 0, 0), (1, 0, 0), (0, 1, 0)], [(0, 0, 0), (0, 1, 0), (1, 1, 0)]]),
                 r"mesh has coplanar vertices, cannot compute convex hull"),
    "index.obj": ("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 9\n",
                  r"in face 3, vertex index 8 does not exist"),
    "few.obj": ("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", r"at least 4 vertices required"),
    "mesh.ply": ("ply\n", r"no decoder found for mesh file"),
}


@pytest.mark.parametrize("name", sorted(MESH_FILES))
def test_mesh_file_error(tmp_path, name):
    contents, pattern = MESH_FILES[name]
    (tmp_path / name).write_bytes(contents.encode() if isinstance(contents, str) else contents)
    path = tmp_path / "model.xml"
    path.write_text(wrap('<body><joint/><geom type="mesh" mesh="m"/></body>',
                         f'<asset>\n\n<mesh name="m" file="{name}"/></asset>\n'))
    with pytest.raises(ValueError):
        mujoco.MjModel.from_xml_path(str(path))
    result = dump(path)
    assert result.returncode == 1, result.stdout
    message = result.stderr.strip()
    assert message.startswith(f"{path}:4: error: mesh 'm': file '{tmp_path / name}': "), message
    assert re.search(pattern, message), message


def test_mesh_file_missing(tmp_path):
    path = tmp_path / "model.xml"
    path.write_text(wrap('<body><joint/><geom type="mesh" mesh="m"/></body>',
                         '<compiler meshdir="parts"/>\n<asset>\n<mesh name="m" file="gone.stl"/>'
                         '</asset>\n'))
    with pytest.raises(ValueError):
        mujoco.MjModel.from_xml_path(str(path))
    result = dump(path)
    assert result.returncode == 1
    assert result.stderr.startswith(f"{path}:4: error: mesh 'm': '{tmp_path}/parts/gone.stl': "
                                    "file not found"), result.stderr


# ---------------------------------------------------------------- errors and warnings

def wrap(body, head=""):
    return f"<mujoco>\n{head}<worldbody>\n{body}\n</worldbody>\n</mujoco>\n"


MOVING = '<joint/><geom size="0.1"/>'
TETRA_ASSET = '<asset><mesh name="m" vertex="0 0 0 1 0 0 0 1 0 0 0 1"/></asset>\n'
ERRORS = [
    # name, text, line, expected in the message
    ("joint_type", wrap(f'<body>\n<joint type="screw"/><geom size="1"/></body>'), 4,
     r"<joint> in <body>: attribute 'type': invalid keyword 'screw'"),
    ("geom_type", wrap('<body>\n<geom type="torus" size="1"/></body>'), 4,
     r"<geom> in <body>: attribute 'type': invalid keyword 'torus'"),
    ("number", wrap('<body name="b" pos="1 x 3">' + MOVING + '</body>'), 3,
     r"body 'b': attribute 'pos': 'x' is not a number"),
    ("count", wrap('<body name="b" pos="1 2">' + MOVING + '</body>'), 3,
     r"body 'b': attribute 'pos': expected 3 numbers, got 2"),
    ("nan", wrap('<body>\n<geom size="nan"/></body>'), 4, r"<geom> in <body>: attribute 'size'"),
    ("zero_mass", wrap('<body name="b">\n<joint/></body>'), 3,
     r"body 'b': mass and inertia of moving bodies must be larger than mjMINVAL"),
    ("triangle", wrap('<body name="b"><joint/>\n'
                      '<inertial pos="0 0 0" mass="1" diaginertia="1 1 3"/></body>'), 3,
     r"body 'b': inertia must satisfy A \+ B >= C"),
    ("replicate", wrap('<replicate count="2">\n<body/></replicate>'), 3,
     r"<replicate> in the world body: <replicate> is not supported"),
    ("composite", wrap('<body name="b">\n<composite type="grid" count="2 2 1"/></body>'), 4,
     r"<composite> in body 'b': <composite> is not supported"),
    ("attach", wrap('<body name="b">\n<attach model="m" prefix="p"/></body>'), 4,
     r"<attach> in body 'b': <attach> is not supported"),
    ("unknown_element", wrap('<body name="b">' + MOVING + '\n<gizmo/></body>'), 4,
     r"<gizmo> in body 'b': unrecognized element"),
    ("unknown_attribute", wrap('<body name="b" colour="red">' + MOVING + '</body>'), 3,
     r"body 'b': unrecognized attribute 'colour'"),
    ("free_not_top", wrap('<body name="a">' + MOVING + '<body name="b">\n<freejoint/>'
                          '<geom size="1"/></body></body>'), 4,
     r"body 'b': a free joint can only be used on top level"),
    ("duplicate_body", wrap('<body name="a">' + MOVING + '</body>\n<body name="a"/>'), 4,
     r"body 'a': repeated body name 'a' \(the first is at .*:3\)"),
    ("duplicate_joint", wrap('<body><joint name="j"/>\n<joint name="j"/><geom size="1"/></body>'),
     4, r"joint 'j' in <body>: repeated joint name 'j'"),
    ("ball_rotation", wrap('<body name="b"><joint type="ball"/>\n<joint/><geom size="1"/></body>'),
     4, r"body 'b': a ball joint followed by a rotation"),
    ("seven_dofs", wrap('<body name="b">\n<joint type="ball"/>' + '<joint type="slide"/>' * 4 +
                        '<geom size="1"/></body>'), 3, r"body 'b': more than 6 dofs"),
    ("plane_moving", wrap('<body>' + MOVING + '\n<geom type="plane" size="1 1 1"/></body>'), 4,
     r"<geom> in <body>: plane geoms are only allowed in static bodies"),
    ("mesh_shellinertia", wrap('<body>\n<joint/><geom type="mesh" mesh="m" shellinertia="true"/>'
                               '</body>', TETRA_ASSET), 5,
     r"<geom> in <body>: for mesh geoms, inertia should be specified in the mesh asset"),
    ("mesh_builtin", wrap('<body><joint/><geom type="mesh" mesh="m"/></body>',
                          '<asset>\n<mesh name="m" builtin="sphere" params="2"/></asset>\n'), 3,
     r"mesh 'm': builtin meshes are not supported"),
    ("mesh_repeated", wrap(MOVING, '<asset><mesh name="m" file="a.stl"/>\n<mesh name="m" '
                                   'file="b.stl"/></asset>\n'), 3,
     r"mesh 'm': repeated mesh name 'm'"),
    ("mesh_maxhullvert", wrap(MOVING, '<asset>\n<mesh name="m" maxhullvert="3" '
                                      'vertex="0 0 0 1 0 0 0 1 0 0 0 1"/></asset>\n'), 3,
     r"mesh 'm': maxhullvert must be larger than 3"),
    ("mesh_volume", wrap('<body><joint/><geom type="mesh" mesh="m"/></body>',
                         '<asset>\n<mesh name="m" inertia="exact" vertex="0 0 0 1 0 0 0 1 0 0 0 1" '
                         'face="0 1 2 0 3 1 0 2 3 1 3 2"/></asset>\n'), 3,
     r"mesh 'm': mesh volume is negative \(misoriented triangles\)"),
    ("mesh_orientation", wrap('<body><joint/><geom type="mesh" mesh="m"/></body>',
                              '<asset>\n<mesh name="m" inertia="exact" vertex="0 0 0 1 0 0 0 1 0 '
                              '0 0 1" face="0 1 2 0 3 1 0 2 3 1 2 3"/></asset>\n'), 3,
     r"mesh 'm': faces have inconsistent orientation: check the faces containing the "
     r"vertices 2 and 3"),
    ("mesh_coplanar", wrap('<body><joint/><geom type="mesh" mesh="m"/></body>',
                           '<asset>\n<mesh name="m" vertex="0 0 0 1 0 0 0 1 0 1 1 0"/></asset>\n'), 3,
     r"mesh 'm': mesh has coplanar vertices, cannot compute convex hull"),
    ("two_orientations", wrap('<body quat="1 0 0 0" euler="0 0 1">' + MOVING + '</body>'), 3,
     r"<body>: multiple orientation specifiers are not allowed \(quat, euler\)"),
    ("coordinate_global", wrap("", '<compiler coordinate="global"/>\n'), 2,
     r"<compiler>: coordinate='global' is not supported"),
    ("fusestatic", wrap("", '<compiler fusestatic="true"/>\n'), 2,
     r"<compiler>: fusestatic='true' is not supported"),
    ("unknown_class", wrap('<body>\n<geom class="nope" size="1"/></body>'), 4,
     r"<geom> in <body>: unknown default class name 'nope'"),
    ("world_joint", wrap('<joint/>'), 3, r"<joint> in the world body: the world body cannot have"),
    ("autolimits", wrap('<body>\n<joint range="0 1"/><geom size="1"/></body>',
                        '<compiler autolimits="false"/>\n'), 5,
     r"<joint> in <body>: has 'range' but not 'limited'"),
    ("range_order", wrap('<body>\n<joint range="1 0" limited="true"/><geom size="1"/></body>'), 4,
     r"<joint> in <body>: range\[0\] should be smaller than range\[1\]"),
    ("geom_size", wrap('<body>\n<geom type="box" size="1 1"/></body>'), 4,
     r"<geom> in <body>: size\[2\] must be positive"),
    ("mocap_joint", wrap('<body name="m" mocap="true">' + MOVING + '</body>'), 3,
     r"body 'm': a mocap body must be a child of the world"),
    ("damping_polynomial", wrap('<body>\n<joint damping="1 2"/><geom size="1"/></body>'), 4,
     r"<joint> in <body>: nonlinear stiffness or damping"),
    ("flex", "<mujoco>\n<deformable>\n<flex name='f' body='world' vertex='0 0 0'/>"
             "</deformable>\n</mujoco>\n", 3, r"flex 'f': <flex> is not supported"),
]


@pytest.mark.parametrize("name,text,line,pattern", ERRORS, ids=[e[0] for e in ERRORS])
def test_error(tmp_path, name, text, line, pattern):
    path = tmp_path / f"{name}.xml"
    path.write_text(text)
    with pytest.raises(ValueError):  # MuJoCo refuses these too (except what is not supported)
        if name in ("mesh_builtin", "damping_polynomial", "fusestatic", "replicate",
                    "composite", "attach", "flex"):
            raise ValueError("not supported here")
        mujoco.MjModel.from_xml_path(str(path))
    result = dump(path)
    assert result.returncode == 1, result.stdout
    message = result.stderr.strip()
    assert message.startswith(f"{path}:{line}: error: "), message
    assert re.search(pattern, message), message


def test_include_errors(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "missing.xml").write_text('<mujoco>\n<include file="nope.xml"/>\n</mujoco>\n')
    result = dump(tmp_path / "missing.xml")
    assert result.returncode == 1
    assert re.match(rf"{tmp_path}/missing.xml:2: error: <include>: file 'nope.xml' not found",
                    result.stderr), result.stderr
    (tmp_path / "a.xml").write_text('<mujoco>\n<include file="sub/b.xml"/>\n</mujoco>\n')
    (tmp_path / "sub" / "b.xml").write_text('<mujoco>\n\n<include file="../a.xml"/>\n</mujoco>\n')
    result = dump(tmp_path / "a.xml")
    assert result.returncode == 1
    assert re.match(rf"{tmp_path}/sub/b.xml:3: error: <include>: file '../a.xml' is already "
                    "included", result.stderr), result.stderr
    # an error in an included file points at that file
    (tmp_path / "c.xml").write_text('<mujoco>\n<worldbody><include file="sub/d.xml"/>'
                                    '</worldbody>\n</mujoco>\n')
    (tmp_path / "sub" / "d.xml").write_text('<mujoco>\n<body>\n\n<joint type="x"/></body>\n'
                                            '</mujoco>\n')
    result = dump(tmp_path / "c.xml")
    assert re.match(rf"{tmp_path}/sub/d.xml:4: error: <joint> in <body>: attribute 'type'",
                    result.stderr), result.stderr


def test_deep_nesting(tmp_path):
    path = tmp_path / "deep.xml"
    path.write_text("<mujoco><worldbody>" + "<body>" * 3000 + "</body>" * 3000 +
                    "</worldbody></mujoco>")
    result = dump(path)
    assert result.returncode == 1
    assert "error: " in result.stderr


WARNED = """<mujoco>
<option density="1.2"/>
<worldbody>
<body name="b">
<joint name="j" frictionloss="0.1"/>
<geom size="0.1"/>
<site name="s"/>
</body>
</worldbody>
<tendon>
<fixed name="t"><joint joint="j" coef="1"/></fixed>
</tendon>
<actuator>
<motor joint="j"/>
</actuator>
<equality>
<joint joint1="j"/>
</equality>
<contact>
<exclude body1="world" body2="b"/>
</contact>
</mujoco>
"""


def test_warnings(tmp_path):
    path = tmp_path / "warned.xml"
    path.write_text(WARNED)
    mujoco.MjModel.from_xml_path(str(path))
    ours = read(path)
    expected = [
        (2, "fluid forces"), (5, "frictionloss"), (11, "tendons are not modelled"),
        (14, "actuators are not modelled"), (17, "equality constraints are not modelled"),
        (20, "contact pairs and excludes are not modelled"),
    ]
    assert len(ours["warnings"]) == len(expected), ours["warnings"]
    for warning, (line, text) in zip(ours["warnings"], expected):
        assert warning.startswith(f"{path}:{line}: warning: "), warning
        assert text in warning, warning
    strict = dump(path, "--strict")
    assert strict.returncode == 1
    assert strict.stderr.startswith(f"{path}:2: error: "), strict.stderr


def test_not_mjcf(tmp_path):
    path = tmp_path / "robot.urdf"
    path.write_text('<robot name="r"><link name="a"/></robot>')
    result = dump(path)
    assert result.returncode == 1
    assert "root element is <robot>, expected <mujoco>" in result.stderr

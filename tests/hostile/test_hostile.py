"""The command line on hostile input (issue 5, item 3): every run ends within seconds with a
message on stderr and exit status 1 (bad input) or 2 (bad usage), never a signal or a hang.

Run with the project's Python: .venv/bin/python -m pytest tests/hostile
The binary is $CASADYN_BIN (tests/conftest.py's `casadyn` fixture; default build/casadyn).
"""
import json
import os
import random
import subprocess

import numpy as np
import pytest

from oracles import crosscheck as peers  # tests/oracles/crosscheck.py
from urdf_chains import write_chain

TIMEOUT = 20  # seconds; a hang fails the test (subprocess.TimeoutExpired)
CHAIN_LINKS = 20000


@pytest.fixture(scope="module")
def run(casadyn):
    """casadyn on bytes, within TIMEOUT."""
    def run(*args, stdin=b"", timeout=TIMEOUT):
        return casadyn(*args, stdin=stdin, timeout=timeout, text=False)
    return run


@pytest.fixture(scope="module")
def single(models):
    """One revolute joint: nq = nv = 1."""
    return str(models.single_link)


def assert_fails(r, status=1, message=None):
    """Exit `status` (not a signal: those are negative), a message on stderr."""
    stderr = r.stderr.decode(errors="replace")
    assert r.returncode == status, f"exit {r.returncode}, stderr: {stderr[-2000:]}"
    assert stderr.strip(), "no message on stderr"
    if message is not None:
        assert message in stderr, stderr[-2000:]
    return stderr


def samples(*lines):
    return "".join(line + "\n" for line in lines).encode()


def good_sample(n=6):
    return json.dumps({"q": [0.1] * n, "v": [0.2] * n, "a": [0.3] * n})


# --- URDF files ----------------------------------------------------------------------------

@pytest.fixture(scope="module")
def long_chain(tmp_path_factory):
    """A chain of CHAIN_LINKS links and CHAIN_LINKS - 1 revolute joints, each link 1 kg."""
    return write_chain(tmp_path_factory.mktemp("chain") / "chain.urdf", CHAIN_LINKS, "long_chain")


def test_long_chain_info(long_chain, run):
    r = run("info", long_chain)
    assert r.returncode == 0, r.stderr.decode()[-2000:]
    assert f"nq = {CHAIN_LINKS - 1}".encode() in r.stdout
    r = run("info", long_chain, "--json")
    assert r.returncode == 0, r.stderr.decode()[-2000:]
    assert json.loads(r.stdout)["nv"] == CHAIN_LINKS - 1


@pytest.mark.parametrize("function,inputs", [
    ("inverse_dynamics", ("q", "v", "a")),
    ("forward_dynamics", ("q", "v", "tau")),
    ("gravity", ("q",)),
    ("pose_l19999", ("q",)),
])
def test_long_chain_eval(long_chain, function, inputs, run):
    n = CHAIN_LINKS - 1
    sample = json.dumps({name: [0.001] * n for name in inputs})
    r = run("eval", long_chain, "--function", function, stdin=samples(sample, sample))
    assert r.returncode == 0, r.stderr.decode()[-2000:]
    outputs = [json.loads(line) for line in r.stdout.splitlines()]
    assert len(outputs) == 2 and outputs[0] == outputs[1]
    # References: the chain's closed forms at q = 0.001 everywhere (write_chain: joint i turns
    # link i by 0.001 about y, 0.01 above link i - 1's origin; 1 kg at each link's origin):
    # link k's angle 0.001 k, its origin p_k = sum_{j<k} 0.01 (sin 0.001 j, 0, cos 0.001 j);
    # joint i's gravity torque -9.81 sum_{k>=i} (x_k - x_i). Dynamics: FD and ID invert each
    # other (the residual ID(FD(tau)) - tau is sensitive to any error of FD, M being large).
    theta = 0.001 * np.arange(CHAIN_LINKS)
    x = np.concatenate([[0.0], np.cumsum(0.01 * np.sin(theta[:-1]))])
    z = np.concatenate([[0.0], np.cumsum(0.01 * np.cos(theta[:-1]))])
    gravity = (-9.81 * (np.cumsum(x[::-1])[::-1] - (CHAIN_LINKS - np.arange(CHAIN_LINKS)) * x))[1:]
    out = outputs[0]

    def other(name, **inputs):
        line = json.dumps({k: np.asarray(v).tolist() for k, v in inputs.items()})
        r = run("eval", long_chain, "--function", name, stdin=samples(line))
        assert r.returncode == 0, r.stderr.decode()[-2000:]
        return json.loads(r.stdout)

    q = np.full(n, 0.001)
    if function == "gravity":
        np.testing.assert_allclose(out["g"], gravity, rtol=0, atol=1e-12 * np.max(np.abs(gravity)))
        at_rest = other("inverse_dynamics", q=q, v=np.zeros(n), a=np.zeros(n))["tau"]
        np.testing.assert_allclose(at_rest, gravity, rtol=0, atol=1e-12 * np.max(np.abs(gravity)))
    elif function == "pose_l19999":
        t = theta[-1]
        T = [[np.cos(t), 0, np.sin(t), x[-1]], [0, 1, 0, 0], [-np.sin(t), 0, np.cos(t), z[-1]],
             [0, 0, 0, 1]]
        np.testing.assert_allclose(out["T"], T, rtol=0, atol=1e-10)
    elif function == "inverse_dynamics":  # FD(ID(a)) = a, a = 0.001
        a = other("forward_dynamics", q=q, v=q, tau=out["tau"])["a"]
        np.testing.assert_allclose(a, q, rtol=0, atol=2e-5)
    else:  # ID(FD(tau)) = tau, tau = 0.001
        tau = other("inverse_dynamics", q=q, v=q, a=out["a"])["tau"]
        np.testing.assert_allclose(tau, q, rtol=0, atol=5e-6)


def test_long_chain_eval_bad_length(long_chain, run):
    r = run("eval", long_chain, "--function", "gravity", stdin=samples('{"q": [0]}'))
    assert_fails(r, 1, f"stdin:1: error: input 'q' has 1 entries, expected {CHAIN_LINKS - 1}")


def test_entity_expansion(tmp_path, run):
    # "Billion laughs": tinyxml2 does not expand DTD entities; the file must not blow up.
    lol = ['<?xml version="1.0"?>', '<!DOCTYPE lolz [', '<!ENTITY lol "lol">']
    for i in range(1, 10):
        lol.append(f'<!ENTITY lol{i} "' + f"&lol{i - 1};" * 10 + '">')
    lol[-9] = lol[-9].replace("&lol0;", "&lol;")
    lol += [']>', '<robot name="&lol9;"><link name="&lol9;"/></robot>']
    path = tmp_path / "lol.urdf"
    path.write_text("\n".join(lol))
    r = run("info", path)
    # Either refused as input, or read with the entity text left as it is: never expanded.
    if r.returncode == 0:
        assert len(r.stdout) < 100000
    else:
        assert_fails(r, 1, str(path))


def test_external_entity_is_not_read(tmp_path, run):
    secret = tmp_path / "secret.txt"
    secret.write_text("SECRET-CONTENT")
    path = tmp_path / "xxe.urdf"
    path.write_text(f'<?xml version="1.0"?><!DOCTYPE r [<!ENTITY x SYSTEM "file://{secret}">]>'
                    '<robot name="&x;"><link name="a"/></robot>')
    r = run("info", path)
    assert b"SECRET-CONTENT" not in r.stdout + r.stderr
    assert r.returncode in (0, 1)


def test_random_bytes_64mb(tmp_path, run):
    path = tmp_path / "random.urdf"
    path.write_bytes(random.Random(5).randbytes(64 << 20))
    assert_fails(run("info", path), 1, f"{path}:")


@pytest.mark.parametrize("content", [
    b"\x00" * 1000,
    b"\xff\xfe<\x00r\x00o\x00b\x00o\x00t\x00>\x00",  # UTF-16
    b"<robot name='r'>\x00<link name='a'/></robot>",
    b"\x7fELF\x02\x01\x01" + bytes(range(256)) * 16,
    b"<robot name='\xc3\x28'><link name='\xff\xfe'/></robot>",  # invalid UTF-8
    b"<" * 100000,
    b"<a>" * 100000,  # nesting beyond tinyxml2's depth limit
    b"",
])
def test_binary_junk(tmp_path, content, run):
    path = tmp_path / "junk.urdf"
    path.write_bytes(content)
    r = run("info", path)
    if r.returncode == 0:  # only the invalid-UTF-8 names are a robot (names are bytes)
        assert content.startswith(b"<robot name='\xc3")
    else:
        assert_fails(r, 1, f"{path}")


def test_directory(tmp_path, run):
    assert_fails(run("info", tmp_path), 1, f"{tmp_path}: error: is a directory")
    assert_fails(run("eval", tmp_path, "--function", "gravity"), 1, "is a directory")


def test_missing_file(tmp_path, run):
    missing = tmp_path / "missing.urdf"
    assert_fails(run("info", missing), 1, f"{missing}: error: file not found")
    assert_fails(run("eval", missing, "--function", "gravity"), 1, "file not found")


@pytest.mark.skipif(os.geteuid() == 0, reason="root reads any file")
def test_unreadable_file(tmp_path, run):
    path = tmp_path / "locked.urdf"
    path.write_text("<robot/>")
    path.chmod(0)
    assert_fails(run("info", path), 1, f"{path}: error: cannot open")


def test_dev_null_is_no_urdf(run):
    assert_fails(run("info", "/dev/null"), 1, "/dev/null")


def test_fifo_without_writer_is_refused(tmp_path, run):
    """No hang: casadyn waits 10 s for data on a pipe, then refuses it."""
    fifo = tmp_path / "robot.urdf"
    os.mkfifo(fifo)
    assert_fails(run("info", fifo, timeout=30), 1, f"{fifo}: error: not a regular file")


def test_fifo_with_a_writer_is_read(tmp_path, casadyn_bin, single):
    """A pipe with a writer (`casadyn info <(xacro robot.xacro)`) is a URDF like a file."""
    fifo = tmp_path / "robot.urdf"
    os.mkfifo(fifo)
    reader = subprocess.Popen([str(casadyn_bin), "info", str(fifo)], stdout=subprocess.PIPE,
                              stderr=subprocess.PIPE, text=True)
    with open(fifo, "w") as writer:
        writer.write(open(single).read())
    out, err = reader.communicate(timeout=TIMEOUT)
    assert reader.returncode == 0, err
    assert "nq = 1, nv = 1" in out and "single_link" in out  # the file's robot, read whole


@pytest.mark.parametrize("args", [
    (),
    ("info",),
    ("eval", "UR5"),
    ("eval", "UR5", "--function"),
    ("frobnicate", "UR5"),
    ("info", "UR5", "--no-such-option"),
    ("eval", "UR5", "--function", "inverse_dynamics", "--gravity", "0", "0"),
    ("eval", "UR5", "--function", "inverse_dynamics", "--gravity", "x", "y", "z"),
    ("eval", "UR5", "--function", "no_such_function"),
])
def test_bad_usage(args, run, ur5):
    assert_fails(run(*(ur5 if a == "UR5" else a for a in args)), 2)


# --- eval streams --------------------------------------------------------------------------

BAD_SAMPLES = [
    ('{"q": [0, 0], "v": [0, 0, 0, 0, 0, 0], "a": [0, 0, 0, 0, 0, 0]}',
     "input 'q' has 2 entries, expected 6"),
    ('{"q": [0, 0, 0, 0, 0, 0, 0], "v": [0, 0, 0, 0, 0, 0], "a": [0, 0, 0, 0, 0, 0]}',
     "input 'q' has 7 entries, expected 6"),
    ('{"q": "000000", "v": [0, 0, 0, 0, 0, 0], "a": [0, 0, 0, 0, 0, 0]}',
     "input 'q' is not a list"),
    ('{"q": [0, 0, 0, 0, 0, "0"], "v": [0, 0, 0, 0, 0, 0], "a": [0, 0, 0, 0, 0, 0]}',
     "entry 5 of 'q' is not a number"),
    ('{"q": [0, 0, 0, 0, 0, null], "v": [0, 0, 0, 0, 0, 0], "a": [0, 0, 0, 0, 0, 0]}',
     "entry 5 of 'q' is not a number"),
    ('{"q": [0, 0, 0, 0, 0, true], "v": [0, 0, 0, 0, 0, 0], "a": [0, 0, 0, 0, 0, 0]}',
     "entry 5 of 'q' is not a number"),
    ('{"q": [0, 0, 0, 0, 0, 1e999], "v": [0, 0, 0, 0, 0, 0], "a": [0, 0, 0, 0, 0, 0]}',
     "non-finite number"),
    ('{"q": [0, 0, 0, 0, 0, -1e999], "v": [0, 0, 0, 0, 0, 0], "a": [0, 0, 0, 0, 0, 0]}',
     "non-finite number"),
    ('{"q": [0, 0, 0, 0, 0, NaN], "v": [0, 0, 0, 0, 0, 0], "a": [0, 0, 0, 0, 0, 0]}',
     "broken JSON"),
    ('{"q": [0, 0, 0, 0, 0, Infinity], "v": [0, 0, 0, 0, 0, 0], "a": [0, 0, 0, 0, 0, 0]}',
     "broken JSON"),
    ('{"q": [0, 0, 0, 0, 0, 0], "v": [0, 0, 0, 0, 0, 0]', "broken JSON"),
    ('{"q": [0, 0, 0, 0, 0, 0], "v": [0, 0, 0, 0, 0, 0]}', "missing input 'a'"),
    ('{"q": [0, 0, 0, 0, 0, 0], "v": [0, 0, 0, 0, 0, 0], "a": [0, 0, 0, 0, 0, 0], "x": 1}',
     "unknown input 'x'"),
    ('[0, 0, 0]', "a sample must be a JSON object"),
    ('"q"', "a sample must be a JSON object"),
    ('\x00\x01\x02\xff', "broken JSON"),
    ('{"q": [0, 0, 0, 0, 0, 0], "q": [1, 1, 1, 1, 1, 1], "v": [0, 0, 0, 0, 0, 0]}',
     "missing input 'a'"),
]


@pytest.mark.parametrize("bad,message", BAD_SAMPLES)
def test_bad_sample_after_good_ones(bad, message, run, ur5):
    # docs/design.md: the bad sample's line number; the samples before it are answered.
    stdin = samples(good_sample(), "", good_sample(), bad, good_sample()) \
        if "\x00" not in bad else samples(good_sample(), "", good_sample()) + bad.encode("latin-1") + b"\n"
    r = run("eval", ur5, "--function", "inverse_dynamics", stdin=stdin)
    assert_fails(r, 1, f"stdin:4: error: {message}")
    assert len(r.stdout.splitlines()) == 2


@pytest.mark.parametrize("depth", [1000, 100000, 3000000])
def test_deeply_nested_json(depth, run, single):
    # nlohmann's parser is iterative; the message must not serialise the nesting back.
    nested = "[" * depth + "]" * depth
    r = run("eval", single, "--function", "gravity", stdin=samples(f'{{"q": [{nested}]}}'))
    stderr = assert_fails(r, 1, "stdin:1: error: entry 0 of 'q' is not a number")
    assert len(stderr) < 1000
    r = run("eval", single, "--function", "gravity", stdin=samples(nested))
    assert_fails(r, 1, "stdin:1: error: a sample must be a JSON object")
    r = run("eval", single, "--function", "gravity", stdin=samples("[" * depth))
    assert_fails(r, 1, "stdin:1: error: broken JSON")


def test_very_long_lines(run, single):
    # 50 MB of digits in one number, and a sample padded to 50 MB with spaces
    r = run("eval", single, "--function", "gravity",
            stdin=samples('{"q": [' + "1" * (50 << 20) + "]}"))
    assert_fails(r, 1, "stdin:1: error: non-finite number")
    r = run("eval", single, "--function", "gravity",
            stdin=samples('{"q": [0.5]' + " " * (50 << 20) + "}", '{"q": "x"}'))
    assert_fails(r, 1, "stdin:2: error: input 'q' is not a list")
    assert len(r.stdout.splitlines()) == 1
    r = run("eval", single, "--function", "gravity",
            stdin=samples('{"' + "k" * (1 << 20) + '": [0.5]}'))
    stderr = assert_fails(r, 1, "stdin:1: error: unknown input")
    assert len(stderr) < 10000


def test_many_samples_stream(run, ur5):
    stdin = samples(*[good_sample()] * 20000)
    r = run("eval", ur5, "--function", "inverse_dynamics", stdin=stdin)
    assert r.returncode == 0, r.stderr.decode()[-2000:]
    lines = r.stdout.splitlines()
    assert len(lines) == 20000
    # every answer is the one of the same sample alone, and that one is Pinocchio's rnea
    assert len(set(lines)) == 1
    alone = run("eval", ur5, "--function", "inverse_dynamics", stdin=samples(good_sample()))
    assert alone.stdout.splitlines() == lines[:1]
    pr = peers.PinocchioRobot(peers.robot_by_name("ur5_mod"))
    tau = np.array(json.loads(lines[0])["tau"])
    want = pr.evaluate("inverse_dynamics", {k: np.array(v) for k, v in
                                            json.loads(good_sample()).items()})
    np.testing.assert_allclose(tau, want, rtol=0, atol=1e-9 * (1 + np.max(np.abs(want))))


def test_binary_stdin(run, ur5):
    stdin = random.Random(3).randbytes(1 << 20)
    r = run("eval", ur5, "--function", "inverse_dynamics", stdin=stdin)
    assert_fails(r, 1, "error: ")


NEGATIVE_INERTIA = """<robot name="r">
<link name="base"/>
<link name="n"><inertial><mass value="1"/>
  <inertia ixx="-1" ixy="0" ixz="0" iyy="-1" iyz="0" izz="-1"/></inertial></link>
<joint name="jn" type="continuous"><parent link="base"/><child link="n"/><axis xyz="0 0 1"/></joint>
<link name="c"><inertial><mass value="1"/>
  <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial></link>
<joint name="jc" type="continuous"><parent link="n"/><child link="c"/></joint>
</robot>
"""


def test_numeric_error_is_a_bad_sample(tmp_path, run):
    # A sample at which forward dynamics is singular (an unphysical inertia: only a warning
    # when read, a non-positive pivot when used): the joint or dof is named, exit 1, and the
    # samples before it are answered.
    urdf = tmp_path / "negative_inertia.urdf"
    urdf.write_text(NEGATIVE_INERTIA)
    zero = json.dumps({"q": [0, 0], "v": [0, 0], "tau": [0, 0]})
    r = run("eval", urdf, "--function", "forward_dynamics", stdin=samples(zero))
    assert_fails(r, 1, "stdin:1: error: articulated inertia is singular at joint 'jn'")
    r = run("eval", urdf, "--function", "forward_dynamics_crba", stdin=samples(zero))
    assert_fails(r, 1, "stdin:1: error: mass matrix is not positive definite at dof 0")
    # The other functions still answer (M is not positive definite, but it is M).
    r = run("eval", urdf, "--function", "mass_matrix", stdin=samples('{"q": [0, 0]}'))
    assert r.returncode == 0, r.stderr.decode()[-2000:]
    assert json.loads(r.stdout)["M"][1] == [0.0, 0.1]


def test_wrong_number_of_wrenches_is_a_bad_sample(run, ur5):
    r = run("eval", ur5, "--function", "forward_dynamics_fext",
            stdin=samples(json.dumps({"q": [0] * 6, "v": [0] * 6, "tau": [0] * 6,
                                      "f_ext": [[0] * 6] * 7})))
    assert_fails(r, 1, "stdin:1: error: input 'f_ext' has 7 wrenches")


def test_stdout_closed_early(ur5, casadyn_bin):
    # A consumer that stops reading (head -1): no crash on SIGPIPE-less EPIPE, no hang.
    p = subprocess.Popen([str(casadyn_bin), "eval", ur5, "--function", "mass_matrix"],
                         stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    p.stdout.close()
    try:
        p.communicate(samples(*[json.dumps({"q": [0.1] * 6})] * 100000), timeout=TIMEOUT)
    except BrokenPipeError:
        p.wait(timeout=TIMEOUT)
    # Killed by SIGPIPE is how a Unix filter ends here; anything else must be an exit status.
    assert p.returncode in (0, 1, -13)

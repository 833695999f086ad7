"""casadyn's integrate and difference, and their derivatives, against Pinocchio 4.1.

integrate(q, dv) = q (+) dv against pin.integrate and difference(q0, q1) = q1 (-) q0 against
pin.difference: the values through `casadyn eval` (the numeric path) and through the generated
functions (`casadyn generate --no-compile`, .casadi); integrate_derivatives = {dq_next_dq,
dq_next_ddv} against pin.dIntegrate(model, q, dv, ARG0 / ARG1) and difference_derivatives =
{ddv_dq0, ddv_dq1} against pin.dDifference(model, q0, q1, ARG0 / ARG1), generated. Robots:
the floating solo12, anymal and Talos (Pinocchio's free flyer = casadyn's root_joint,
q = [x y z qx qy qz qw], v in the child frame) and mixed_joints (every joint type, a floating
joint inside the tree).

Samples (fixed seeds), for each of 4 random (q, dv): dv as drawn (in [-1, 1]), dv = 0 (the
identity), every floating joint's rotation |omega| = 1e-8, pi - 1e-6 and 4 (beyond pi: there
q (+) dv's quaternion must be turned to q's hemisphere, as Pinocchio does; compared with its
sign, no "up to sign"). difference on (q, q (+) dv) for each of these dv (q1 = q0 included,
and a relative rotation of angle pi - 1e-6), on (q, q1) with q1's quaternions negated (the
same rotation: the same answer),
and on independent random (q0, q1) where Pinocchio does not wrap an angle that casadyn keeps
(no continuous or planar joint: casadyn's difference does not wrap them, Pinocchio's takes
atan2 of the relative angle; with q1 = q0 (+) dv, |angle| < pi, they agree).

Pass: every output finite, |ours - Pinocchio| <= 1e-12 (1 + max |Pinocchio|). Measured on the
floating robots: 3e-16 on the values, 8e-15 on the derivatives; on mixed_joints 1.3e-13
(difference and its derivatives: Pinocchio's SE(2) log at a drawn relative angle of 0.017,
where casadyn gives dv back to 1e-16 and Pinocchio to 1.8e-13).

Where Pinocchio is not the reference (measured on 4.1.0, see "Pinocchio's band" below): the
free flyer's dIntegrate ARG1 and dDifference for rotations of angle in ~[1e-4, 1e-2] and near
2 pi (up to 3e-6), the planar joint's integrate at small angles (2e-9 at 1e-8) and difference
at small angles and near pi (2e-9 at 1e-4, 2e-11 at pi - 1e-6). There the joint's blocks are
compared with the Lie group's series instead (test_joint_blocks_equal_the_lie_series); the
samples above stay out of that band (the planar joints keep their drawn angles, in [-1, 1]).
"""
import math

import casadi as ca
import numpy as np
import pytest

from oracles import crosscheck as c  # tests/oracles/crosscheck.py

ROBOTS = ["solo12_floating", "anymal_floating", "talos_floating", "mixed_joints"]
FUNCTIONS = ["integrate", "difference", "integrate_derivatives", "difference_derivatives"]
TOL = 1e-12
NEAR_PI = math.pi - 1e-6


@pytest.fixture(scope="module", params=ROBOTS)
def setup(request, tmp_path_factory, casadyn):
    robot = c.robot_by_name(request.param)
    out = tmp_path_factory.mktemp(robot.name)
    casadyn.ok("generate", "--no-derivative-symbols", robot.path, *(["--floating"] if robot.floating else []), "--out", out,
               "--no-compile", "--functions", ",".join(FUNCTIONS), timeout=600)
    functions = {n: ca.Function.load(str(out / f"{n}.casadi")) for n in FUNCTIONS}
    return robot, c.PinocchioRobot(robot), functions


def joints_of(p, *types):
    return [j for j, _ in p.joints if j["type"] in types]


def with_rotations(p, dv, angle, rng):
    """dv with every floating joint's rotation turned to |omega| = angle (a random axis)."""
    dv = dv.copy()
    for j in joints_of(p, "floating"):
        axis = rng.normal(size=3)
        dv[j["idx_v"] + 3:j["idx_v"] + 6] = angle * axis / np.linalg.norm(axis)
    return dv


def negate_quaternions(p, q):
    q = q.copy()
    for j in joints_of(p, "floating"):
        q[j["idx_q"] + 3:j["idx_q"] + 7] *= -1
    return q


def integrate_samples(p):
    rng = np.random.default_rng(61)
    samples = []
    for s in c.make_samples(p.info, 4, seed=51):
        q, dv = s["q"], s["dv"]
        samples += [("random", q, dv), ("identity", q, 0 * dv)]
        samples += [(label, q, with_rotations(p, dv, angle, rng))
                    for label, angle in (("1e-8", 1e-8), ("pi - 1e-6", NEAR_PI),
                                         ("4 (beyond pi)", 4.0))]
    return samples


def casadyn_integrate(robot, samples):
    return [o["q_next"] for o in c.evaluate(robot.path, "integrate",
                                             [{"q": q, "dv": dv} for _, q, dv in samples],
                                             robot.floating)]


def difference_samples(robot, p):
    ints = integrate_samples(p)
    q1s = casadyn_integrate(robot, ints)  # checked against pin.integrate in its own test
    samples = [("q1 = q0", q, q.copy()) if label == "identity" else
               (f"q0 (+) dv, dv {label}", q, q1) for (label, q, _), q1 in zip(ints, q1s)]
    samples += [("q1's quaternions negated", q, negate_quaternions(p, q1))
                for (label, q, _), q1 in zip(ints, q1s) if label == "random"]
    if not joints_of(p, "continuous", "planar"):
        samples += [("independent", s["q0"], s["q1"]) for s in c.make_samples(p.info, 4, 53)]
    return samples


def run(f, **kwargs):
    """A generated function's outputs, in order, as numpy arrays."""
    out = f.call({n: np.asarray(kwargs[n]) for n in f.name_in()})
    return [np.array(out[n]) for n in f.name_out()]


def assert_agree(robot, rows, tol=TOL):
    """rows: (function, sample label, ours, Pinocchio's)."""
    bad = []
    for fn, label, ours, theirs in rows:
        ours, theirs = np.asarray(ours, float), np.asarray(theirs, float)
        assert ours.shape == theirs.shape, (fn, label, ours.shape, theirs.shape)
        if not np.all(np.isfinite(ours)):
            bad.append(f"{robot.name} {fn} at '{label}': not finite")
            continue
        rel = float(np.max(np.abs(ours - theirs))) / (1 + float(np.max(np.abs(theirs))))
        if not rel <= tol:
            bad.append(f"{robot.name} {fn} at '{label}': rel {rel:.3e}")
    assert rows and not bad, "\n".join(bad)


def test_integrate_equals_pinocchio(setup):
    robot, p, f = setup
    pin, m = p.pin, p.model
    samples = integrate_samples(p)
    numeric = casadyn_integrate(robot, samples)
    rows = []
    for (label, q, dv), q_next in zip(samples, numeric):
        ref = pin.integrate(m, p.q(q), p.v(dv))
        # in Pinocchio's layout (continuous and planar angles as cos, sin)
        rows.append(("integrate (eval)", label, p.q(q_next), ref))
        [generated] = run(f["integrate"], q=q, dv=dv)
        rows.append(("integrate (generated)", label, p.q(generated.ravel()), ref))
        d0, d1 = run(f["integrate_derivatives"], q=q, dv=dv)
        ref = p.derivatives("integrate", {"q": q, "dv": dv})
        rows += [("dq_next_dq", label, d0, ref["dq_next_dq"]),
                 ("dq_next_ddv", label, d1, ref["dq_next_ddv"])]
    assert_agree(robot, rows)


def test_difference_equals_pinocchio(setup):
    robot, p, f = setup
    pin, m = p.pin, p.model
    samples = difference_samples(robot, p)
    numeric = c.evaluate(robot.path, "difference", [{"q0": q0, "q1": q1} for _, q0, q1 in samples],
                         robot.floating)
    rows = []
    for (label, q0, q1), out in zip(samples, numeric):
        ref = p.vec(pin.difference(m, p.q(q0), p.q(q1)))
        rows.append(("difference (eval)", label, out["dv"], ref))
        [generated] = run(f["difference"], q0=q0, q1=q1)
        rows.append(("difference (generated)", label, generated.ravel(), ref))
        d0, d1 = run(f["difference_derivatives"], q0=q0, q1=q1)
        ref = p.derivatives("difference", {"q0": q0, "q1": q1})
        rows += [("ddv_dq0", label, d0, ref["ddv_dq0"]), ("ddv_dq1", label, d1, ref["ddv_dq1"])]
    assert_agree(robot, rows)
    # the samples are what they say: relative rotations of angle pi - 1e-6
    near_pi = [out["dv"] for (label, _, _), out in zip(samples, numeric)
               if label == "q0 (+) dv, dv pi - 1e-6"]
    assert near_pi
    for dv in near_pi:
        for j in joints_of(p, "floating"):
            angle = np.linalg.norm(dv[j["idx_v"] + 3:j["idx_v"] + 6])
            assert abs(angle - NEAR_PI) < 1e-9, angle


def test_the_comparison_detects_a_sign_or_an_argument():
    """Not a tautology: q_next with its quaternion negated (the same rotation, the other
    hemisphere) fails the comparison beyond pi and below it, and so do dIntegrate's ARG0 for
    ARG1 and dDifference's ARG1 for ARG0. Beyond pi the hemisphere is a choice: the product
    quat(q) quat(exp(omega)) has dot cos(|omega| / 2) < 0 with quat(q) at |omega| = 4, and
    Pinocchio (so casadyn) turns it back to q's side."""
    robot = c.robot_by_name("solo12_floating")
    p = c.PinocchioRobot(robot)
    pin, m = p.pin, p.model
    samples = [s for s in integrate_samples(p) if s[0] in ("random", "4 (beyond pi)")]
    for (label, q, dv), q_next in zip(samples, casadyn_integrate(robot, samples)):
        ref = pin.integrate(m, p.q(q), p.v(dv))
        assert np.max(np.abs(p.q(q_next) - ref)) < 1e-14, label
        assert np.max(np.abs(p.q(negate_quaternions(p, q_next)) - ref)) > 0.1, label
        assert np.dot(q_next[3:7], q[3:7]) > 0, label
        if label == "4 (beyond pi)":
            assert math.cos(4.0 / 2) < 0
        ref = p.derivatives("integrate", {"q": q, "dv": dv})
        assert np.max(np.abs(ref["dq_next_dq"] - ref["dq_next_ddv"])) > 0.1, label
    q0, q1 = samples[0][1], casadyn_integrate(robot, samples[:1])[0]
    ref = p.derivatives("difference", {"q0": q0, "q1": q1})
    assert np.max(np.abs(ref["ddv_dq0"] - ref["ddv_dq1"])) > 0.1


# ----------------------------------------------------------------------------- Pinocchio's band
# Where Pinocchio 4.1.0 loses digits (measured against the series below, on BAND, relative
# to 1 + max |series|; casadyn: 1e-14 or less on every one): the free flyer's dIntegrate ARG1
# (Jexp6) 4e-7 at |omega| = 3e-4, 3e-6 at 1.5e-4, 6e-7 at 2 pi - 1e-5, and dDifference
# (Jlog6) 8e-9 to 2e-6 at relative angles 1e-3 to 1.5e-4; the planar joint's integrate and
# dIntegrate ARG0 2e-9 at theta = 1e-8 (1 - cos theta rounds to 0), its difference and
# dDifference 2e-9 at a relative angle 1e-4 and 2e-11 at pi - 1e-6. There the joint's block
# is compared with the Lie group's own series, the rest of the matrix with Pinocchio.

def _series(A, shift: int) -> np.ndarray:
    """sum_n A^n / (n + shift)! in long double: exp(A) for shift 0, (exp(A) - I) A^-1 for
    shift 1. Direct, no closed form: no cancellation; |A| <= 2 pi + 2 here, 80 terms."""
    A = np.asarray(A, dtype=np.longdouble)
    total, power = np.zeros_like(A), np.eye(len(A), dtype=np.longdouble)
    for n in range(80):
        total += power / np.longdouble(math.factorial(n + shift))
        power = power @ A
    return total


def _hat3(w):
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]], dtype=np.longdouble)


def _lie(kind: str, xi):
    """(the twist's matrix xi^ (4 x 4 or 3 x 3), ad_xi (6 x 6 or 3 x 3)) of a floating
    joint's xi = [v; omega] (se(3)) or a planar joint's xi = [vx, vy, omega] (se(2))."""
    xi = np.asarray(xi, dtype=np.longdouble)
    if kind == "floating":
        hat = np.zeros((4, 4), dtype=np.longdouble)
        hat[:3, :3], hat[:3, 3] = _hat3(xi[3:]), xi[:3]
        ad = np.zeros((6, 6), dtype=np.longdouble)
        ad[:3, :3] = ad[3:, 3:] = _hat3(xi[3:])
        ad[:3, 3:] = _hat3(xi[:3])
        return hat, ad
    vx, vy, w = xi
    hat = np.array([[0, -w, vx], [w, 0, vy], [0, 0, 0]], dtype=np.longdouble)
    ad = np.array([[0, -w, vy], [w, 0, -vx], [0, 0, 0]], dtype=np.longdouble)
    return hat, ad


def _pose(kind: str, q):
    """A joint's configuration as a homogeneous matrix (long double)."""
    q = np.asarray(q, dtype=np.longdouble)
    if kind == "floating":
        x, y, z, w = q[3:7]
        R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                      [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                      [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])
        T = np.eye(4, dtype=np.longdouble)
        T[:3, :3], T[:3, 3] = R, q[:3]
        return T
    c_, s_ = np.cos(q[2]), np.sin(q[2])
    return np.array([[c_, -s_, q[0]], [s_, c_, q[1]], [0, 0, 1]], dtype=np.longdouble)


BAND = [("solo12_floating", "root_joint", a)
        for a in (1e-2, 1e-3, 3e-4, 1.5e-4, 2 * math.pi - 1e-3, 2 * math.pi - 1e-5)]
BAND += [("mixed_joints", "j_planar", a) for a in (1e-8, 1e-6, 1e-4, NEAR_PI)]


@pytest.mark.parametrize("name, joint, angle", BAND,
                         ids=[f"{n}-{j}-{a:.6g}" for n, j, a in BAND])
def test_joint_blocks_equal_the_lie_series(name, joint, angle, casadyn, tmp_path_factory):
    """One joint's rotation at |omega| = angle (a random axis for the free flyer) in an
    otherwise random dv. With xi = that joint's part of dv and zeta = its part of
    difference(q, q (+) dv) (xi, or the shorter rotation beyond pi): integrate's pose =
    pose(q) exp(xi^), difference = xi below pi (else Pinocchio's, accurate at that small
    relative angle), dq_next_dq = exp(-ad xi) = Ad(exp(-xi)), dq_next_ddv = Jr(xi) (series 1
    of -ad xi), ddv_dq1 = Jr(zeta)^-1, ddv_dq0 = -Jl(zeta)^-1 (Jl: series 1 of +ad zeta). The
    joint's block from the series, the rest against Pinocchio; 1e-12 as above."""
    robot = c.robot_by_name(name)
    out = tmp_path_factory.mktemp(name)
    casadyn.ok("generate", "--no-derivative-symbols", robot.path, *(["--floating"] if robot.floating else []), "--out", out,
               "--no-compile", "--functions", "integrate_derivatives,difference_derivatives")
    fi = ca.Function.load(str(out / "integrate_derivatives.casadi"))
    fd = ca.Function.load(str(out / "difference_derivatives.casadi"))
    p = c.PinocchioRobot(robot)
    [j] = [j for j, _ in p.joints if j["name"] == joint]
    qs, vs = slice(j["idx_q"], j["idx_q"] + j["nq"]), slice(j["idx_v"], j["idx_v"] + j["nv"])
    s = c.make_samples(p.info, 1, seed=57)[0]
    q, dv = s["q"], s["dv"].copy()
    if j["type"] == "floating":
        axis = np.random.default_rng(59).normal(size=3)
        dv[vs.start + 3:vs.stop] = angle * axis / np.linalg.norm(axis)
    else:
        dv[vs.stop - 1] = angle
    q1 = casadyn_integrate(robot, [("", q, dv)])[0]
    zeta_all = c.evaluate(robot.path, "difference", [{"q0": q, "q1": q1}], robot.floating)[0]["dv"]
    xi, zeta = dv[vs], zeta_all[vs]
    kind = j["type"]
    hat, ad = _lie(kind, xi)
    label = f"{joint} |omega| {angle:.6g}"
    rows = [("integrate's pose", label, _pose(kind, q1[qs]).astype(float),
             (_pose(kind, q[qs]) @ _series(hat, 0)).astype(float))]
    if kind == "planar":  # and the angle, not wrapped
        rows.append(("integrate's angle", label, q1[qs][2:], q[qs][2:] + angle))
    if angle < math.pi:
        rows.append(("difference", label, zeta, xi))
    else:
        ref = p.vec(p.pin.difference(p.model, p.q(q), p.q(q1)))
        rows.append(("difference", label, zeta, ref[vs]))
        assert np.linalg.norm(zeta[3:]) < 1e-2  # the shorter rotation
    _, ad_zeta = _lie(kind, zeta)
    d0, d1 = run(fi, q=q, dv=dv)
    e0, e1 = run(fd, q0=q, q1=q1)
    series = {"dq_next_dq": _series(-ad, 0).astype(float),
              "dq_next_ddv": _series(-ad, 1).astype(float),
              "ddv_dq0": -np.linalg.inv(_series(ad_zeta, 1).astype(float)),
              "ddv_dq1": np.linalg.inv(_series(-ad_zeta, 1).astype(float))}
    pin_ref = {**p.derivatives("integrate", {"q": q, "dv": dv}),
               **p.derivatives("difference", {"q0": q, "q1": q1})}
    for name_, ours in (("dq_next_dq", d0), ("dq_next_ddv", d1), ("ddv_dq0", e0),
                        ("ddv_dq1", e1)):
        rows.append((name_ + ": the joint's block vs the series", label, ours[vs, vs],
                     series[name_]))
        rest, ref = ours.copy(), pin_ref[name_].copy()
        rest[vs, vs] = ref[vs, vs] = 0
        rows.append((name_ + ": the other entries vs Pinocchio", label, rest, ref))
    assert_agree(robot, rows)

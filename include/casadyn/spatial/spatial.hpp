// Spatial algebra (Featherstone, RBDA ch. 2), in Pinocchio's layout: every 6-vector is
// [linear; angular]. A Transform is a rotation and a translation, never a dense 6x6.
#pragma once

#include "casadyn/spatial/vec3.hpp"

namespace casadyn {

// A spatial motion (velocity, acceleration, joint axis): linear part at the frame origin.
template <class Scalar>
struct Motion {
  Vec3<Scalar> lin, ang;

  template <class Other>
  static Motion cast(const Motion<Other>& o) {
    return {Vec3<Scalar>::cast(o.lin), Vec3<Scalar>::cast(o.ang)};
  }
  friend Motion operator+(const Motion& a, const Motion& b) {
    return {a.lin + b.lin, a.ang + b.ang};
  }
  friend Motion operator-(const Motion& a, const Motion& b) {
    return {a.lin - b.lin, a.ang - b.ang};
  }
  friend Motion operator*(const Scalar& s, const Motion& a) { return {s * a.lin, s * a.ang}; }
  Motion& operator+=(const Motion& b) { return *this = *this + b; }
  Scalar& operator[](int i) { return i < 3 ? lin[i] : ang[i - 3]; }
  const Scalar& operator[](int i) const { return i < 3 ? lin[i] : ang[i - 3]; }
};

// A spatial force (wrench): force, and moment about the frame origin.
template <class Scalar>
struct Force {
  Vec3<Scalar> lin, ang;

  template <class Other>
  static Force cast(const Force<Other>& o) {
    return {Vec3<Scalar>::cast(o.lin), Vec3<Scalar>::cast(o.ang)};
  }
  friend Force operator+(const Force& a, const Force& b) { return {a.lin + b.lin, a.ang + b.ang}; }
  friend Force operator-(const Force& a, const Force& b) { return {a.lin - b.lin, a.ang - b.ang}; }
  friend Force operator-(const Force& a) { return {-a.lin, -a.ang}; }
  friend Force operator*(const Scalar& s, const Force& a) { return {s * a.lin, s * a.ang}; }
  Force& operator+=(const Force& b) { return *this = *this + b; }
  Force& operator-=(const Force& b) { return *this = *this - b; }
  Scalar& operator[](int i) { return i < 3 ? lin[i] : ang[i - 3]; }
  const Scalar& operator[](int i) const { return i < 3 ? lin[i] : ang[i - 3]; }
};

// Power m . f
template <class Scalar>
Scalar dot(const Motion<Scalar>& m, const Force<Scalar>& f) {
  return dot(m.lin, f.lin) + dot(m.ang, f.ang);
}

// v x m, the motion cross product (RBDA eq. 2.31)
template <class Scalar>
Motion<Scalar> cross_motion(const Motion<Scalar>& v, const Motion<Scalar>& m) {
  return {cross(v.ang, m.lin) + cross(v.lin, m.ang), cross(v.ang, m.ang)};
}

// v x* f, the force cross product (RBDA eq. 2.32)
template <class Scalar>
Force<Scalar> cross_force(const Motion<Scalar>& v, const Force<Scalar>& f) {
  return {cross(v.ang, f.lin), cross(v.ang, f.ang) + cross(v.lin, f.lin)};
}

// The spatial inertia of a rigid body about the frame origin, kept as mass m, first moment
// h = m c and rotational inertia I about the origin: every operation on it is then linear,
// so composite inertias add without dividing by a mass that may be zero.
template <class Scalar>
struct Inertia {
  Scalar mass{0.0};
  Vec3<Scalar> h;
  Sym3<Scalar> I;

  // From URDF's terms: mass, centre of mass, and the inertia about the centre of mass.
  static Inertia from_com(const Scalar& mass, const Vec3<Scalar>& com, const Sym3<Scalar>& I_com) {
    return {mass, mass * com, I_com + parallel_axis(mass, com)};
  }
  template <class Other>
  static Inertia cast(const Inertia<Other>& o) {
    return {Scalar(o.mass), Vec3<Scalar>::cast(o.h), Sym3<Scalar>::cast(o.I)};
  }
  // f = I v: linear m v - h x w, angular h x v + I w
  friend Force<Scalar> operator*(const Inertia& Y, const Motion<Scalar>& v) {
    return {Y.mass * v.lin - cross(Y.h, v.ang), cross(Y.h, v.lin) + Y.I * v.ang};
  }
  friend Inertia operator+(const Inertia& a, const Inertia& b) {
    return {a.mass + b.mass, a.h + b.h, a.I + b.I};
  }
  Inertia& operator+=(const Inertia& b) { return *this = *this + b; }
};

// The placement of a child frame in a parent frame: x_parent = R x_child + p.
template <class Scalar>
struct Transform {
  Mat3<Scalar> R = Mat3<Scalar>::identity();
  Vec3<Scalar> p;

  template <class Other>
  static Transform cast(const Transform<Other>& o) {
    return {Mat3<Scalar>::cast(o.R), Vec3<Scalar>::cast(o.p)};
  }
  // Placement composition: (parent <- mid) * (mid <- child)
  friend Transform operator*(const Transform& a, const Transform& b) {
    return {a.R * b.R, a.R * b.p + a.p};
  }

  // A motion in child coordinates, expressed in the parent frame.
  Motion<Scalar> act(const Motion<Scalar>& m) const {
    const Vec3<Scalar> ang = R * m.ang;
    return {R * m.lin + cross(p, ang), ang};
  }
  // A motion in parent coordinates, expressed in the child frame.
  Motion<Scalar> act_inv(const Motion<Scalar>& m) const {
    return {R.transpose_times(m.lin - cross(p, m.ang)), R.transpose_times(m.ang)};
  }
  Force<Scalar> act(const Force<Scalar>& f) const {
    const Vec3<Scalar> lin = R * f.lin;
    return {lin, R * f.ang + cross(p, lin)};
  }
  Force<Scalar> act_inv(const Force<Scalar>& f) const {
    return {R.transpose_times(f.lin), R.transpose_times(f.ang - cross(p, f.lin))};
  }
  // A child-frame inertia about the parent origin in parent axes:
  // h' = R h + m p, I' = R I R^T + 2 (r.p) E - p r^T - r p^T + m (|p|^2 E - p p^T), r = R h,
  // written with w = r + m p / 2 as I' = R I R^T + 2 (w.p) E - p w^T - w p^T (the same terms,
  // the parallel-axis ones folded into the shift's: fewer operations)
  Inertia<Scalar> act(const Inertia<Scalar>& Y) const {
    const Vec3<Scalar> r = R * Y.h;
    const Vec3<Scalar> w = r + (Scalar(0.5) * Y.mass) * p;
    const Scalar wp2 = Scalar(2.0) * dot(w, p);
    const Sym3<Scalar> shift(wp2 - Scalar(2.0) * p[0] * w[0], wp2 - Scalar(2.0) * p[1] * w[1],
                             wp2 - Scalar(2.0) * p[2] * w[2], -(p[0] * w[1] + w[0] * p[1]),
                             -(p[0] * w[2] + w[0] * p[2]), -(p[1] * w[2] + w[1] * p[2]));
    return {Y.mass, r + Y.mass * p, Y.I.rotated(R) + shift};
  }
};

// A general spatial inertia (articulated-body inertia, RBDA sec. 7.1), symmetric 6x6 in
// blocks [[A, B], [B^T, D]] acting on [linear; angular] motions.
template <class Scalar>
struct ArticulatedInertia {
  Sym3<Scalar> A;
  Mat3<Scalar> B;
  Sym3<Scalar> D;

  static ArticulatedInertia from(const Inertia<Scalar>& Y) {
    return {Sym3<Scalar>(Y.mass, Y.mass, Y.mass, Scalar(0.0), Scalar(0.0), Scalar(0.0)),
            Scalar(-1.0) * Mat3<Scalar>::skew(Y.h), Y.I};
  }
  friend Force<Scalar> operator*(const ArticulatedInertia& IA, const Motion<Scalar>& v) {
    return {IA.A * v.lin + IA.B * v.ang, IA.B.transpose_times(v.lin) + IA.D * v.ang};
  }
  friend ArticulatedInertia operator+(const ArticulatedInertia& a, const ArticulatedInertia& b) {
    return {a.A + b.A, a.B + b.B, a.D + b.D};
  }
  ArticulatedInertia& operator+=(const ArticulatedInertia& b) { return *this = *this + b; }

  // this -= w u^T, keeping only the symmetric part's stored entries. Callers subtract a sum
  // of such terms that is symmetric as a whole (U D^-1 U^T), so nothing is lost.
  void subtract_outer(const Force<Scalar>& w, const Force<Scalar>& u) {
    A.xx = A.xx - w.lin[0] * u.lin[0], A.yy = A.yy - w.lin[1] * u.lin[1];
    A.zz = A.zz - w.lin[2] * u.lin[2], A.xy = A.xy - w.lin[0] * u.lin[1];
    A.xz = A.xz - w.lin[0] * u.lin[2], A.yz = A.yz - w.lin[1] * u.lin[2];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) B(i, j) = B(i, j) - w.lin[i] * u.ang[j];
    D.xx = D.xx - w.ang[0] * u.ang[0], D.yy = D.yy - w.ang[1] * u.ang[1];
    D.zz = D.zz - w.ang[2] * u.ang[2], D.xy = D.xy - w.ang[0] * u.ang[1];
    D.xz = D.xz - w.ang[0] * u.ang[2], D.yz = D.yz - w.ang[1] * u.ang[2];
  }
};

// X* IA X^-1: a child-frame articulated inertia in the parent frame (X = placement).
// After rotating each block, the shift by P = [p]x is
// A' = A, B' = B - A P, D' = D + P B + (P B)^T - P A P.
template <class Scalar>
ArticulatedInertia<Scalar> act(const Transform<Scalar>& X, const ArticulatedInertia<Scalar>& IA) {
  const Mat3<Scalar>& R = X.R;
  const Sym3<Scalar> A = IA.A.rotated(R);
  const Mat3<Scalar> B = R * IA.B * R.transpose();
  const Sym3<Scalar> D = IA.D.rotated(R);
  const Mat3<Scalar> P = Mat3<Scalar>::skew(X.p);
  const Mat3<Scalar> AP = A.full() * P;
  const Mat3<Scalar> PB = P * B;
  const Mat3<Scalar> PAP = P * AP;
  const Mat3<Scalar> Dfull = D.full() + PB + PB.transpose() - PAP;
  return {A, B - AP, Sym3<Scalar>::from(Dfull)};
}

}  // namespace casadyn

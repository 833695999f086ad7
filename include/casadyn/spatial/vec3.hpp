// 3-vectors and 3x3 matrices on any scalar (double, casadi::SX). Written out by hand rather
// than taken from Eigen so that the same code runs on CasADi symbols, where every multiply by
// a structural 0 or 1 folds away, without an Eigen NumTraits adapter.
#pragma once

namespace casadyn {

template <class Scalar>
struct Vec3 {
  Scalar c[3];

  Vec3() : c{Scalar(0.0), Scalar(0.0), Scalar(0.0)} {}
  Vec3(const Scalar& x, const Scalar& y, const Scalar& z) : c{x, y, z} {}
  template <class Other>
  static Vec3 cast(const Vec3<Other>& o) {
    return {Scalar(o[0]), Scalar(o[1]), Scalar(o[2])};
  }

  Scalar& operator[](int i) { return c[i]; }
  const Scalar& operator[](int i) const { return c[i]; }

  friend Vec3 operator+(const Vec3& a, const Vec3& b) {
    return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
  }
  friend Vec3 operator-(const Vec3& a, const Vec3& b) {
    return {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  }
  friend Vec3 operator-(const Vec3& a) { return {-a[0], -a[1], -a[2]}; }
  friend Vec3 operator*(const Scalar& s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
  Vec3& operator+=(const Vec3& b) { return *this = *this + b; }
  Vec3& operator-=(const Vec3& b) { return *this = *this - b; }
};

template <class Scalar>
Scalar dot(const Vec3<Scalar>& a, const Vec3<Scalar>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

template <class Scalar>
Vec3<Scalar> cross(const Vec3<Scalar>& a, const Vec3<Scalar>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Row-major 3x3 matrix.
template <class Scalar>
struct Mat3 {
  Scalar m[3][3];

  Mat3() : Mat3(Scalar(0.0)) {}
  explicit Mat3(const Scalar& diagonal) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[i][j] = i == j ? diagonal : Scalar(0.0);
  }
  static Mat3 identity() { return Mat3(Scalar(1.0)); }
  template <class Other>
  static Mat3 cast(const Mat3<Other>& o) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = Scalar(o.m[i][j]);
    return r;
  }
  // [a]x, the matrix of a x (.)
  static Mat3 skew(const Vec3<Scalar>& a) {
    Mat3 r;
    r.m[0][1] = -a[2], r.m[0][2] = a[1];
    r.m[1][0] = a[2], r.m[1][2] = -a[0];
    r.m[2][0] = -a[1], r.m[2][1] = a[0];
    return r;
  }

  Scalar& operator()(int i, int j) { return m[i][j]; }
  const Scalar& operator()(int i, int j) const { return m[i][j]; }

  Mat3 transpose() const {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = m[j][i];
    return r;
  }
  friend Vec3<Scalar> operator*(const Mat3& a, const Vec3<Scalar>& v) {
    Vec3<Scalar> r;
    for (int i = 0; i < 3; ++i) r[i] = a.m[i][0] * v[0] + a.m[i][1] * v[1] + a.m[i][2] * v[2];
    return r;
  }
  // a^T v, without forming the transpose
  Vec3<Scalar> transpose_times(const Vec3<Scalar>& v) const {
    Vec3<Scalar> r;
    for (int i = 0; i < 3; ++i) r[i] = m[0][i] * v[0] + m[1][i] * v[1] + m[2][i] * v[2];
    return r;
  }
  friend Mat3 operator*(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j];
    return r;
  }
  friend Mat3 operator+(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j] + b.m[i][j];
    return r;
  }
  friend Mat3 operator-(const Mat3& a, const Mat3& b) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = a.m[i][j] - b.m[i][j];
    return r;
  }
  friend Mat3 operator*(const Scalar& s, const Mat3& a) {
    Mat3 r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r.m[i][j] = s * a.m[i][j];
    return r;
  }
  Mat3& operator+=(const Mat3& b) { return *this = *this + b; }
};

// A symmetric 3x3 matrix stored once: xx, yy, zz, xy, xz, yz.
template <class Scalar>
struct Sym3 {
  Scalar xx, yy, zz, xy, xz, yz;

  Sym3() : xx(0.0), yy(0.0), zz(0.0), xy(0.0), xz(0.0), yz(0.0) {}
  Sym3(const Scalar& xx_, const Scalar& yy_, const Scalar& zz_, const Scalar& xy_,
       const Scalar& xz_, const Scalar& yz_)
      : xx(xx_), yy(yy_), zz(zz_), xy(xy_), xz(xz_), yz(yz_) {}
  template <class Other>
  static Sym3 cast(const Sym3<Other>& o) {
    return {Scalar(o.xx), Scalar(o.yy), Scalar(o.zz), Scalar(o.xy), Scalar(o.xz), Scalar(o.yz)};
  }
  // The symmetric part of a full matrix (which callers know to be symmetric).
  static Sym3 from(const Mat3<Scalar>& a) {
    return {a(0, 0), a(1, 1), a(2, 2), a(0, 1), a(0, 2), a(1, 2)};
  }
  Mat3<Scalar> full() const {
    Mat3<Scalar> r;
    r(0, 0) = xx, r(1, 1) = yy, r(2, 2) = zz;
    r(0, 1) = r(1, 0) = xy;
    r(0, 2) = r(2, 0) = xz;
    r(1, 2) = r(2, 1) = yz;
    return r;
  }
  friend Vec3<Scalar> operator*(const Sym3& s, const Vec3<Scalar>& v) {
    return {s.xx * v[0] + s.xy * v[1] + s.xz * v[2], s.xy * v[0] + s.yy * v[1] + s.yz * v[2],
            s.xz * v[0] + s.yz * v[1] + s.zz * v[2]};
  }
  friend Sym3 operator+(const Sym3& a, const Sym3& b) {
    return {a.xx + b.xx, a.yy + b.yy, a.zz + b.zz, a.xy + b.xy, a.xz + b.xz, a.yz + b.yz};
  }
  friend Sym3 operator-(const Sym3& a, const Sym3& b) {
    return {a.xx - b.xx, a.yy - b.yy, a.zz - b.zz, a.xy - b.xy, a.xz - b.xz, a.yz - b.yz};
  }
  Sym3& operator+=(const Sym3& b) { return *this = *this + b; }
  // R S R^T, computing only the six distinct entries.
  Sym3 rotated(const Mat3<Scalar>& R) const {
    const Mat3<Scalar> RS = R * full();
    auto entry = [&](int i, int j) {
      return RS(i, 0) * R(j, 0) + RS(i, 1) * R(j, 1) + RS(i, 2) * R(j, 2);
    };
    return {entry(0, 0), entry(1, 1), entry(2, 2), entry(0, 1), entry(0, 2), entry(1, 2)};
  }
};

// -m [c]x [c]x = m (|c|^2 E - c c^T): the parallel-axis term, as a symmetric matrix.
// With h = m c it is (|h|^2 E - h h^T) / m; we keep m and c apart to avoid that division.
template <class Scalar>
Sym3<Scalar> parallel_axis(const Scalar& m, const Vec3<Scalar>& c) {
  return {m * (c[1] * c[1] + c[2] * c[2]),
          m * (c[0] * c[0] + c[2] * c[2]),
          m * (c[0] * c[0] + c[1] * c[1]),
          -m * c[0] * c[1],
          -m * c[0] * c[2],
          -m * c[1] * c[2]};
}

}  // namespace casadyn

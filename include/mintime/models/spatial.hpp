#pragma once

// Spatial (6D) vector algebra after Featherstone, generic in the scalar: motion and force vectors
// are (angular; linear). Used by the serial-chain algorithms.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mintime::models::spatial {

template <class S>
using Vector3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Matrix3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using Vector6 = Eigen::Matrix<S, 6, 1>;
template <class S>
using Matrix6 = Eigen::Matrix<S, 6, 6>;

/// a x b component by component: Eigen's cross() on 3-blocks of 6-vectors is not inlined by GCC,
/// and these products are most of the work of every recursion here.
template <class S, class A, class B>
EIGEN_ALWAYS_INLINE Vector3<S> cross3(const A& a, const B& b) {
  return Vector3<S>(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                    a[0] * b[1] - a[1] * b[0]);
}

template <class S>
Matrix3<S> skew(const Vector3<S>& v) {
  Matrix3<S> m;
  m << S(0), -v.z(), v.y(), v.z(), S(0), -v.x(), -v.y(), v.x(), S(0);
  return m;
}

/// Rotation by angle q about the unit axis a (Rodrigues).
template <class S>
Matrix3<S> axis_rotation(const Vector3<S>& a, const S& q) {
  using std::cos;
  using std::sin;
  const Matrix3<S> K = skew(a);
  return Matrix3<S>::Identity() + sin(q) * K + (S(1) - cos(q)) * (K * K);
}

/// Plücker transform B_X_A: E rotates A coordinates into B coordinates, r is B's origin in A.
template <class S>
struct Transform {
  Matrix3<S> E = Matrix3<S>::Identity();
  Vector3<S> r = Vector3<S>::Zero();

  /// From a frame pose (rotation R whose columns are B's axes in A, origin p of B in A).
  static Transform from_pose(const Matrix3<S>& R, const Vector3<S>& p) {
    return {R.transpose(), p};
  }

  /// Motion vector from A to B.
  EIGEN_ALWAYS_INLINE Vector6<S> apply(const Vector6<S>& m) const {
    Vector6<S> out;
    out.template head<3>() = E * m.template head<3>();
    out.template tail<3>() = E * (m.template tail<3>() - cross3<S>(r, m.template head<3>()));
    return out;
  }
  /// Force vector from B back to A: (B_X_A)^T f.
  EIGEN_ALWAYS_INLINE Vector6<S> apply_transpose_force(const Vector6<S>& f) const {
    Vector6<S> out;
    const Vector3<S> lin = E.transpose() * f.template tail<3>();
    out.template head<3>() = E.transpose() * f.template head<3>() + cross3<S>(r, lin);
    out.template tail<3>() = lin;
    return out;
  }
  /// This transform after `first`: C_X_A = (C_X_B)(B_X_A) with this = C_X_B.
  Transform after(const Transform& first) const {
    return {E * first.E, first.r + first.E.transpose() * r};
  }
  Matrix6<S> matrix() const {
    Matrix6<S> X = Matrix6<S>::Zero();
    X.template topLeftCorner<3, 3>() = E;
    X.template bottomRightCorner<3, 3>() = E;
    X.template bottomLeftCorner<3, 3>() = -E * skew(r);
    return X;
  }
};

/// Spatial cross product for motion vectors: v x m.
template <class S>
EIGEN_ALWAYS_INLINE Vector6<S> cross_motion(const Vector6<S>& v, const Vector6<S>& m) {
  Vector6<S> out;
  const Vector3<S> w = v.template head<3>(), vl = v.template tail<3>();
  out.template head<3>() = cross3<S>(w, m.template head<3>());
  out.template tail<3>() = cross3<S>(w, m.template tail<3>()) + cross3<S>(vl, m.template head<3>());
  return out;
}

/// Spatial cross product for force vectors: v x* f.
template <class S>
EIGEN_ALWAYS_INLINE Vector6<S> cross_force(const Vector6<S>& v, const Vector6<S>& f) {
  Vector6<S> out;
  const Vector3<S> w = v.template head<3>(), vl = v.template tail<3>();
  out.template head<3>() = cross3<S>(w, f.template head<3>()) + cross3<S>(vl, f.template tail<3>());
  out.template tail<3>() = cross3<S>(w, f.template tail<3>());
  return out;
}

/// Spatial inertia at a frame origin in its structured form: mass m, first moment h = m c and
/// rotational inertia Ibar about the origin. The 6x6 matrix is [Ibar, h^; h^', m 1].
template <class S>
struct Inertia {
  S m = S(0);
  Vector3<S> h = Vector3<S>::Zero();
  Matrix3<S> Ibar = Matrix3<S>::Zero();

  /// A body of mass m, centre of mass c and inertia Ic about the centre of mass.
  static Inertia from_body(const S& m, const Vector3<S>& c, const Matrix3<S>& Ic) {
    const Matrix3<S> C = skew(c);
    return {m, m * c, Ic + m * C * C.transpose()};
  }
  /// I v for a motion vector v = (w, v).
  EIGEN_ALWAYS_INLINE Vector6<S> apply(const Vector6<S>& v) const {
    const Vector3<S> w = v.template head<3>(), lin = v.template tail<3>();
    Vector6<S> out;
    out.template head<3>() = Ibar * w + cross3<S>(h, lin);
    out.template tail<3>() = m * lin - cross3<S>(h, w);
    return out;
  }
  Inertia& operator+=(const Inertia& other) {
    m += other.m;
    h += other.h;
    Ibar += other.Ibar;
    return *this;
  }
  /// X' I X: this inertia, given in B coordinates, seen in A coordinates (X = B_X_A).
  Inertia to_parent(const Transform<S>& X) const {
    const Matrix3<S> R = X.E.transpose();
    const Vector3<S> hr = R * h;
    const Matrix3<S> rx = skew(X.r), hx = skew(hr);
    return {m, m * X.r + hr, R * Ibar * X.E - m * rx * rx - rx * hx - hx * rx};
  }
  Matrix6<S> matrix() const {
    Matrix6<S> I;
    const Matrix3<S> H = skew(h);
    I << Ibar, H, H.transpose(), m * Matrix3<S>::Identity();
    return I;
  }
  template <class T>
  Inertia<T> cast() const {
    return {T(m), h.template cast<T>(), Ibar.template cast<T>()};
  }
};

}  // namespace mintime::models::spatial

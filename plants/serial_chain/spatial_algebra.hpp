// The spatial (6D) vector algebra of R. Featherstone, "Rigid Body Dynamics Algorithms" (2008),
// chapter 2, in fixed-size Eigen types: motion vectors m = [omega; v] and force vectors
// f = [n; f] in a body's coordinates, the transform between two frames, the cross products and
// the rigid-body inertia. Every function is allocation-free; the small ones are always inlined
// (CTRLBENCH_SPATIAL_INLINE): called from the recursive passes, a call costs as much as their
// arithmetic, and GCC at -O3 keeps some of them out of line.
#pragma once

#include <Eigen/Core>

#define CTRLBENCH_SPATIAL_INLINE [[gnu::always_inline]] inline
/// On a whole recursive pass: every call inside it, Eigen's small fixed-size products and cross
/// products among them, is inlined into it. GCC keeps many of those out of line, and in a pass
/// over six or seven joints the calls and the copies they force cost as much as the arithmetic.
#define CTRLBENCH_SPATIAL_FLATTEN [[gnu::flatten]]

namespace ctrlbench::spatial {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// [x]: the cross-product matrix, [x] y = x × y.
inline Matrix3 skew(const Vector3& x) {
  Matrix3 s;
  s << 0.0, -x.z(), x.y(), x.z(), 0.0, -x.x(), -x.y(), x.x(), 0.0;
  return s;
}

/// The coordinate transform from a parent frame A to a child frame B (Featherstone's X = B X A):
/// `rotation` E takes A's coordinates to B's (E = R^T for B's orientation R in A), `translation`
/// r is B's origin in A's coordinates.
struct Transform {
  Matrix3 rotation = Matrix3::Identity();
  Vector3 translation = Vector3::Zero();

  /// A motion vector in A's coordinates to B's (2.24): [E w; E (v - r × w)].
  CTRLBENCH_SPATIAL_INLINE Vector6 motion(const Vector6& m) const {
    Vector6 out;
    out.head<3>() = rotation * m.head<3>();
    out.tail<3>() = rotation * (m.tail<3>() - translation.cross(m.head<3>()));
    return out;
  }

  /// X^T: a force vector in B's coordinates to A's (2.25): [E^T n + r × E^T f; E^T f].
  CTRLBENCH_SPATIAL_INLINE Vector6 force_to_parent(const Vector6& f) const {
    Vector6 out;
    out.tail<3>() = rotation.transpose() * f.tail<3>();
    out.head<3>() = rotation.transpose() * f.head<3>() + translation.cross(out.tail<3>());
    return out;
  }
};

/// parent += X^T I X: a symmetric 6 x 6 inertia (rigid or articulated) in B's coordinates added
/// to one in A's, by blocks: with I = [A B; B^T C] rotated, A' = E^T A E, B' = E^T B E,
/// C' = E^T C E, and then carried to A's origin (X = [E 0; 0 E] [1 0; -[r] 1]):
///   X^T I X = [A' + [r] B'^T + ([r] B'^T)^T - [r] C' [r],  B' + [r] C';  (B' + [r] C')^T,  C'].
/// About half the multiplications of the two dense 6 x 6 products, written into `parent` in
/// place (no 6 x 6 temporary).
/// E^T M E for a symmetric M: the six entries of the symmetric result, each once.
CTRLBENCH_SPATIAL_INLINE Matrix3 symmetric_sandwich(const Matrix3& e, const Matrix3& m) {
  const Matrix3 me = m * e;
  Matrix3 out;
  for (int j = 0; j < 3; ++j) {
    for (int i = 0; i <= j; ++i) {
      out(i, j) = e.col(i).dot(me.col(j));
      out(j, i) = out(i, j);
    }
  }
  return out;
}

inline void add_inertia_to_parent(const Transform& x, const Matrix6& inertia, Matrix6& parent) {
  const Matrix3& e = x.rotation;
  Matrix3 a = symmetric_sandwich(e, inertia.topLeftCorner<3, 3>());
  Matrix3 b;
  b.noalias() = e.transpose() * (inertia.topRightCorner<3, 3>() * e).eval();
  const Matrix3 c = symmetric_sandwich(e, inertia.bottomRightCorner<3, 3>());
  // [r] M column by column and M [r] row by row, as cross products.
  const Vector3& r = x.translation;
  Matrix3 rc, rb;
  for (int j = 0; j < 3; ++j) {
    rc.col(j) = r.cross(c.col(j));
    rb.col(j) = r.cross(b.row(j).transpose());
  }
  b += rc;                       // the off-diagonal block B' + [r] C'
  for (int k = 0; k < 3; ++k) {  // A' + [r] B'^T + ([r] B'^T)^T - [r] C' [r]
    a.row(k) += rb.row(k) + rb.col(k).transpose() - rc.row(k).transpose().cross(r).transpose();
  }
  parent.topLeftCorner<3, 3>() += a;
  parent.topRightCorner<3, 3>() += b;
  parent.bottomLeftCorner<3, 3>() += b.transpose();
  parent.bottomRightCorner<3, 3>() += c;
}

/// m ×f f, the force cross product (2.32): [w × n + v × f; w × f].
CTRLBENCH_SPATIAL_INLINE Vector6 cross_force(const Vector6& m, const Vector6& f) {
  Vector6 out;
  out.head<3>() = m.head<3>().cross(f.head<3>()) + m.tail<3>().cross(f.tail<3>());
  out.tail<3>() = m.head<3>().cross(f.tail<3>());
  return out;
}

/// A rigid body's inertia about a frame's origin (2.62-2.63): its mass m, first moment h = m c
/// (c the centre of mass) and rotational inertia about the origin I_o = I_c - m [c]^2.
struct Inertia {
  double mass = 0.0;
  Vector3 first_moment = Vector3::Zero();
  Matrix3 rotational = Matrix3::Zero();

  /// From the mass, the centre of mass and the rotational inertia about it, all in this frame.
  static Inertia from_centre(double mass, const Vector3& centre, const Matrix3& at_centre) {
    const Matrix3 c = skew(centre);
    return {mass, mass * centre, at_centre - mass * c * c};
  }

  /// I m = [I_o w + h × v; m v - h × w].
  CTRLBENCH_SPATIAL_INLINE Vector6 operator*(const Vector6& m) const {
    Vector6 out;
    out.head<3>() = rotational * m.head<3>() + first_moment.cross(m.tail<3>());
    out.tail<3>() = mass * m.tail<3>() - first_moment.cross(m.head<3>());
    return out;
  }

  /// The 6 x 6 matrix [I_o [h]; -[h] m 1] (2.63 with [h]^T = -[h]).
  Matrix6 matrix() const {
    const Matrix3 h = skew(first_moment);
    Matrix6 out;
    out.topLeftCorner<3, 3>() = rotational;
    out.topRightCorner<3, 3>() = h;
    out.bottomLeftCorner<3, 3>() = -h;
    out.bottomRightCorner<3, 3>() = mass * Matrix3::Identity();
    return out;
  }

  /// The same body's inertia about a frame P in whose coordinates this frame has orientation
  /// `rotation` and origin `origin`: both bodies' inertias in one frame add.
  Inertia expressed_in_parent(const Matrix3& rotation, const Vector3& origin) const {
    // About the centre, rotated: I_c' = R I_c R^T; then about P's origin.
    const Vector3 centre = mass > 0.0 ? Vector3(first_moment / mass) : Vector3::Zero();
    const Matrix3 c = skew(centre);
    const Matrix3 at_centre = rotational + mass * c * c;
    return from_centre(mass, rotation * centre + origin,
                       rotation * at_centre * rotation.transpose());
  }

  Inertia& operator+=(const Inertia& other) {
    mass += other.mass;
    first_moment += other.first_moment;
    rotational += other.rotational;
    return *this;
  }
};

/// The rotation about the unit axis `axis` by the angle whose sine and cosine are given
/// (Rodrigues' formula): cos I + (1 - cos) a a^T + sin [a].
inline Matrix3 axis_rotation(const Vector3& axis, double sine, double cosine) {
  Matrix3 r = cosine * Matrix3::Identity() + (1.0 - cosine) * axis * axis.transpose();
  r += sine * skew(axis);
  return r;
}

}  // namespace ctrlbench::spatial

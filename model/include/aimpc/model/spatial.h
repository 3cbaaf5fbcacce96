// Spatial (6-D) vector algebra in the world frame, after Featherstone, "Rigid Body Dynamics
// Algorithms" (2008), ch. 2, written as in Pinocchio's world-frame derivative algorithms
// (Carpentier and Mansard, RSS 2018).
//
// Layout: a motion vector is (omega; v_O) [rad/s; m/s], the angular velocity and the velocity of
// the body point that coincides with the world origin O; a force vector is (n_O; f) [N m; N], the
// moment about O and the force. Everything here is expressed in the world frame at O, so motion
// and force vectors of different bodies add directly.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace aimpc::model {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;
using VectorRef = Eigen::Ref<Eigen::VectorXd>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// [a]x: skew-symmetric cross-product matrix, skew(a) b = a x b.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

// Motion cross product a x b (derivative of motion b under motion a).
inline Vector6d crossMotion(const Vector6d& a, const Vector6d& b) {
  Vector6d r;
  const auto wa = a.head<3>(), va = a.tail<3>(), wb = b.head<3>(), vb = b.tail<3>();
  r.head<3>() = wa.cross(wb);
  r.tail<3>() = wa.cross(vb) + va.cross(wb);
  return r;
}

// Force cross product a x* f = -(a x)^T f.
inline Vector6d crossForce(const Vector6d& a, const Vector6d& f) {
  Vector6d r;
  const auto wa = a.head<3>(), va = a.tail<3>(), n = f.head<3>(), fl = f.tail<3>();
  r.head<3>() = wa.cross(n) + va.cross(fl);
  r.tail<3>() = wa.cross(fl);
  return r;
}

// Spatial inertia of a rigid body about the world origin:
// mass m [kg], first moment h = m c [kg m] (c: centre of mass), rotational inertia about O
// I_O = I_c + m [c]x^T [c]x [kg m^2], all in the world frame.
struct SpatialInertia {
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotational = Eigen::Matrix3d::Zero();

  void setZero() {
    mass = 0.0;
    first_moment.setZero();
    rotational.setZero();
  }

  // Momentum of the body moving with spatial velocity m: (I_O w + h x v, m v - h x w).
  // (always inlined: g++ kept it out of line in the recursions' loops, a call per body)
  [[gnu::always_inline]] Vector6d apply(const Vector6d& motion) const {
    Vector6d r;
    const auto w = motion.head<3>(), v = motion.tail<3>();
    r.head<3>() = rotational * w + first_moment.cross(v);
    r.tail<3>() = mass * v - first_moment.cross(w);
    return r;
  }

  SpatialInertia& operator+=(const SpatialInertia& o) {
    mass += o.mass;
    first_moment += o.first_moment;
    rotational += o.rotational;
    return *this;
  }

  Matrix6d matrix() const {
    Matrix6d r;
    const Eigen::Matrix3d hx = skew(first_moment);
    r << rotational, hx, -hx, mass * Eigen::Matrix3d::Identity();
    return r;
  }
};

// Time derivative of the world-frame inertia of a body moving with spatial velocity V:
// dI/dt = V x* I - I V x = -(X + X^T), X = I [V x], a symmetric 6x6 matrix. With
// I = [[I_O, [h]x], [-[h]x, m 1]] and [V x] = [[[w]x, 0], [[v]x, [w]x]]:
// X = [[I_O [w]x + [h]x [v]x, [h]x [w]x], [-[h]x [w]x + m [v]x, m [w]x]].
inline Matrix6d inertiaRate(const SpatialInertia& inertia, const Vector6d& V) {
  const Eigen::Matrix3d wx = skew(V.head<3>()), vx = skew(V.tail<3>());
  const Eigen::Matrix3d hx = skew(inertia.first_moment);
  Eigen::Matrix3d x11, x12;
  x11.noalias() = inertia.rotational * wx;
  x11.noalias() += hx * vx;
  x12.noalias() = hx * wx;
  const Eigen::Matrix3d x21 = inertia.mass * vx - x12;
  const Eigen::Matrix3d x22 = inertia.mass * wx;
  Matrix6d b;
  b.topLeftCorner<3, 3>() = -(x11 + x11.transpose());
  b.topRightCorner<3, 3>() = -(x12 + x21.transpose());
  b.bottomLeftCorner<3, 3>() = b.topRightCorner<3, 3>().transpose();
  b.bottomRightCorner<3, 3>() = -(x22 + x22.transpose());
  return b;
}

}  // namespace aimpc::model

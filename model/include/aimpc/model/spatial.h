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
  // written out in scalars: Eigen's 3-vector cross products go through stack temporaries that
  // were then read back as packets before their stores had landed (store-forwarding stalls)
  const double ax = a[0], ay = a[1], az = a[2], avx = a[3], avy = a[4], avz = a[5];
  const double bx = b[0], by = b[1], bz = b[2], bvx = b[3], bvy = b[4], bvz = b[5];
  Vector6d r;
  r[0] = ay * bz - az * by;
  r[1] = az * bx - ax * bz;
  r[2] = ax * by - ay * bx;
  r[3] = ay * bvz - az * bvy + (avy * bz - avz * by);
  r[4] = az * bvx - ax * bvz + (avz * bx - avx * bz);
  r[5] = ax * bvy - ay * bvx + (avx * by - avy * bx);
  return r;
}

// Force cross product a x* f = -(a x)^T f.
inline Vector6d crossForce(const Vector6d& a, const Vector6d& f) {
  const double ax = a[0], ay = a[1], az = a[2], avx = a[3], avy = a[4], avz = a[5];
  const double nx = f[0], ny = f[1], nz = f[2], fx = f[3], fy = f[4], fz = f[5];
  Vector6d r;
  r[0] = ay * nz - az * ny + (avy * fz - avz * fy);
  r[1] = az * nx - ax * nz + (avz * fx - avx * fz);
  r[2] = ax * ny - ay * nx + (avx * fy - avy * fx);
  r[3] = ay * fz - az * fy;
  r[4] = az * fx - ax * fz;
  r[5] = ax * fy - ay * fx;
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
    const double wx = motion[0], wy = motion[1], wz = motion[2];
    const double vx = motion[3], vy = motion[4], vz = motion[5];
    const double hx = first_moment.x(), hy = first_moment.y(), hz = first_moment.z();
    const Eigen::Matrix3d& i = rotational;
    Vector6d r;  // in scalars, as crossMotion
    r[0] = i(0, 0) * wx + i(0, 1) * wy + i(0, 2) * wz + (hy * vz - hz * vy);
    r[1] = i(1, 0) * wx + i(1, 1) * wy + i(1, 2) * wz + (hz * vx - hx * vz);
    r[2] = i(2, 0) * wx + i(2, 1) * wy + i(2, 2) * wz + (hx * vy - hy * vx);
    r[3] = mass * vx - (hy * wz - hz * wy);
    r[4] = mass * vy - (hz * wx - hx * wz);
    r[5] = mass * vz - (hx * wy - hy * wx);
    return r;
  }

  SpatialInertia& operator+=(const SpatialInertia& o) {
    mass += o.mass;
    first_moment += o.first_moment;
    rotational += o.rotational;
    return *this;
  }

  // [I_O, [h]x; -[h]x, m 1]
  Matrix6d matrix() const {
    Matrix6d r;
    const Eigen::Matrix3d hx = skew(first_moment);
    r.topLeftCorner<3, 3>() = rotational;
    r.topRightCorner<3, 3>() = hx;
    r.bottomLeftCorner<3, 3>() = -hx;
    r.bottomRightCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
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

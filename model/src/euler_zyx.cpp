#include "aimpc/model/euler_zyx.h"

#include <algorithm>
#include <cmath>

namespace aimpc::model {
namespace {

Eigen::Matrix3d rotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return (Eigen::Matrix3d() << c, -s, 0, s, c, 0, 0, 0, 1).finished();
}
Eigen::Matrix3d rotY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return (Eigen::Matrix3d() << c, 0, s, 0, 1, 0, -s, 0, c).finished();
}
Eigen::Matrix3d rotX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  return (Eigen::Matrix3d() << 1, 0, 0, 0, c, -s, 0, s, c).finished();
}

}  // namespace

void eulerZyxTerms(double yaw, double pitch, double roll, bool with_derivatives, EulerZyxTerms& t) {
  const Eigen::Matrix3d rz = rotZ(yaw), ry = rotY(pitch), rx = rotX(roll);
  t.rotation.noalias() = rz * ry * rx;
  const double st = std::sin(pitch), ct = std::cos(pitch), sp = std::sin(roll), cp = std::cos(roll);
  t.rate_matrix << -st, 0, 1, ct * sp, cp, 0, ct * cp, -sp, 0;
  if (!with_derivatives) return;
  const Eigen::Matrix3d ez = (Eigen::Matrix3d() << 0, -1, 0, 1, 0, 0, 0, 0, 0).finished();
  const Eigen::Matrix3d ey = (Eigen::Matrix3d() << 0, 0, 1, 0, 0, 0, -1, 0, 0).finished();
  const Eigen::Matrix3d ex = (Eigen::Matrix3d() << 0, 0, 0, 0, 0, -1, 0, 1, 0).finished();
  t.drotation[0].noalias() = ez * t.rotation;
  t.drotation[1].noalias() = rz * ey * ry * rx;
  t.drotation[2].noalias() = t.rotation * ex;
  t.drate_matrix[0].setZero();
  t.drate_matrix[1] << -ct, 0, 0, -st * sp, 0, 0, -st * cp, 0, 0;
  t.drate_matrix[2] << 0, 0, 0, ct * cp, -sp, 0, -ct * sp, -cp, 0;
}

Eigen::Matrix3d rotationFromEulerZyx(double yaw, double pitch, double roll) {
  return rotZ(yaw) * rotY(pitch) * rotX(roll);
}

Eigen::Vector3d eulerZyxFromRotation(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return {std::atan2(r(1, 0), r(0, 0)), pitch, std::atan2(r(2, 1), r(2, 2))};
}

}  // namespace aimpc::model

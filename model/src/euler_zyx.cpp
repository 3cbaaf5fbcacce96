#include "aimpc/model/euler_zyx.h"

#include <algorithm>
#include <cmath>

namespace aimpc::model {
namespace {

Eigen::Matrix3d rotZ(double c, double s) {
  return (Eigen::Matrix3d() << c, -s, 0, s, c, 0, 0, 0, 1).finished();
}
Eigen::Matrix3d rotY(double c, double s) {
  return (Eigen::Matrix3d() << c, 0, s, 0, 1, 0, -s, 0, c).finished();
}
Eigen::Matrix3d rotX(double c, double s) {
  return (Eigen::Matrix3d() << 1, 0, 0, 0, c, -s, 0, s, c).finished();
}

}  // namespace

void eulerZyxTerms(double yaw, double pitch, double roll, bool with_derivatives, EulerZyxTerms& t) {
  const double c[3] = {std::cos(yaw), std::cos(pitch), std::cos(roll)};
  const double s[3] = {std::sin(yaw), std::sin(pitch), std::sin(roll)};
  eulerZyxTermsFromCosSin(c, s, with_derivatives, t);
}

void eulerZyxTermsFromCosSin(const double c[3], const double s[3], bool with_derivatives,
                             EulerZyxTerms& t) {
  const Eigen::Matrix3d rz = rotZ(c[0], s[0]), ry = rotY(c[1], s[1]), rx = rotX(c[2], s[2]);
  t.rotation.noalias() = rz * ry * rx;
  const double st = s[1], ct = c[1], sp = s[2], cp = c[2];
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
  return rotZ(std::cos(yaw), std::sin(yaw)) * rotY(std::cos(pitch), std::sin(pitch)) *
         rotX(std::cos(roll), std::sin(roll));
}

Eigen::Vector3d eulerZyxFromRotation(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return {std::atan2(r(1, 0), r(0, 0)), pitch, std::atan2(r(2, 1), r(2, 2))};
}

}  // namespace aimpc::model

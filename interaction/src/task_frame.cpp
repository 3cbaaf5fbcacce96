#include "aimpc/interaction/task_frame.h"

#include <Eigen/Geometry>

namespace aimpc::interaction {

bool taskFrameAlong(const Eigen::Vector3d& v, Eigen::Matrix3d& r_out) {
  const double n = v.norm();
  if (!std::isfinite(n) || n <= 0.0) return false;
  const Eigen::Vector3d t = v / n;
  Eigen::Vector3d radial = Eigen::Vector3d::UnitZ().cross(t);
  if (radial.norm() < 1e-6) radial = Eigen::Vector3d::UnitX().cross(t);
  radial.normalize();
  r_out.col(kTangential) = t;
  r_out.col(kRadial) = radial;
  r_out.col(kVertical) = t.cross(radial);
  return true;
}

}  // namespace aimpc::interaction

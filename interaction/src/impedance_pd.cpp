#include "aimpc/interaction/impedance_pd.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aimpc::interaction {
namespace {

void checkGains(const Eigen::Vector3d& g, const char* name) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(g[i]) || g[i] < 0.0) {
      std::string what("ImpedancePd: ");
      what.append(name).append("[").append(std::to_string(i)).append("] must be finite and >= 0");
      throw std::invalid_argument(what);
    }
}

}  // namespace

ImpedancePd::ImpedancePd(const Eigen::Vector3d& stiffness, const Eigen::Vector3d& damping)
    : stiffness_(stiffness), damping_(damping) {
  checkGains(stiffness, "stiffness");
  checkGains(damping, "damping");
}

bool ImpedancePd::force(const Eigen::Vector3d& x_d, const Eigen::Vector3d& xdot_d,
                        const Eigen::Vector3d& x, const Eigen::Vector3d& xdot,
                        const Eigen::Matrix3d& task_frame, Eigen::Vector3d& f_out) const {
  if (!x_d.allFinite() || !xdot_d.allFinite() || !x.allFinite() || !xdot.allFinite() ||
      !task_frame.allFinite())
    return false;
  const Eigen::Matrix3d gram = task_frame.transpose() * task_frame - Eigen::Matrix3d::Identity();
  if (!(gram.cwiseAbs().maxCoeff() <= kRotationTolerance)) return false;
  if (!(std::abs(task_frame.determinant() - 1.0) <= kRotationTolerance)) return false;
  const Eigen::Vector3d e_task = task_frame.transpose() * (x_d - x);
  const Eigen::Vector3d edot_task = task_frame.transpose() * (xdot_d - xdot);
  const Eigen::Vector3d f =
      task_frame * (stiffness_.cwiseProduct(e_task) + damping_.cwiseProduct(edot_task));
  if (!f.allFinite()) return false;  // overflow
  f_out = f;
  return true;
}

}  // namespace aimpc::interaction

#include "aimpc/mpc/policy.h"

#include <algorithm>

namespace aimpc::mpc {

int Policy::interval(double t, double& w) const {
  const int n = static_cast<int>(u.size());
  if (t <= times.front()) {
    w = 0.0;
    return 0;
  }
  if (t >= times.back()) {
    w = 1.0;
    return n - 1;
  }
  const int k =
      static_cast<int>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  w = (t - times[k]) / (times[k + 1] - times[k]);
  return std::min(k, n - 1);
}

void Policy::plannedState(double t, Eigen::Ref<Eigen::VectorXd> x_out) const {
  double w;
  const int k = interval(t, w);
  x_out = (1.0 - w) * x[k] + w * x[k + 1];
}

void Policy::plannedInput(double t, Eigen::Ref<Eigen::VectorXd> u_out) const {
  double w;
  u_out = u[interval(t, w)];
}

bool Policy::evaluate(double t, const Eigen::Ref<const Eigen::VectorXd>& x_measured,
                      Eigen::Ref<Eigen::VectorXd> u_out) const {
  if (empty()) return false;
  double w;
  const int k = interval(t, w);
  const Eigen::VectorXd &xa = x[k], &xb = x[k + 1];
  const Eigen::MatrixXd& gain = gains[k];
  u_out = u[k];
  const int nx = static_cast<int>(xa.size());
  for (int j = 0; j < nx; ++j) {
    const double dx = x_measured[j] - ((1.0 - w) * xa[j] + w * xb[j]);
    u_out += gain.col(j) * dx;
  }
  return u_out.allFinite();
}

}  // namespace aimpc::mpc

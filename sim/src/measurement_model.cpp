#include "aimpc/sim/measurement_model.h"

namespace aimpc::sim {

MeasurementModel::MeasurementModel(const model::RobotModel& planning, const SimProfile& p,
                                   unsigned seed)
    : position_sigma_(Eigen::VectorXd::Constant(planning.nv(), p.encoder_noise)),
      velocity_sigma_(Eigen::VectorXd::Constant(planning.nv(), p.encoder_rate_noise)),
      bias_(Eigen::VectorXd::Zero(planning.nu())),
      torque_sigma_(p.torque_noise),
      rng_(seed) {
  if (planning.hasOmniwheels()) {
    const auto& w = planning.omniwheels();
    for (int i : {w.dof_x, w.dof_y}) {
      position_sigma_[i] = p.odometry_position_noise;
      velocity_sigma_[i] = p.odometry_velocity_noise;
    }
    for (int i : {w.dof_yaw, w.dof_pitch, w.dof_roll}) {
      position_sigma_[i] = p.imu_angle_noise;
      velocity_sigma_[i] = p.imu_rate_noise;
    }
  }
  std::uniform_int_distribution<int> sign(0, 1);
  for (int k = 0; k < planning.nu(); ++k)
    bias_[k] = (sign(rng_) ? 1.0 : -1.0) * p.torque_bias;
}

void MeasurementModel::measureState(const Eigen::Ref<const Eigen::VectorXd>& x_true,
                                    Eigen::Ref<Eigen::VectorXd> x_measured) {
  const int nv = static_cast<int>(position_sigma_.size());
  for (int i = 0; i < nv; ++i) {
    x_measured[i] = x_true[i] + (position_sigma_[i] > 0 ? position_sigma_[i] * normal_(rng_) : 0);
    x_measured[nv + i] =
        x_true[nv + i] + (velocity_sigma_[i] > 0 ? velocity_sigma_[i] * normal_(rng_) : 0);
  }
}

void MeasurementModel::measureTorques(const Eigen::Ref<const Eigen::VectorXd>& tau,
                                      Eigen::Ref<Eigen::VectorXd> out) {
  for (int k = 0; k < tau.size(); ++k)
    out[k] = tau[k] + bias_[k] + (torque_sigma_ > 0 ? torque_sigma_ * normal_(rng_) : 0.0);
}

}  // namespace aimpc::sim

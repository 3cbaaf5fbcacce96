#include "aimpc/model/robot_data.h"

namespace aimpc::model {

RobotData::RobotData(const RobotModel& model)
    : rotation(model.nv(), Eigen::Matrix3d::Identity()),
      position(model.nv(), Eigen::Vector3d::Zero()),
      motion_subspace(model.nv(), Vector6d::Zero()),
      inertia(model.nv()),
      velocity(model.nv(), Vector6d::Zero()),
      momentum(model.nv(), Vector6d::Zero()),
      acceleration(model.nv(), Vector6d::Zero()),
      subtree_force(model.nv(), Vector6d::Zero()),
      subtree_inertia(model.nv()),
      subtree_momentum(model.nv(), Vector6d::Zero()),
      subtree_inertia_rate(model.nv(), Matrix6d::Zero()),
      psi(model.nv(), Vector6d::Zero()),
      xi(model.nv(), Vector6d::Zero()),
      gamma(model.nv(), Vector6d::Zero()),
      delta(model.nv(), Vector6d::Zero()),
      inertia_s(model.nv(), Vector6d::Zero()),
      inertia_rate_s(model.nv(), Vector6d::Zero()),
      tau(Eigen::VectorXd::Zero(model.nv())),
      bias(Eigen::VectorXd::Zero(model.nv())),
      gravity_torque(Eigen::VectorXd::Zero(model.nv())),
      coriolis_transpose_velocity(Eigen::VectorXd::Zero(model.nv())),
      mass_matrix(Eigen::MatrixXd::Zero(model.nv(), model.nv())),
      dtau_dq(Eigen::MatrixXd::Zero(model.nv(), model.nv())),
      dtau_dv(Eigen::MatrixXd::Zero(model.nv(), model.nv())),
      actuation(Eigen::MatrixXd::Zero(model.nv(), model.nu())),
      actuation_force(Eigen::VectorXd::Zero(model.nv())),
      dactuation_dq(Eigen::MatrixXd::Zero(model.nv(), model.nv())),
      mass_factor(Eigen::MatrixXd::Zero(model.nv(), model.nv())),
      mass_factor_inv_diag(Eigen::VectorXd::Zero(model.nv())),
      external_force(Eigen::VectorXd::Zero(model.nv())),
      qdd(Eigen::VectorXd::Zero(model.nv())),
      rhs(model.nv(), 2 * model.nv() + model.nu()) {}

}  // namespace aimpc::model

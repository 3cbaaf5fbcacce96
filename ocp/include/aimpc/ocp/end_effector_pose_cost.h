// End-effector pose cost of paper eq. 1: |chi_d [-] chi|^2_Qee, with chi the pose of a robot
// frame (the grasp site). Error e = [p_d - p; e_O] (6), with the quaternion orientation error of
// Siciliano et al. (2010), eq. 3.91: e_O = eta eps_d - eta_d eps + eps x eps_d for the current
// (eta, eps) and desired (eta_d, eps_d) unit quaternions; e_O = 0 at the target and
// |e_O| = sin(angle / 2) for a rotation error of `angle`. Weights Qee = diag(position [1/m^2],
// orientation) applied as r = Qee^(1/2) e; Gauss-Newton Hessian 2 J_r^T J_r with
// de_p/dq = -J_p and de_O/dq = L(q, q_d) J_r (world-frame angular Jacobian), L derived from
// qdot = 1/2 [0; omega] (x) q. Depends on q only (the first nq entries of x).
#pragma once

#include <Eigen/Core>

#include "aimpc/model/robot_model.h"
#include "aimpc/ocp/cost.h"

namespace aimpc::ocp {

// e_O for current and desired quaternions (w, x, y, z).
Eigen::Vector3d quaternionError(const Eigen::Vector4d& q, const Eigen::Vector4d& q_desired);

class EndEffectorPoseCost : public CostTerm {
 public:
  // weights: 6 values (position xyz, orientation xyz), >= 0. Throws std::invalid_argument for a
  // missing frame or bad weights.
  EndEffectorPoseCost(std::string name, const model::RobotModel& model, const std::string& frame,
                      const Eigen::Matrix<double, 6, 1>& weights);
  std::unique_ptr<CostData> createData() const override;
  double value(CostData& data, const Reference& ref, double t, ConstVectorRef x,
               ConstVectorRef u) const override;
  void addQuadratic(CostData& data, const Reference& ref, double t, ConstVectorRef x,
                    ConstVectorRef u, double scale, QuadraticApproximation& q) const override;
  int residualSize() const override { return 6; }
  void residual(CostData& data, const Reference& ref, double t, ConstVectorRef x, ConstVectorRef u,
                VectorRef r) const override;

 private:
  const model::RobotModel& model_;
  int frame_;
  Eigen::Matrix<double, 6, 1> sqrt_weights_;
};

}  // namespace aimpc::ocp

// ZYX Euler angles (yaw psi, pitch theta, roll phi) of the ballbot base, DESIGN.md section 4:
//   R_WB = Rz(psi) Ry(theta) Rx(phi),
//   omega_B = E_B(theta, phi) [psidot, thetadot, phidot]^T  (body-frame angular velocity),
//   E_B = [[-s_theta, 0, 1], [c_theta s_phi, c_phi, 0], [c_theta c_phi, -s_phi, 0]].
// Angles [rad]; singular at theta = +-pi/2 (never reached by a balancing robot).
#pragma once

#include <Eigen/Core>

namespace aimpc::model {

struct EulerZyxTerms {
  Eigen::Matrix3d rotation;         // R_WB
  Eigen::Matrix3d rate_matrix;      // E_B
  Eigen::Matrix3d drotation[3];     // dR_WB / d(psi, theta, phi)
  Eigen::Matrix3d drate_matrix[3];  // dE_B / d(psi, theta, phi)
};

// Fills rotation and rate_matrix, and the derivatives when with_derivatives.
void eulerZyxTerms(double yaw, double pitch, double roll, bool with_derivatives,
                   EulerZyxTerms& out);
// The same from the angles' cosines and sines (c[0], s[0]: yaw; [1] pitch; [2] roll), when
// they are at hand (the kinematics' joint_cos, joint_sin).
void eulerZyxTermsFromCosSin(const double c[3], const double s[3], bool with_derivatives,
                             EulerZyxTerms& out);
Eigen::Matrix3d rotationFromEulerZyx(double yaw, double pitch, double roll);
// (yaw, pitch, roll) of a rotation matrix, pitch in [-pi/2, pi/2].
Eigen::Vector3d eulerZyxFromRotation(const Eigen::Matrix3d& r);

}  // namespace aimpc::model

// Time-indexed references of the cost of paper eq. 1: state x_d(t), input u_d(t) and
// end-effector pose chi_d(t) (position [m], unit quaternion (w, x, y, z), world frame).
// Knots are (t_i, value_i) with strictly increasing t_i [s]; between knots values are linear
// (quaternions: normalized linear interpolation along the shorter arc); before the first and
// after the last knot they are held. Evaluation does not allocate. Setting knots reuses the
// storage when the number of knots does not grow past the reserved capacity.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "aimpc/ocp/types.h"

namespace aimpc::ocp {

class Reference {
 public:
  Reference() = default;
  Reference(int nx, int nu, int capacity = 64);

  int nx() const { return nx_; }
  int nu() const { return nu_; }
  int size() const { return static_cast<int>(times_.size()); }
  bool hasPose() const { return has_pose_; }

  // Replaces all knots. Throws std::invalid_argument on inconsistent sizes, non-increasing or
  // non-finite times or values (the message names the knot).
  void setStateInput(const std::vector<double>& times, const std::vector<Vector>& states,
                     const std::vector<Vector>& inputs);
  // A constant reference.
  void setConstant(const Vector& state, const Vector& input);
  // End-effector pose knots (times independent of the state knots).
  void setPose(const std::vector<double>& times, const std::vector<Eigen::Vector3d>& positions,
               const std::vector<Eigen::Vector4d>& quaternions);
  void clearPose() { has_pose_ = false; }

  void state(double t, VectorRef out) const;
  void input(double t, VectorRef out) const;
  Eigen::Vector3d position(double t) const;
  Eigen::Vector4d quaternion(double t) const;  // (w, x, y, z), unit

 private:
  int nx_ = 0, nu_ = 0;
  std::vector<double> times_;
  std::vector<Vector> states_, inputs_;
  bool has_pose_ = false;
  std::vector<double> pose_times_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<Eigen::Vector4d> quaternions_;
};

// Index i and weight w in [0, 1] such that t lies between knots i and i + 1 (held at the ends).
void interpolationIndex(const std::vector<double>& times, double t, int& i, double& w);

}  // namespace aimpc::ocp

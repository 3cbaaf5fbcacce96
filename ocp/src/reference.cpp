#include "aimpc/ocp/reference.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aimpc::ocp {
namespace {

void checkTimes(const std::vector<double>& times, const char* what) {
  if (times.empty()) throw std::invalid_argument(std::string("Reference: no ") + what + " knots");
  for (size_t i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i]))
      throw std::invalid_argument("Reference: " + std::string(what) + " knot " + std::to_string(i) +
                                  " has a non-finite time");
    if (i > 0 && !(times[i] > times[i - 1]))
      throw std::invalid_argument("Reference: " + std::string(what) + " knot " + std::to_string(i) +
                                  " time is not increasing");
  }
}

}  // namespace

void interpolationIndex(const std::vector<double>& times, double t, int& i, double& w) {
  const int n = static_cast<int>(times.size());
  if (n == 1 || t <= times.front()) {
    i = 0;
    w = 0.0;
    return;
  }
  if (t >= times.back()) {
    i = n - 2;
    w = 1.0;
    return;
  }
  i = static_cast<int>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  w = (t - times[i]) / (times[i + 1] - times[i]);
}

Reference::Reference(int nx, int nu, int capacity) : nx_(nx), nu_(nu) {
  times_.reserve(capacity);
  states_.reserve(capacity);
  inputs_.reserve(capacity);
  pose_times_.reserve(capacity);
  positions_.reserve(capacity);
  quaternions_.reserve(capacity);
  setConstant(Vector::Zero(nx), Vector::Zero(nu));
}

void Reference::setStateInput(const std::vector<double>& times, const std::vector<Vector>& states,
                              const std::vector<Vector>& inputs) {
  checkTimes(times, "state");
  if (states.size() != times.size() || inputs.size() != times.size())
    throw std::invalid_argument("Reference: times, states and inputs differ in length");
  for (size_t i = 0; i < times.size(); ++i) {
    if (states[i].size() != nx_ || inputs[i].size() != nu_)
      throw std::invalid_argument("Reference: knot " + std::to_string(i) + " has wrong size");
    if (!states[i].allFinite() || !inputs[i].allFinite())
      throw std::invalid_argument("Reference: knot " + std::to_string(i) + " is not finite");
  }
  times_ = times;
  states_ = states;
  inputs_ = inputs;
}

void Reference::setConstant(const Vector& state, const Vector& input) {
  setStateInput({0.0}, {state}, {input});
}

void Reference::setPose(const std::vector<double>& times,
                        const std::vector<Eigen::Vector3d>& positions,
                        const std::vector<Eigen::Vector4d>& quaternions) {
  checkTimes(times, "pose");
  if (positions.size() != times.size() || quaternions.size() != times.size())
    throw std::invalid_argument("Reference: pose times, positions and quaternions differ");
  for (size_t i = 0; i < times.size(); ++i) {
    if (!positions[i].allFinite() || !quaternions[i].allFinite() ||
        std::abs(quaternions[i].norm() - 1.0) > 1e-6)
      throw std::invalid_argument("Reference: pose knot " + std::to_string(i) +
                                  " is not finite or its quaternion is not unit");
  }
  pose_times_ = times;
  positions_ = positions;
  quaternions_ = quaternions;
  has_pose_ = true;
}

namespace {
// Linear interpolation of vector knots at t (held at the ends).
void interpolate(const std::vector<double>& times, const std::vector<Vector>& values, double t,
                 VectorRef out) {
  int i;
  double w;
  interpolationIndex(times, t, i, w);
  if (times.size() == 1)
    out = values[0];
  else
    out = (1.0 - w) * values[i] + w * values[i + 1];
}
}  // namespace

void Reference::state(double t, VectorRef out) const {
  interpolate(times_, states_, t, out);
}

void Reference::input(double t, VectorRef out) const {
  interpolate(times_, inputs_, t, out);
}

Eigen::Vector3d Reference::position(double t) const {
  if (!has_pose_) return Eigen::Vector3d::Zero();
  int i;
  double w;
  interpolationIndex(pose_times_, t, i, w);
  if (pose_times_.size() == 1) return positions_[0];
  return (1.0 - w) * positions_[i] + w * positions_[i + 1];
}

Eigen::Vector4d Reference::quaternion(double t) const {
  if (!has_pose_) return Eigen::Vector4d(1, 0, 0, 0);
  int i;
  double w;
  interpolationIndex(pose_times_, t, i, w);
  if (pose_times_.size() == 1) return quaternions_[0];
  Eigen::Vector4d a = quaternions_[i], b = quaternions_[i + 1];
  if (a.dot(b) < 0.0) b = -b;
  return ((1.0 - w) * a + w * b).normalized();
}

}  // namespace aimpc::ocp

// Small dynamics for solver tests: a linear system xdot = A x + B u and a torque-driven
// pendulum (angle from upright: theta = 0 is up, pi hangs down).
#pragma once

#include <cmath>
#include <limits>

#include "aimpc/ocp/dynamics.h"

namespace aimpc::testing {

class LinearDynamics : public ocp::Dynamics {
 public:
  LinearDynamics(Eigen::MatrixXd a, Eigen::MatrixXd b) : a_(std::move(a)), b_(std::move(b)) {}
  int nx() const override { return static_cast<int>(a_.rows()); }
  int nu() const override { return static_cast<int>(b_.cols()); }
  std::unique_ptr<ocp::DynamicsData> createData() const override {
    return std::make_unique<ocp::DynamicsData>();
  }
  bool flow(ocp::DynamicsData&, double, ocp::ConstVectorRef x, ocp::ConstVectorRef u,
            ocp::VectorRef xdot) const override {
    xdot.noalias() = a_ * x;
    xdot.noalias() += b_ * u;
    return true;
  }
  bool linearize(ocp::DynamicsData& d, double t, ocp::ConstVectorRef x, ocp::ConstVectorRef u,
                 ocp::VectorRef xdot, ocp::MatrixRef a, ocp::MatrixRef b) const override {
    a = a_;
    b = b_;
    return flow(d, t, x, u, xdot);
  }

 private:
  Eigen::MatrixXd a_, b_;
};

// m l^2 thetadd = m g l sin(theta) - damping thetad + u; x = [theta, thetad], u = torque.
class PendulumDynamics : public ocp::Dynamics {
 public:
  double mass = 1.0, length = 1.0, gravity = 9.81, damping = 0.1;
  bool inject_nan = false;  // makes every evaluation return NaN
  // The next nan_evaluations evaluations return NaN (a transient fault), then normal ones.
  mutable int nan_evaluations = 0;
  double nan_from_time = std::numeric_limits<double>::infinity();  // NaN at t >= this [s]
  // a NaN in df/dx (the flow stays finite) at t < this [s]
  double nan_jacobian_before_time = -std::numeric_limits<double>::infinity();
  int nx() const override { return 2; }
  int nu() const override { return 1; }
  std::unique_ptr<ocp::DynamicsData> createData() const override {
    return std::make_unique<ocp::DynamicsData>();
  }
  bool flow(ocp::DynamicsData&, double t, ocp::ConstVectorRef x, ocp::ConstVectorRef u,
            ocp::VectorRef xdot) const override {
    const double ml2 = mass * length * length;
    xdot[0] = x[1];
    xdot[1] = (mass * gravity * length * std::sin(x[0]) - damping * x[1] + u[0]) / ml2;
    if (inject_nan || t >= nan_from_time) xdot[1] = std::nan("");
    if (nan_evaluations > 0) {
      --nan_evaluations;
      xdot[1] = std::nan("");
    }
    return true;
  }
  bool linearize(ocp::DynamicsData& d, double t, ocp::ConstVectorRef x, ocp::ConstVectorRef u,
                 ocp::VectorRef xdot, ocp::MatrixRef a, ocp::MatrixRef b) const override {
    const double ml2 = mass * length * length;
    a << 0, 1, mass * gravity * length * std::cos(x[0]) / ml2, -damping / ml2;
    b << 0, 1 / ml2;
    if (t < nan_jacobian_before_time) a(1, 0) = std::nan("");
    return flow(d, t, x, u, xdot);
  }
};

}  // namespace aimpc::testing

#include "aimpc/control/fallback_balancer.h"

#include <fmt/format.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "aimpc/model/actuation.h"
#include "aimpc/model/forward_dynamics.h"
#include "aimpc/model/inverse_dynamics.h"

namespace aimpc::control {
namespace {

// Zero-order-hold discretization by the truncated exponential series (h |A| is small at the
// control period).
void discretize(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double h, Eigen::MatrixXd& ad,
                Eigen::MatrixXd& bd) {
  const int n = static_cast<int>(a.rows());
  Eigen::MatrixXd term = Eigen::MatrixXd::Identity(n, n);  // (A h)^k / k!
  Eigen::MatrixXd integral = Eigen::MatrixXd::Identity(n, n) * h;
  ad = term;
  for (int k = 1; k <= 6; ++k) {
    term = term * a * (h / k);
    ad += term;
    integral += term * (h / (k + 1));
  }
  bd = integral * b;
}

// Structured doubling for X = Q + A^T X A - A^T X B (R + B^T X B)^-1 B^T X A.
bool solveDare(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& q,
               const Eigen::MatrixXd& r, Eigen::MatrixXd& x) {
  const int n = static_cast<int>(a.rows());
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd ak = a, gk = b * r.ldlt().solve(b.transpose()), hk = q;
  for (int it = 0; it < 100; ++it) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(id + gk * hk);
    const Eigen::MatrixXd w_a = lu.solve(ak), w_g = lu.solve(gk);
    const Eigen::MatrixXd h_next = hk + ak.transpose() * hk * w_a;
    gk = gk + ak * w_g * ak.transpose();
    ak = ak * w_a;
    const double change = (h_next - hk).norm() / std::max(1.0, h_next.norm());
    hk = h_next;
    if (!hk.allFinite()) return false;
    if (change < 1e-13) break;
  }
  x = 0.5 * (hk + hk.transpose());
  return x.allFinite();
}

}  // namespace

FallbackBalancer::FallbackBalancer(const model::RobotModel& model, const Eigen::VectorXd& x_start,
                                   double control_period, const FallbackSettings& s)
    : model_(model), data_(model) {
  const int nv = model.nv(), nx = model.nx(), nu = model.nu();
  if (x_start.size() != nx || !x_start.allFinite())
    throw std::invalid_argument(
        fmt::format("FallbackBalancer: the start state must be finite and of size {}, got size {}",
                    nx, x_start.size()));
  if (!(control_period > 0.0 && std::isfinite(control_period)))
    throw std::invalid_argument(
        fmt::format("FallbackBalancer: control_period = {} must be > 0", control_period));

  limits_.resize(nu);
  for (int k = 0; k < nu; ++k)
    limits_[k] = model.input(k).limit;
  q_ = Eigen::MatrixXd::Zero(nx, nx);
  for (int i = 0; i < nv; ++i) {
    double wp = s.joint_position, wv = s.joint_velocity;
    if (model.hasOmniwheels()) {
      const auto& w = model.omniwheels();
      if (i == w.dof_x || i == w.dof_y) wp = s.ball_position, wv = s.ball_velocity;
      if (i == w.dof_pitch || i == w.dof_roll) wp = s.base_angle, wv = s.base_rate;
      if (i == w.dof_yaw) wp = s.yaw, wv = s.yaw_rate;
    }
    q_(i, i) = wp;
    q_(nv + i, nv + i) = wv;
  }
  r_ = Eigen::MatrixXd::Zero(nu, nu);
  for (int k = 0; k < nu; ++k)
    r_(k, k) = s.input_weight / (limits_[k] * limits_[k]);

  x_hold_ = x_start;
  x_hold_.tail(nv).setZero();
  const Eigen::MatrixXd st = model::actuationMatrix(model, data_, x_hold_.head(nv));
  actuation_pinv_ = st.completeOrthogonalDecomposition().pseudoInverse();
  const int unknowns = nu + (model.hasOmniwheels() ? 2 : 0);
  square_ = unknowns == nv;
  jac_ = Eigen::MatrixXd::Zero(nv, nv);
  lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>(nv);
  u_hold_ = Eigen::VectorXd::Zero(nu);
  q_eq_.resize(nv);
  res_.resize(nv);
  res_eps_.resize(nv);
  step_.resize(nv);
  offset_ = Eigen::VectorXd::Zero(nv);
  equilibrium();
  if (!x_hold_.allFinite() || !u_hold_.allFinite())
    throw std::invalid_argument("FallbackBalancer: no equilibrium found at the start pose");

  Eigen::MatrixXd a(nx, nx), b(nx, nu);
  if (!model::stateSpaceJacobians(model, data_, x_hold_, u_hold_, a, b) || !a.allFinite() ||
      !b.allFinite())
    throw std::invalid_argument(
        "FallbackBalancer: the planning model cannot be linearized at the start state");
  discretize(a, b, control_period, a_d_, b_d_);
  if (!solveDare(a_d_, b_d_, q_, r_, p_))
    throw std::invalid_argument(
        "FallbackBalancer: the Riccati equation of the upright linearization has no finite "
        "solution (is the robot controllable from its inputs?)");
  k_ = (r_ + b_d_.transpose() * p_ * b_d_).ldlt().solve(b_d_.transpose() * p_ * a_d_);
  dx_.resize(nx);
}

void FallbackBalancer::residual(const Eigen::VectorXd& q, Eigen::VectorXd& out) {
  out.noalias() = model::actuationMatrix(model_, data_, q) * u_hold_;
  out -= model::gravityForces(model_, data_, q);
  out += offset_;
}

void FallbackBalancer::equilibrium() {
  const int nv = model_.nv(), nu = model_.nu();
  if (!square_) {
    u_hold_.noalias() = actuation_pinv_ * model::gravityForces(model_, data_, x_hold_.head(nv));
    u_hold_.noalias() -= actuation_pinv_ * offset_;
    return;
  }
  const bool tilt = model_.hasOmniwheels();
  const int pitch = tilt ? model_.omniwheels().dof_pitch : -1;
  const int roll = tilt ? model_.omniwheels().dof_roll : -1;
  if (!u_hold_.allFinite()) u_hold_.setZero();
  const double eps = 1e-7;
  for (int it = 0; it < 20; ++it) {
    q_eq_ = x_hold_.head(nv);
    residual(q_eq_, res_);
    if (res_.norm() < 1e-10) break;
    jac_.leftCols(nu) = model::actuationMatrix(model_, data_, q_eq_);
    if (tilt) {
      for (int j = 0; j < 2; ++j) {
        const int dof = j == 0 ? pitch : roll;
        q_eq_[dof] += eps;
        residual(q_eq_, res_eps_);
        q_eq_[dof] -= eps;
        jac_.col(nu + j) = (res_eps_ - res_) / eps;
      }
    }
    lu_.compute(jac_);
    step_.noalias() = lu_.solve(res_);
    u_hold_ -= step_.head(nu);
    if (tilt) {
      x_hold_[pitch] -= step_[nu];
      x_hold_[roll] -= step_[nu + 1];
    }
  }
}

void FallbackBalancer::engage(const Eigen::VectorXd& x, const Eigen::VectorXd& offset) {
  const int nv = model_.nv();
  if (x.size() != x_hold_.size() || !x.allFinite()) return;  // keep the previous hold
  if (offset.size() == nv && offset.allFinite())
    offset_ = offset;
  else
    offset_.setZero();
  x_hold_ = x;
  x_hold_.tail(nv).setZero();
  equilibrium();
  if (!x_hold_.allFinite() || !u_hold_.allFinite()) {  // Newton failed: hold upright instead
    x_hold_ = x;
    x_hold_.tail(nv).setZero();
    if (model_.hasOmniwheels()) {
      x_hold_[model_.omniwheels().dof_pitch] = 0.0;
      x_hold_[model_.omniwheels().dof_roll] = 0.0;
    }
    u_hold_.noalias() = actuation_pinv_ * model::gravityForces(model_, data_, x_hold_.head(nv));
  }
}

bool FallbackBalancer::control(const Eigen::VectorXd& x, Eigen::Ref<Eigen::VectorXd> u) const {
  if (x.size() != x_hold_.size() || !x.allFinite()) {
    u.setZero();
    return false;
  }
  dx_ = x - x_hold_;
  u = u_hold_;
  u.noalias() -= k_ * dx_;
  if (!u.allFinite()) {
    u.setZero();
    return false;
  }
  for (int k = 0; k < u.size(); ++k)
    u[k] = std::clamp(u[k], -limits_[k], limits_[k]);
  return true;
}

}  // namespace aimpc::control

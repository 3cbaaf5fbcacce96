// Classical Runge-Kutta (RK4) step of xdot = f(t, x, u) with u held over the step (zero-order
// hold), and its exact derivatives: the discrete Jacobians are those of this very step
// (chain rule through the four stages), so the LQ model of the SLQ solver is consistent with
// its rollout:
//   k1 = f(x), k2 = f(x + h/2 k1), k3 = f(x + h/2 k2), k4 = f(x + h k3),
//   x+ = x + h/6 (k1 + 2 k2 + 2 k3 + k4),
//   dk2/dx = A2 (I + h/2 dk1/dx), dk2/du = A2 h/2 dk1/du + B2, ... (A_i, B_i at stage i).
// h [s] > 0. Workspace preallocated for (nx, nu); no allocation per step.
//
// Composite RK4: an interval of length h integrated with n equal RK4 substeps of h / n, u held
// over the whole interval; its Jacobians by the chain rule over the substeps,
//   ad = Ad_n ... Ad_1,   bd = sum_i (Ad_n ... Ad_{i+1}) Bd_i.
// Explicit RK4 is stable on a real mode lambda < 0 only for |lambda| h < 2.785; a long interval
// of a stiff closed loop (an identified damping of 60-100 N s/m on a light end effector, high
// Riccati gains) diverges to non-finite states, which the substeps avoid.
#pragma once

#include "aimpc/model/all_finite.h"
#include "aimpc/ocp/dynamics.h"

namespace aimpc::solver {

struct Rk4Workspace {
  Rk4Workspace(int nx, int nu);
  Eigen::VectorXd k1, k2, k3, k4, xs;
  Eigen::MatrixXd a, b, dkx, dku, dkx_prev, dku_prev, tmp_x, tmp_u;
  // composite steps
  Eigen::VectorXd x_sub;
  Eigen::MatrixXd sub_a, sub_b, acc_x, acc_u;
};

// Substeps for an interval h [s] so that none is longer than max_step [s]: ceil(h / max_step),
// at least 1; max_step <= 0 means no limit (1).
int rk4Substeps(double h, double max_step);

// x_next = x + h/6 (...). Returns false when f fails or the result is not finite.
bool rk4Step(const ocp::Dynamics& f, ocp::DynamicsData& data, double t, ocp::ConstVectorRef x,
             ocp::ConstVectorRef u, double h, Rk4Workspace& w, ocp::VectorRef x_next);
// The same step and its Jacobians ad = dx_next/dx (nx x nx), bd = dx_next/du (nx x nu).
bool rk4StepDerivatives(const ocp::Dynamics& f, ocp::DynamicsData& data, double t,
                        ocp::ConstVectorRef x, ocp::ConstVectorRef u, double h, Rk4Workspace& w,
                        ocp::VectorRef x_next, ocp::MatrixRef ad, ocp::MatrixRef bd);

// Composite RK4 over [t, t + h] with `substeps` >= 1 substeps (substeps = 1: rk4Step).
bool rk4Integrate(const ocp::Dynamics& f, ocp::DynamicsData& data, double t, ocp::ConstVectorRef x,
                  ocp::ConstVectorRef u, double h, int substeps, Rk4Workspace& w,
                  ocp::VectorRef x_next);
// The same and its exact Jacobians (chain rule over the substeps).
bool rk4IntegrateDerivatives(const ocp::Dynamics& f, ocp::DynamicsData& data, double t,
                             ocp::ConstVectorRef x, ocp::ConstVectorRef u, double h, int substeps,
                             Rk4Workspace& w, ocp::VectorRef x_next, ocp::MatrixRef ad,
                             ocp::MatrixRef bd);
// Composite RK4 whose stage 2 of every substep i (its midpoint: time t + i hs + hs/2, state
// x_i + hs/2 k1) is evaluated by at_midpoint(i, ts, xs, k) -> bool instead of f.flow(); the
// callback writes f(ts, xs, u) into k (e.g. with f.linearize(), whose xdot is flow()'s: the end
// state is then rk4Integrate's, bit for bit). With x_next it integrates to the end; without, it
// stops after the last substep's midpoint. False when f or the callback fails or a state is not
// finite.
// rk4Step and rk4Integrate are this loop with f.flow() at the midpoints. (Out: Eigen::VectorXd or
// ocp::VectorRef.)
template <class AtMidpoint, class Out>
bool rk4IntegrateThroughMidpoints(const ocp::Dynamics& f, ocp::DynamicsData& data, double t,
                                  ocp::ConstVectorRef x, ocp::ConstVectorRef u, double h,
                                  int substeps, Rk4Workspace& w, Out* x_next,
                                  AtMidpoint&& at_midpoint) {
  const int n = substeps < 1 ? 1 : substeps;
  const double hs = h / n;
  w.x_sub = x;
  for (int i = 0; i < n; ++i) {
    const double ti = t + i * hs;
    if (!f.flow(data, ti, w.x_sub, u, w.k1)) return false;
    w.xs = w.x_sub + 0.5 * hs * w.k1;
    if (!at_midpoint(i, ti + 0.5 * hs, w.xs, w.k2)) return false;
    if (!x_next && i == n - 1) return true;
    w.xs = w.x_sub + 0.5 * hs * w.k2;
    if (!f.flow(data, ti + 0.5 * hs, w.xs, u, w.k3)) return false;
    w.xs = w.x_sub + hs * w.k3;
    if (!f.flow(data, ti + hs, w.xs, u, w.k4)) return false;
    w.x_sub = w.x_sub + (hs / 6.0) * (w.k1 + 2.0 * w.k2 + 2.0 * w.k3 + w.k4);
    if (!model::allFinite(w.x_sub)) return false;
  }
  *x_next = w.x_sub;
  return true;
}

// rk4Integrate (the same x_next, bit for bit) that also stores the midpoint state of every
// substep i into x_mid[i] (x_mid: an array of `substeps` vectors of size nx), at the time
// rk4SubstepMidpointTime(t, h, substeps, i), so that another thread can linearize there
// without integrating to it.
bool rk4IntegrateRecordingMidpoints(const ocp::Dynamics& f, ocp::DynamicsData& data, double t,
                                    ocp::ConstVectorRef x, ocp::ConstVectorRef u, double h,
                                    int substeps, Rk4Workspace& w, Eigen::VectorXd& x_next,
                                    Eigen::VectorXd* x_mid);
// t + i hs + hs / 2 [s], computed as rk4IntegrateThroughMidpoints does (hs = h / substeps).
inline double rk4SubstepMidpointTime(double t, double h, int substeps, int i) {
  const double hs = h / (substeps < 1 ? 1 : substeps);
  const double ti = t + i * hs;
  return ti + 0.5 * hs;
}

}  // namespace aimpc::solver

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
// Composite RK4 whose stage at the interval's midpoint t + h/2 is evaluated with f.linearize():
// a (nx x nx) = df/dx and b (nx x nu) = df/du there, on the RK4 trajectory (stage 2 of substep
// (n - 1) / 2 for odd n, stage 1 of substep n / 2 for even n). With x_next it integrates to the
// end (the same x_next as rk4Integrate, bit for bit: a Dynamics' linearize() gives flow()'s
// xdot); without, it stops at the midpoint.
bool rk4IntegrateLinearizingMidpoint(const ocp::Dynamics& f, ocp::DynamicsData& data, double t,
                                     ocp::ConstVectorRef x, ocp::ConstVectorRef u, double h,
                                     int substeps, Rk4Workspace& w, Eigen::VectorXd* x_next,
                                     ocp::MatrixRef a, ocp::MatrixRef b);
// rk4Integrate (the same x_next, bit for bit) that also stores the state of that midpoint stage
// into x_mid (nx), at the time rk4MidpointTime(t, h, substeps), so that another thread can
// linearize there without integrating to it.
bool rk4IntegrateRecordingMidpoint(const ocp::Dynamics& f, ocp::DynamicsData& data, double t,
                                   ocp::ConstVectorRef x, ocp::ConstVectorRef u, double h,
                                   int substeps, Rk4Workspace& w, Eigen::VectorXd& x_next,
                                   Eigen::VectorXd& x_mid);
double rk4MidpointTime(double t, double h, int substeps);

}  // namespace aimpc::solver

// The discrete model of one interval [t, t + h] of the horizon grid, shared by the SLQ and SQP
// solvers: the end state F(x, u) of composite RK4 with `substeps` substeps (u held over the
// interval, rk4.h) and its LQ model (ad = dF/dx, nx x nx; bd = dF/du, nx x nu), either
//   kExactRk4:        the exact Jacobians of that composite RK4 step, or
//   kNodeExponential: on substepped intervals (substeps > 1) one linearization (A, B) of f at
//                     the start node, discretized for a zero-order hold (zoh_discretization.h:
//                     ad = e^{A h}, bd = h phi1(A h) B), stable for any stiffness; one-substep
//                     intervals keep the exact RK4 Jacobians.
//   kNodeRk4:         on every interval one linearization (A, B) of f at the start node, and the
//                     Jacobians of RK4 on that linear system, exact for linear dynamics:
//                     per substep hs = h / n, X = A hs, Phi = I + X + X^2/2 + X^3/6 + X^4/24,
//                     Gamma = hs (I + X/2 + X^2/6 + X^3/24) B (Horner: three products), over the
//                     substeps ad = Phi^n, bd = sum_j Phi^j Gamma. One dynamics derivative per
//                     interval instead of 4 per substep; it neglects how A and B change across
//                     the stages (an O(h^2) error in ad, bd; the end state F stays composite
//                     RK4 of the nonlinear dynamics). Stable where RK4 is.
//   kMidpointRk4:     the same Jacobians of RK4 on a linear system, but per RK4 substep, with
//                     (A_i, B_i) taken at substep i's midpoint t_i + hs/2 on its RK4 trajectory
//                     (its stage 2): the linearization replaces the flow of that stage (rk4.h),
//                     so a substep costs one dynamics derivative and 3 flows, the end state
//                     included; over the substeps ad = Phi_n ... Phi_1 and bd = sum_i
//                     (Phi_n ... Phi_{i+1}) Gamma_i. The midpoint cancels the first-order change
//                     of A and B across the substep: the error in ad, bd is O(h^3) (Magnus:
//                     hs A(t_i + hs/2) is the integral of A to O(hs^3)) instead of kNodeRk4's
//                     O(h^2). Where a substep's stiffness bound rho exceeds kMidpointStiffness /
//                     hs, A changes too much within it for one linearization: that interval takes
//                     the exact RK4 Jacobians (the midpoint's derivatives are then extra work).
// With `stiffness` not null it also receives rho >= the spectral radius [1/s] of the continuous
// Jacobian df/dx at a point of the interval (the start node for kNodeExponential on substepped
// intervals and kNodeRk4, the largest over the substeps' midpoints for kMidpointRk4, the last
// RK4 stage otherwise), by
// Gelfand's bound |A^k|_1^(1/k) for k = 2, 4, 8 (squarings; at k = 8 within 4 % of the largest
// |lambda| on the ballbot, whose Gershgorin bound is 13 times too large): the fastest mode that
// explicit RK4 must resolve
// (|lambda| h < 2.785). The squarings stop at the first bound <= stiffness_enough (each one is
// no larger than the one before: a caller that only needs to know whether rho is below a
// threshold passes it). Products by A and B use A = [0 I; A_vq A_vv], B = [0; B_v] where f has
// that second-order form (x = [q; v], qdot = v: the top rows are copies, half the work).
// Units: t, h [s]; x, u as the dynamics. No allocation (workspace for (nx, nu)).
#pragma once

#include <algorithm>
#include <cmath>

#include "aimpc/solver/rk4.h"
#include "aimpc/solver/zoh_discretization.h"

namespace aimpc::solver {

enum class Linearization { kExactRk4, kNodeExponential, kNodeRk4, kMidpointRk4 };

struct IntervalWorkspace {
  IntervalWorkspace(int nx, int nu);
  Rk4Workspace rk4;
  Eigen::VectorXd xdot;      // f at the start node (kNodeExponential)
  Eigen::MatrixXd a_c, b_c;  // continuous linearization at the start node
  ZohWorkspace zoh;
  Eigen::MatrixXd p2, p4;  // powers of A for the stiffness bound; Horner scratch
  Eigen::MatrixXd psi, bd_sub, bd_acc;
  Eigen::MatrixXd phi_sub, gamma_sub;  // kMidpointRk4: one substep's Jacobians
};

// |A^k|_1^(1/k) >= max |lambda_i(A)| (A square), k = 2, 4, 8 in turn until it is <= enough
// (0: all three).
double spectralRadiusBound(const Eigen::MatrixXd& a, IntervalWorkspace& w, double enough = 0.0);

// ad, bd: the Jacobians of composite RK4 with `substeps` substeps of h [s] on the linear system
// xdot = a_c x + b_c u (Horner, three products per substep, blocked for the second-order form).
// False when a result is not finite.
bool rk4JacobiansOfLinear(const Eigen::MatrixXd& a_c, const Eigen::MatrixXd& b_c, double h,
                          int substeps, IntervalWorkspace& w, ocp::MatrixRef ad, ocp::MatrixRef bd);

// The same Jacobians for one substep hs [s] from the powers A^2, A^3, A^4 (three products,
// blocked as rk4JacobiansOfLinear's) instead of Horner's form, so that the stiffness bound comes
// with them: returns spectralRadiusBound(a_c, w, enough) (A^2 and A^4 are already there; A^8
// costs one product more when needed), NaN when a result is not finite. The midpoint model's
// substeps use it (equal to rk4JacobiansOfLinear to rounding).
double rk4JacobiansOfLinearWithBound(const Eigen::MatrixXd& a_c, const Eigen::MatrixXd& b_c,
                                     double hs, IntervalWorkspace& w, double enough,
                                     ocp::MatrixRef ad, ocp::MatrixRef bd);

// Whether the square A has the second-order form [0 I; * *] (blocks nx / 2; exact zeros, ones).
bool isSecondOrder(const Eigen::MatrixXd& a);

// kMidpointRk4 takes the exact RK4 Jacobians on an interval where a substep's midpoint Jacobian
// bound rho [1/s] exceeds kMidpointStiffness / h_substep [-]. Adaptive substeps keep rho
// h_substep <= 1 up to the substeps max_integration_step allows; beyond, on the one-substep
// front intervals, MIAC's identified heavy door reaches rho h = 3 (at 2, 24-32 of its 40
// intervals took the exact Jacobians at a 2 ms MPC period). With one linearization per substep
// 3 meets every target of `bench paper` and `bench faults` (as 1 and 2 do); one linearization
// for a whole substepped interval needed 0.5 (at 1 `bench faults`' stuck door touched the
// frame). The rollout is the nonlinear RK4 whichever the model, so its stability (|lambda| h <
// 2.785) is not this limit's concern.
inline constexpr double kMidpointStiffness = 3.0;
// That limit [1/s] for an interval h [s] of `substeps` substeps.
inline double midpointStiffnessLimit(double h, int substeps) {
  return kMidpointStiffness * std::max(1, substeps) / h;
}

// Whether `method` takes the exact Jacobians of composite RK4 on an interval of `substeps`
// substeps (kExactRk4 always, kNodeExponential on one-substep intervals), rather than one
// linearization at the start node.
inline bool exactRk4Jacobians(Linearization method, int substeps) {
  return method == Linearization::kExactRk4 ||
         (method == Linearization::kNodeExponential && substeps <= 1);
}

// The RK4 substeps an interval h [s] needs for its fastest mode rho [1/s]: |lambda| h <= 1 per
// substep (RK4's amplification of that mode within 2 % of e^{lambda h}; at 2 it is stable but
// 2.5 times too large), ceil(h rho) in [1, max_substeps]; max_substeps for a non-finite rho.
// A stiffness bound needs squaring only until it is <= 1 / h: then one substep does.
inline int substepsForStiffness(double rho, double h, int max_substeps) {
  const double wanted = std::ceil(h * rho);
  if (!std::isfinite(wanted)) return max_substeps;
  return std::clamp(static_cast<int>(std::min(wanted, 1e6)), 1, max_substeps);
}
inline double oneSubstepStiffness(double h) {
  return 1.0 / h;
}

// Writes ad, bd and, when x_next is not null, F(x, u) into it. kMidpointRk4 without x_next
// linearizes at x_mid[0 .. substeps - 1] when given (the substeps' midpoint states that
// rk4IntegrateRecordingMidpoints stored) instead of integrating to them. Returns false when the
// dynamics fail or a result is not finite.
bool linearizeInterval(const ocp::Dynamics& f, ocp::DynamicsData& data, Linearization method,
                       double t, ocp::ConstVectorRef x, ocp::ConstVectorRef u, double h,
                       int substeps, IntervalWorkspace& w, Eigen::VectorXd* x_next,
                       ocp::MatrixRef ad, ocp::MatrixRef bd, double* stiffness = nullptr,
                       double stiffness_enough = 0.0, const Eigen::VectorXd* x_mid = nullptr);

}  // namespace aimpc::solver

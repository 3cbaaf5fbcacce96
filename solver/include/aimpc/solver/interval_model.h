// The discrete model of one interval [t, t + h] of the horizon grid, shared by the SLQ and SQP
// solvers: the end state F(x, u) of composite RK4 with `substeps` substeps (u held over the
// interval, rk4.h) and its LQ model (ad = dF/dx, nx x nx; bd = dF/du, nx x nu), either
//   kExactRk4:        the exact Jacobians of that composite RK4 step, or
//   kNodeExponential: on substepped intervals (substeps > 1) one linearization (A, B) of f at
//                     the start node, discretized for a zero-order hold (zoh_discretization.h:
//                     ad = e^{A h}, bd = h phi1(A h) B), stable for any stiffness; one-substep
//                     intervals keep the exact RK4 Jacobians.
// Units: t, h [s]; x, u as the dynamics. No allocation (workspace for (nx, nu)).
#pragma once

#include "aimpc/solver/rk4.h"
#include "aimpc/solver/zoh_discretization.h"

namespace aimpc::solver {

enum class Linearization { kExactRk4, kNodeExponential };

struct IntervalWorkspace {
  IntervalWorkspace(int nx, int nu);
  Rk4Workspace rk4;
  Eigen::VectorXd xdot;      // f at the start node (kNodeExponential)
  Eigen::MatrixXd a_c, b_c;  // continuous linearization at the start node
  ZohWorkspace zoh;
};

// Writes ad, bd and, when x_next is not null, F(x, u) into it. Returns false when the dynamics
// fail or a result is not finite.
bool linearizeInterval(const ocp::Dynamics& f, ocp::DynamicsData& data, Linearization method,
                       double t, ocp::ConstVectorRef x, ocp::ConstVectorRef u, double h,
                       int substeps, IntervalWorkspace& w, Eigen::VectorXd* x_next,
                       ocp::MatrixRef ad, ocp::MatrixRef bd);

}  // namespace aimpc::solver

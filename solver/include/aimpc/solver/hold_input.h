// The input correction that holds a state still, for the cold start of a solver (ocp_solver.h):
//   du = argmin |f(t, x, u0 + du)|^2   to first order:   (B^T B + eps I) du = -B^T f(t, x, u0),
// B = df/du (nx x nu) at (x, u0), one Gauss-Newton step (exact for dynamics affine in u, as a
// robot's M(q) qdd + h(q, v) = S^T u), eps = 1e-9 max diag(B^T B) so that an input that does not
// move the state gets du = 0. For a robot: the torques that cancel the accelerations in the least
// squares sense (gravity compensation of an arm, the torques against a modelled interaction
// force); an underactuated base that cannot be held gets the least-squares compromise. Units: du
// in the inputs' units. Dimensions: x nx, u0 and du nu. Workspace for (nx, nu); no allocation.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "aimpc/ocp/dynamics.h"

namespace aimpc::solver {

struct HoldInputWorkspace {
  HoldInputWorkspace(int nx, int nu);
  Eigen::VectorXd xdot, rhs;
  Eigen::MatrixXd a, b, normal;
  Eigen::LDLT<Eigen::MatrixXd> ldlt;
};

// Writes du; returns false, with du = 0, when the dynamics cannot be evaluated at (t, x, u0) or
// a result is not finite.
bool holdInput(const ocp::Dynamics& f, ocp::DynamicsData& data, double t, ocp::ConstVectorRef x,
               ocp::ConstVectorRef u0, HoldInputWorkspace& w, ocp::VectorRef du);

}  // namespace aimpc::solver

#include "aimpc/model/environment_dynamics.h"

#include <cmath>
#include <limits>

#include "aimpc/model/all_finite.h"
#include "aimpc/model/dense_cholesky.h"
#include "aimpc/model/frame_kinematics.h"
#include "articulated_body.h"
#include "passes.h"

namespace aimpc::model {
namespace {

bool valid(const RobotModel& model, const EnvironmentParameters& e) {
  return e.frame >= 0 && e.frame < model.nframes() && std::isfinite(e.mass) && e.mass >= 0 &&
         std::isfinite(e.damping) && e.damping >= 0 && std::isfinite(e.stiffness) &&
         e.stiffness >= 0 && std::isfinite(e.static_force) && std::isfinite(e.equilibrium) &&
         allFinite(e.direction) && std::abs(e.direction.norm() - 1.0) < 1e-9 &&
         allFinite(e.virtual_force) && std::isfinite(e.guide_mass) && e.guide_mass >= 0 &&
         std::isfinite(e.guide_stiffness) && e.guide_stiffness >= 0 &&
         std::isfinite(e.guide_damping) && e.guide_damping >= 0 && allFinite(e.guide_anchor);
}

// P f with P = I - v v^T.
Eigen::Vector3d across(const EnvironmentParameters& e, const Eigen::Vector3d& f) {
  return f - e.direction * e.direction.dot(f);
}

// qdd by the articulated-body pass with the environment as a load on the frame's body. At the
// frame point p the robot supplies f = Lambda pddot + f_k, with the point mass
// Lambda = m v v^T + m_g P (3 x 3) and f_k = f_ee + v (b xdot + k (x - x0) + f_s)
// + P (d_g pdot + k_g (p - p_g)). With X = [-[p]x, I] (pdot = X V) and the pass's A (its root
// accelerates by -g): pddot = X A + g + w x pdot, so the body's load is X^T Lambda X as inertia
// and X^T (Lambda (g + w x pdot) + f_k) as force. Eq. 8's Mt = M + J^T Lambda J is then never
// formed; the derivatives form it for their solve (with_derivative: also S^T(q), its
// q-derivative, the subtree rates, Mt's factor and the frame's Jacobian J, j = J^T v).
bool solve(const RobotModel& model, RobotData& data, const EnvironmentParameters& e,
           ConstVectorRef q, ConstVectorRef v, ConstVectorRef u, bool with_derivative) {
  if (!valid(model, e)) {
    data.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  detail::kinematicsPass(model, data, q);
  detail::velocityPass(model, data, v);
  detail::actuationForceAfterKinematics(model, data, q, u, with_derivative);
  data.tau = data.actuation_force + data.external_force;
  const Eigen::Vector3d p = framePose(model, data, e.frame).translation;
  const int k = model.frame(e.frame).parent_dof;
  const Eigen::Vector3d& dir = e.direction;
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), pdot = Eigen::Vector3d::Zero();
  if (k >= 0) {
    w = data.velocity[k].head<3>();
    pdot = data.velocity[k].tail<3>() + w.cross(p);
  }
  const double x = dir.dot(p), xdot = dir.dot(pdot);
  Eigen::Matrix3d lambda_mass = (e.mass - e.guide_mass) * dir * dir.transpose();
  lambda_mass.diagonal().array() += e.guide_mass;
  const Eigen::Vector3d f_known =
      e.virtual_force +
      dir * (e.damping * xdot + e.stiffness * (x - e.equilibrium) + e.static_force) +
      across(e, e.guide_damping * pdot + e.guide_stiffness * (p - e.guide_anchor));
  const Eigen::Vector3d g = model.gravity();
  detail::BodyLoad load;
  load.dof = k;
  if (k >= 0) {
    const Eigen::Matrix3d px = skew(p), lpx = lambda_mass * px;  // Lambda [p]x
    load.inertia.topLeftCorner<3, 3>().noalias() = -px * lpx;
    load.inertia.topRightCorner<3, 3>().noalias() = px * lambda_mass;
    load.inertia.bottomLeftCorner<3, 3>() = -lpx;
    load.inertia.bottomRightCorner<3, 3>() = lambda_mass;
    const Eigen::Vector3d f = lambda_mass * (g + w.cross(pdot)) + f_known;
    load.force.head<3>() = p.cross(f);
    load.force.tail<3>() = f;
  }
  if (!detail::articulatedBodyPass(model, data, v, data.tau, &load)) return false;
  Eigen::Vector3d pddot = g + w.cross(pdot);
  if (k >= 0) {
    const Vector6d& a = data.acceleration[k];
    pddot += a.tail<3>() + a.head<3>().cross(p);
  } else {
    pddot.setZero();  // a frame on the world stays where it is
  }
  data.env_lambda = e.mass * dir.dot(pddot) + e.damping * xdot + e.stiffness * (x - e.equilibrium) +
                    e.static_force;
  data.env_guide_force = across(
      e, e.guide_mass * pddot + e.guide_damping * pdot + e.guide_stiffness * (p - e.guide_anchor));
  // The pass has already failed on a non-finite qdd. The check stays because without it g++
  // contracts this function's products into FMAs differently, and that rounding moves the
  // closed-loop results.
  if (!allFinite(data.qdd)) return false;
  if (!with_derivative) return true;
  // Mt = M + m j j^T + m_g (P J)^T (P J), with (P J)^T (P J) = J^T J - j j^T, over the lower
  // triangle (the 3-row products are too small for a matrix product to pay), and its factor
  detail::compositePass(model, data, true);
  detail::massMatrixFromComposite(model, data);
  framePointJacobian(model, data, e.frame, p, data.env_jacobian);
  data.env_j.noalias() = data.env_jacobian.transpose() * dir;
  const int nv = model.nv();
  const double* jp = data.env_jacobian.data();  // column-major 3 x nv
  const double* jv = data.env_j.data();
  const double outer = e.mass - e.guide_mass;
  for (int c = 0; c < nv; ++c)
    for (int r = c; r < nv; ++r) {
      double add = outer * jv[r] * jv[c];
      if (e.guide_mass > 0.0)
        add += e.guide_mass * (jp[3 * r] * jp[3 * c] + jp[3 * r + 1] * jp[3 * c + 1] +
                               jp[3 * r + 2] * jp[3 * c + 2]);
      data.mass_matrix(r, c) += add;
      if (r != c) data.mass_matrix(c, r) += add;
    }
  if (!choleskyFactor(data.mass_matrix, data.mass_factor, data.mass_factor_inv_diag)) {
    data.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  return true;
}

}  // namespace

bool environmentForwardDynamics(const RobotModel& model, RobotData& data,
                                const EnvironmentParameters& env, ConstVectorRef q,
                                ConstVectorRef v, ConstVectorRef u) {
  return solve(model, data, env, q, v, u, false);
}

bool environmentForwardDynamicsDerivatives(const RobotModel& model, RobotData& data,
                                           const EnvironmentParameters& e, ConstVectorRef q,
                                           ConstVectorRef v, ConstVectorRef u) {
  if (!solve(model, data, e, q, v, u, true)) return false;
  const int nv = model.nv(), nu = model.nu();
  const ConstVectorRef qdd(data.qdd);
  detail::accelerationPass(model, data, &v, &qdd, true);
  detail::inverseDynamicsDerivativePairs(model, data);

  // Environment terms along the chain of the frame's ancestors.
  const int k = model.frame(e.frame).parent_dof;
  Vector6d root;
  detail::rootAcceleration(model, true, root);
  const Eigen::Vector3d p = framePose(model, data, e.frame).translation;
  const Vector6d zero = Vector6d::Zero();  // a frame on the world (k = -1) does not move
  const Vector6d& vk = k >= 0 ? data.velocity[k] : zero;
  // without gravity: the classical part
  const Vector6d ak = k >= 0 ? Vector6d(data.acceleration[k] - root) : zero;
  const Eigen::Vector3d w = vk.head<3>(), vo = vk.tail<3>();
  const Eigen::Vector3d alpha = ak.head<3>();
  const Eigen::Vector3d pdot = vo + w.cross(p);
  const Eigen::Vector3d& dir = e.direction;
  const Eigen::Vector3d force =
      e.virtual_force + data.env_guide_force + data.env_lambda * dir;  // w of N_w
  const bool guided = e.guide_mass > 0.0 || e.guide_stiffness > 0.0 || e.guide_damping > 0.0;
  if (guided) {
    data.env_guide_dq.setZero();
    data.env_guide_dv.setZero();
  }
  Vector6d fw;
  fw.head<3>() = p.cross(force);
  fw.tail<3>() = force;
  data.env_n.setZero();
  data.env_dlambda_dq.setZero();
  data.env_dlambda_dv.setZero();
  for (int j = k; j >= 0; j = model.dof(j).parent) {
    const int pj = model.dof(j).parent;
    const Vector6d& vp = pj < 0 ? zero : data.velocity[pj];
    const Vector6d ap = pj < 0 ? zero : Vector6d(data.acceleration[pj] - root);
    const Vector6d& s = data.motion_subspace[j];
    const Eigen::Vector3d jj = s.tail<3>() + s.head<3>().cross(p);  // point Jacobian column
    // d/dq_j
    const Vector6d dv = crossMotion(s, vk - vp);
    const Vector6d da = crossMotion(s, ak - ap) - crossMotion(crossMotion(s, vp), vk - vp);
    const Eigen::Vector3d dw = dv.head<3>();
    const Eigen::Vector3d dpdot = dv.tail<3>() + dw.cross(p) + w.cross(jj);
    const Eigen::Vector3d dap =
        da.tail<3>() + da.head<3>().cross(p) + alpha.cross(jj) + dw.cross(pdot) + w.cross(dpdot);
    data.env_dlambda_dq[j] =
        e.mass * dir.dot(dap) + e.damping * dir.dot(dpdot) + e.stiffness * dir.dot(jj);
    // d/dqdot_j
    const Vector6d dav = 2.0 * crossMotion(vp, s) + crossMotion(s, vk);
    const Eigen::Vector3d dapv =
        dav.tail<3>() + dav.head<3>().cross(p) + s.head<3>().cross(pdot) + w.cross(jj);
    data.env_dlambda_dv[j] = e.mass * dir.dot(dapv) + e.damping * dir.dot(jj);
    if (guided) {
      data.env_guide_dq.col(j) =
          e.guide_mass * dap + e.guide_damping * dpdot + e.guide_stiffness * jj;
      data.env_guide_dv.col(j) = e.guide_mass * dapv + e.guide_damping * jj;
    }
    // N_w(l, j) = s_l . (J_j x w, 0) + [j <= l] s_l . (-(s_j x* F_w))
    const Eigen::Vector3d h = jj.cross(force);
    const Vector6d g = -crossForce(s, fw);
    for (int l = k; l >= 0; l = model.dof(l).parent) {
      const Vector6d& sl = data.motion_subspace[l];
      double n = sl.head<3>().dot(h);
      if (model.isAncestorOrSelf(j, l)) n += sl.dot(g);
      data.env_n(l, j) = n;
    }
  }
  data.rhs.leftCols(nv) = data.dactuation_dq - data.dtau_dq - data.env_n;
  data.rhs.leftCols(nv).noalias() -= data.env_j * data.env_dlambda_dq.transpose();
  data.rhs.middleCols(nv, nv) = -data.dtau_dv;
  data.rhs.middleCols(nv, nv).noalias() -= data.env_j * data.env_dlambda_dv.transpose();
  if (guided) {  // P applied to the 3-row blocks, then -J^T
    for (int c = 0; c < nv; ++c) {
      data.env_guide_dq.col(c) -= dir * dir.dot(data.env_guide_dq.col(c));
      data.env_guide_dv.col(c) -= dir * dir.dot(data.env_guide_dv.col(c));
    }
    data.rhs.leftCols(nv).noalias() -= data.env_jacobian.transpose() * data.env_guide_dq;
    data.rhs.middleCols(nv, nv).noalias() -= data.env_jacobian.transpose() * data.env_guide_dv;
  }
  data.rhs.rightCols(nu) = data.actuation;
  choleskySolveInPlace(data.mass_factor, data.mass_factor_inv_diag, data.rhs);
  return allFinite(data.rhs);
}

void packEnvironmentParameters(const EnvironmentParameters& e, VectorRef out) {
  out.head<5>() << e.mass, e.damping, e.stiffness, e.static_force, e.equilibrium;
  out.segment<3>(5) = e.direction;
  out.segment<3>(8) = e.virtual_force;
  out.segment<3>(11) << e.guide_mass, e.guide_stiffness, e.guide_damping;
  out.segment<3>(14) = e.guide_anchor;
}

void unpackEnvironmentParameters(ConstVectorRef in, EnvironmentParameters& e) {
  e.mass = in[0];
  e.damping = in[1];
  e.stiffness = in[2];
  e.static_force = in[3];
  e.equilibrium = in[4];
  e.direction = in.segment<3>(5);
  e.virtual_force = in.segment<3>(8);
  e.guide_mass = in[11];
  e.guide_stiffness = in[12];
  e.guide_damping = in[13];
  e.guide_anchor = in.segment<3>(14);
}

}  // namespace aimpc::model

#include "aimpc/model/environment_dynamics.h"

#include <cmath>
#include <limits>

#include "aimpc/model/actuation.h"
#include "aimpc/model/all_finite.h"
#include "aimpc/model/dense_cholesky.h"
#include "aimpc/model/frame_kinematics.h"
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

// Kinematics, bias, M, the frame terms, Mt = M + m j j^T, its factor and qdd.
bool solve(const RobotModel& model, RobotData& data, const EnvironmentParameters& e,
           ConstVectorRef q, ConstVectorRef v, ConstVectorRef u, bool with_derivative) {
  if (!valid(model, e)) {
    data.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  detail::biasAndMassMatrix(model, data, q, v, with_derivative);
  const FramePose pose = framePose(model, data, e.frame);
  framePointJacobian(model, data, e.frame, pose.translation, data.env_jacobian);
  data.env_j.noalias() = data.env_jacobian.transpose() * e.direction;
  const Eigen::Vector3d bias_acceleration = frameBiasAcceleration(model, data, e.frame).linear;
  const double c = e.direction.dot(bias_acceleration);
  const double x = e.direction.dot(pose.translation), xdot = data.env_j.dot(v);
  const double lambda0 =
      e.mass * c + e.damping * xdot + e.stiffness * (x - e.equilibrium) + e.static_force;
  // Mt into mass_matrix (dID/da of the augmented system): m j j^T + m_g (P J)^T (P J), and with
  // P = I - v v^T, (P J)^T (P J) = J^T J - j j^T. Written out over the lower triangle: the 3-row
  // products are too small for a matrix product to pay.
  {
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
  }
  const Eigen::Vector3d pdot = data.env_jacobian * v;
  data.env_guide_force = across(e, e.guide_mass * bias_acceleration + e.guide_damping * pdot +
                                       e.guide_stiffness * (pose.translation - e.guide_anchor));
  if (!choleskyFactor(data.mass_matrix, data.mass_factor, data.mass_factor_inv_diag)) {
    data.qdd.setConstant(std::numeric_limits<double>::quiet_NaN());
    return false;
  }
  detail::actuationForceAfterKinematics(model, data, q, u,
                                        with_derivative);  // after biasAndMassMatrix
  data.qdd = data.actuation_force + data.external_force - data.bias;
  data.qdd.noalias() -= data.env_jacobian.transpose() * (e.virtual_force + data.env_guide_force);
  data.qdd -= lambda0 * data.env_j;
  choleskySolveInPlace(data.mass_factor, data.mass_factor_inv_diag, data.qdd);
  data.env_lambda = lambda0 + e.mass * data.env_j.dot(data.qdd);
  if (e.guide_mass > 0.0) {
    const Eigen::Vector3d jqdd = data.env_jacobian * data.qdd;
    data.env_guide_force += e.guide_mass * across(e, jqdd);  // m_g P J qdd
  }
  return allFinite(data.qdd);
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
  const Vector6d& vk = data.velocity[k];
  const Vector6d ak = data.acceleration[k] - root;  // without gravity: the classical part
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
  const Vector6d zero = Vector6d::Zero();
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

#include "passes.h"

#include <Eigen/Geometry>

namespace aimpc::model::detail {

void kinematicsPass(const RobotModel& model, RobotData& data, ConstVectorRef q) {
  const int nv = model.nv();
  for (int i = 0; i < nv; ++i) {
    const DofDescription& d = model.dof(i);
    const int p = d.parent;
    Eigen::Matrix3d r0;
    Eigen::Vector3d origin;
    if (p < 0) {
      r0 = d.placement_rotation;
      origin = d.placement_translation;
    } else {
      r0.noalias() = data.rotation[p] * d.placement_rotation;
      origin.noalias() = data.rotation[p] * d.placement_translation;
      origin += data.position[p];
    }
    const Eigen::Vector3d axis = r0 * d.axis;
    Vector6d& s = data.motion_subspace[i];
    if (d.type == JointType::kRevolute) {
      data.rotation[i].noalias() = r0 * Eigen::AngleAxisd(q[i], d.axis).toRotationMatrix();
      s.head<3>() = axis;
      s.tail<3>() = origin.cross(axis);
    } else {
      data.rotation[i] = r0;
      origin += axis * q[i];
      s.head<3>().setZero();
      s.tail<3>() = axis;
    }
    data.position[i] = origin;

    SpatialInertia& in = data.inertia[i];
    in.mass = d.mass;
    if (d.mass == 0.0 && d.inertia_com.isZero(0.0)) {
      in.first_moment.setZero();
      in.rotational.setZero();
      continue;
    }
    const Eigen::Vector3d c = origin + data.rotation[i] * d.com;
    in.first_moment = d.mass * c;
    in.rotational.noalias() = data.rotation[i] * d.inertia_com * data.rotation[i].transpose();
    in.rotational += d.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
}

void velocityPass(const RobotModel& model, RobotData& data, ConstVectorRef v) {
  for (int i = 0; i < model.nv(); ++i) {
    const int p = model.dof(i).parent;
    if (p < 0)
      data.velocity[i] = data.motion_subspace[i] * v[i];
    else
      data.velocity[i] = data.velocity[p] + data.motion_subspace[i] * v[i];
    data.momentum[i] = data.inertia[i].apply(data.velocity[i]);
  }
}

void accelerationPass(const RobotModel& model, RobotData& data, const ConstVectorRef* v,
                      const ConstVectorRef* a, bool with_gravity) {
  const int nv = model.nv();
  Vector6d root;
  rootAcceleration(model, with_gravity, root);
  for (int i = 0; i < nv; ++i) {
    const int p = model.dof(i).parent;
    const Vector6d& s = data.motion_subspace[i];
    Vector6d& acc = data.acceleration[i];
    acc = p < 0 ? root : data.acceleration[p];
    if (a) acc += s * (*a)[i];
    Vector6d& f = data.subtree_force[i];
    if (v) {
      acc += crossMotion(data.velocity[i], s) * (*v)[i];
      f = data.inertia[i].apply(acc) + crossForce(data.velocity[i], data.momentum[i]);
    } else {
      f = data.inertia[i].apply(acc);
    }
  }
  for (int i = nv - 1; i >= 0; --i) {
    const int p = model.dof(i).parent;
    data.tau[i] = data.motion_subspace[i].dot(data.subtree_force[i]);
    if (a) data.tau[i] += model.dof(i).armature * (*a)[i];
    if (p >= 0) data.subtree_force[p] += data.subtree_force[i];
  }
}

void compositePass(const RobotModel& model, RobotData& data, bool with_rates) {
  const int nv = model.nv();
  for (int i = 0; i < nv; ++i) {
    data.subtree_inertia[i] = data.inertia[i];
    if (with_rates) {
      data.subtree_momentum[i] = data.momentum[i];
      if (data.inertia[i].mass == 0.0 && data.inertia[i].rotational.isZero(0.0))
        data.subtree_inertia_rate[i].setZero();
      else
        data.subtree_inertia_rate[i] = inertiaRate(data.inertia[i], data.velocity[i]);
    }
  }
  for (int i = nv - 1; i >= 0; --i) {
    const int p = model.dof(i).parent;
    if (p < 0) continue;
    data.subtree_inertia[p] += data.subtree_inertia[i];
    if (with_rates) {
      data.subtree_momentum[p] += data.subtree_momentum[i];
      data.subtree_inertia_rate[p] += data.subtree_inertia_rate[i];
    }
  }
}

void massMatrixFromComposite(const RobotModel& model, RobotData& data) {
  const int nv = model.nv();
  Eigen::MatrixXd& m = data.mass_matrix;
  m.setZero();
  for (int i = 0; i < nv; ++i) {
    const Vector6d is = data.subtree_inertia[i].apply(data.motion_subspace[i]);
    for (int j = i; j >= 0; j = model.dof(j).parent) {
      const double mij = is.dot(data.motion_subspace[j]);
      m(i, j) = mij;
      m(j, i) = mij;
    }
    m(i, i) += model.dof(i).armature;
  }
}

}  // namespace aimpc::model::detail

namespace aimpc::model::detail {

void inverseDynamicsDerivativePairs(const RobotModel& model, RobotData& data) {
  const int nv = model.nv();
  Vector6d root;
  rootAcceleration(model, true, root);
  const Vector6d zero = Vector6d::Zero();
  for (int j = 0; j < nv; ++j) {
    const int p = model.dof(j).parent;
    const Vector6d& vp = p < 0 ? zero : data.velocity[p];
    const Vector6d& ap = p < 0 ? root : data.acceleration[p];
    const Vector6d& s = data.motion_subspace[j];
    const SpatialInertia& ic = data.subtree_inertia[j];
    const Matrix6d& bc = data.subtree_inertia_rate[j];
    const Vector6d& hc = data.subtree_momentum[j];
    data.psi[j] = crossMotion(vp, s);
    data.xi[j] = crossMotion(ap, s) - crossMotion(data.psi[j], vp);
    data.inertia_s[j] = ic.apply(s);
    data.inertia_rate_s[j].noalias() = bc * s;
    data.gamma[j] = crossForce(s, data.subtree_force[j]) + ic.apply(data.xi[j]) +
                    crossForce(data.psi[j], hc);
    data.gamma[j].noalias() += bc * data.psi[j];
    data.delta[j] = 2.0 * ic.apply(data.psi[j]) + data.inertia_rate_s[j] + crossForce(s, hc);
  }
  data.dtau_dq.setZero();
  data.dtau_dv.setZero();
  for (int i = 0; i < nv; ++i) {
    const Vector6d& si = data.motion_subspace[i];
    const Vector6d& ai = data.inertia_s[i];
    const Vector6d& bi = data.inertia_rate_s[i];
    const Vector6d& hi = data.subtree_momentum[i];
    for (int j = i; j >= 0; j = model.dof(j).parent) {
      const Vector6d& sj = data.motion_subspace[j];
      const Vector6d& psij = data.psi[j];
      // Row i (descendant or self), column j (ancestor or self).
      data.dtau_dq(i, j) = ai.dot(data.xi[j]) + bi.dot(psij) + hi.dot(crossMotion(si, psij));
      data.dtau_dv(i, j) = 2.0 * ai.dot(psij) + bi.dot(sj) + hi.dot(crossMotion(si, sj));
      if (j != i) {
        // Row j (strict ancestor), column i.
        data.dtau_dq(j, i) = sj.dot(data.gamma[i]);
        data.dtau_dv(j, i) = sj.dot(data.delta[i]);
      }
    }
  }
}

}  // namespace aimpc::model::detail

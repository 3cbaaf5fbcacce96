#include "passes.h"

#include <Eigen/Geometry>
#include <cmath>

namespace aimpc::model::detail {
namespace {

// out = r0 * Rot(axis, angle), c = cos(angle), s = sin(angle); a coordinate axis k (0, 1, 2)
// takes a 12-multiply shortcut.
void rotateAboutAxis(const Eigen::Matrix3d& r0, const Eigen::Vector3d& axis, int k, double angle,
                     double c, double s, Eigen::Matrix3d& out) {
  if (k < 0) {
    out.noalias() = r0 * Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    return;
  }
  // Rotation about e_k mixes columns k+1 and k+2 (cyclic): e1' = c e1 + s e2, e2' = -s e1 + c e2.
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  out.col(k) = r0.col(k);
  out.col(i) = c * r0.col(i) + s * r0.col(j);
  out.col(j) = c * r0.col(j) - s * r0.col(i);
}

}  // namespace

void kinematicsPass(const RobotModel& model, RobotData& data, ConstVectorRef q) {
  const int nv = model.nv();
  for (int i = 0; i < nv; ++i) {
    const DofDescription& d = model.dof(i);
    const DofTraits& t = model.traits(i);
    const int p = d.parent;
    // the frame before the joint moves: parent * placement (the traits skip identity factors)
    Eigen::Matrix3d r0;
    Eigen::Vector3d origin;
    if (p < 0) {
      r0 = d.placement_rotation;
      origin = d.placement_translation;
    } else {
      if (t.identity_placement_rotation)
        r0 = data.rotation[p];
      else
        r0.noalias() = data.rotation[p] * d.placement_rotation;
      if (t.zero_placement_translation) {
        origin = data.position[p];
      } else {
        origin.noalias() = data.rotation[p] * d.placement_translation;
        origin += data.position[p];
      }
    }
    const Eigen::Vector3d axis = t.coordinate_axis >= 0 ? Eigen::Vector3d(r0.col(t.coordinate_axis))
                                                        : Eigen::Vector3d(r0 * d.axis);
    Vector6d& s = data.motion_subspace[i];
    if (d.type == JointType::kRevolute) {
      const double c = std::cos(q[i]), sn = std::sin(q[i]);
      data.joint_cos[i] = c;
      data.joint_sin[i] = sn;
      rotateAboutAxis(r0, d.axis, t.coordinate_axis, q[i], c, sn, data.rotation[i]);
      s.head<3>() = axis;
      s.tail<3>() = origin.cross(axis);
    } else {
      data.rotation[i] = r0;
      data.joint_cos[i] = data.joint_sin[i] = 0.0;
      origin += axis * q[i];
      s.head<3>().setZero();
      s.tail<3>() = axis;
    }
    data.position[i] = origin;

    SpatialInertia& in = data.inertia[i];
    in.mass = d.mass;
    if (!t.has_inertia) {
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
    if (model.traits(i).has_inertia)
      data.momentum[i] = data.inertia[i].apply(data.velocity[i]);
    else
      data.momentum[i].setZero();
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
    if (v) acc += crossMotion(data.velocity[i], s) * (*v)[i];
    Vector6d& f = data.subtree_force[i];
    if (!model.traits(i).has_inertia)
      f.setZero();  // I A + V x* I V with I = 0
    else if (v)
      f = data.inertia[i].apply(acc) + crossForce(data.velocity[i], data.momentum[i]);
    else
      f = data.inertia[i].apply(acc);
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
      if (!model.traits(i).has_inertia)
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
  for (int i = 0; i < nv; ++i)
    data.inertia_s[i] = data.subtree_inertia[i].apply(data.motion_subspace[i]);
  for (int i = 0; i < nv; ++i) {
    const Vector6d& is = data.inertia_s[i];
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
    // e_j = Bc s_j - s_j x* hc, so that hc . (s_j x y) + (Bc s_j) . y = e_j . y
    const Vector6d bs = bc * s;
    const Vector6d sxh = crossForce(s, hc);
    data.inertia_rate_s[j] = bs - sxh;
    data.gamma[j] =
        crossForce(s, data.subtree_force[j]) + ic.apply(data.xi[j]) + crossForce(data.psi[j], hc);
    data.gamma[j].noalias() += bc * data.psi[j];
    data.delta[j] = 2.0 * ic.apply(data.psi[j]) + bs + sxh;
  }
  data.dtau_dq.setZero();
  data.dtau_dv.setZero();
  for (int i = 0; i < nv; ++i) {
    const Vector6d& ai = data.inertia_s[i];
    const Vector6d& ei = data.inertia_rate_s[i];
    for (int j = i; j >= 0; j = model.dof(j).parent) {
      const Vector6d& sj = data.motion_subspace[j];
      const Vector6d& psij = data.psi[j];
      // Row i (descendant or self), column j (ancestor or self).
      data.dtau_dq(i, j) = ai.dot(data.xi[j]) + ei.dot(psij);
      data.dtau_dv(i, j) = 2.0 * ai.dot(psij) + ei.dot(sj);
      if (j != i) {
        // Row j (strict ancestor), column i.
        data.dtau_dq(j, i) = sj.dot(data.gamma[i]);
        data.dtau_dv(j, i) = sj.dot(data.delta[i]);
      }
    }
  }
}

}  // namespace aimpc::model::detail

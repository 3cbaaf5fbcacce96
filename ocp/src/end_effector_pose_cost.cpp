#include "aimpc/ocp/end_effector_pose_cost.h"

#include <Eigen/Geometry>
#include <stdexcept>

#include "aimpc/model/frame_kinematics.h"
#include "aimpc/model/kinematics.h"
#include "aimpc/model/robot_data.h"
#include "aimpc/model/spatial.h"

namespace aimpc::ocp {
namespace {

struct PoseData : CostData {
  explicit PoseData(const model::RobotModel& m)
      : robot(m), jp(3, m.nv()), jr(3, m.nv()), jres(6, m.nv()) {}
  model::RobotData robot;
  Eigen::MatrixXd jp, jr, jres;
  Eigen::Matrix<double, 6, 1> r;
};

Eigen::Vector4d toWxyz(const Eigen::Matrix3d& rot) {
  const Eigen::Quaterniond q(rot);
  return {q.w(), q.x(), q.y(), q.z()};
}

// Weighted residual and, when jac, its q-Jacobian into d.jres.
void evaluate(const model::RobotModel& model, int frame, const Eigen::Matrix<double, 6, 1>& w,
              const Reference& ref, double t, ConstVectorRef x, bool jac, PoseData& d) {
  const int nv = model.nv();
  model::forwardKinematics(model, d.robot, x.head(nv));
  const model::FramePose pose = model::framePose(model, d.robot, frame);
  Eigen::Vector4d q = toWxyz(pose.rotation);
  const Eigen::Vector4d qd = ref.quaternion(t);
  if (q.dot(qd) < 0.0) q = -q;  // same hemisphere: the error is the short way round
  d.r.head<3>() = w.head<3>().cwiseProduct(ref.position(t) - pose.translation);
  d.r.tail<3>() = w.tail<3>().cwiseProduct(quaternionError(q, qd));
  if (!jac) return;
  model::frameJacobians(model, d.robot, frame, d.jp, d.jr);
  const double eta = q[0], eta_d = qd[0];
  const Eigen::Vector3d eps = q.tail<3>(), eps_d = qd.tail<3>();
  const Eigen::Matrix3d l =
      -0.5 * (eps_d * eps.transpose() + (eta_d * Eigen::Matrix3d::Identity() + model::skew(eps_d)) *
                                            (eta * Eigen::Matrix3d::Identity() - model::skew(eps)));
  d.jres.topRows<3>().noalias() = -(w.head<3>().asDiagonal() * d.jp);
  d.jres.bottomRows<3>().noalias() = (w.tail<3>().asDiagonal() * l) * d.jr;
}

}  // namespace

Eigen::Vector3d quaternionError(const Eigen::Vector4d& q, const Eigen::Vector4d& qd) {
  const Eigen::Vector3d eps = q.tail<3>(), eps_d = qd.tail<3>();
  return q[0] * eps_d - qd[0] * eps + eps.cross(eps_d);
}

EndEffectorPoseCost::EndEffectorPoseCost(std::string name, const model::RobotModel& model,
                                         const std::string& frame,
                                         const Eigen::Matrix<double, 6, 1>& weights)
    : CostTerm(std::move(name)), model_(model), frame_(model.frameIndex(frame)) {
  if (frame_ < 0)
    throw std::invalid_argument("cost '" + this->name() + "': no frame '" + frame + "'");
  if (!weights.allFinite() || (weights.array() < 0).any())
    throw std::invalid_argument("cost '" + this->name() + "': weights must be finite and >= 0");
  sqrt_weights_ = weights.cwiseSqrt();
}

std::unique_ptr<CostData> EndEffectorPoseCost::createData() const {
  return std::make_unique<PoseData>(model_);
}

double EndEffectorPoseCost::value(CostData& data, const Reference& ref, double t, ConstVectorRef x,
                                  ConstVectorRef) const {
  auto& d = static_cast<PoseData&>(data);
  evaluate(model_, frame_, sqrt_weights_, ref, t, x, false, d);
  return d.r.squaredNorm();
}

void EndEffectorPoseCost::addQuadratic(CostData& data, const Reference& ref, double t,
                                       ConstVectorRef x, ConstVectorRef, double scale,
                                       QuadraticApproximation& q) const {
  auto& d = static_cast<PoseData&>(data);
  evaluate(model_, frame_, sqrt_weights_, ref, t, x, true, d);
  const int nv = model_.nv();
  q.value += scale * d.r.squaredNorm();
  q.dx.head(nv).noalias() += (2.0 * scale) * d.jres.transpose() * d.r;
  q.dxx.topLeftCorner(nv, nv).noalias() += (2.0 * scale) * d.jres.transpose() * d.jres;
}

void EndEffectorPoseCost::residual(CostData& data, const Reference& ref, double t, ConstVectorRef x,
                                   ConstVectorRef, VectorRef r) const {
  auto& d = static_cast<PoseData&>(data);
  evaluate(model_, frame_, sqrt_weights_, ref, t, x, false, d);
  r = d.r;
}

}  // namespace aimpc::ocp

#include "aimpc/ocp/robot_environment_dynamics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "aimpc/model/forward_dynamics.h"

namespace aimpc::ocp {
namespace {

struct EnvData : DynamicsData {
  explicit EnvData(const model::RobotModel& m) : robot(m) {}
  model::RobotData robot;
};

// Moves `current` towards `target` by at most rate * dt; flags when limited.
double limited(double current, double target, double rate, double dt, bool& flag) {
  if (dt <= 0.0) return target;
  const double step = rate * dt;
  if (std::abs(target - current) <= step) return target;
  flag = true;
  return current + std::copysign(step, target - current);
}

}  // namespace

RobotEnvironmentDynamics::RobotEnvironmentDynamics(const model::RobotModel& model,
                                                   const std::string& frame,
                                                   EnvironmentRateLimits limits)
    : model_(model), limits_(limits), external_force_(Eigen::VectorXd::Zero(model.nv())) {
  env_.frame = model.frameIndex(frame);
  if (env_.frame < 0)
    throw std::invalid_argument("RobotEnvironmentDynamics: no frame '" + frame + "'");
}

std::unique_ptr<DynamicsData> RobotEnvironmentDynamics::createData() const {
  return std::make_unique<EnvData>(model_);
}

bool RobotEnvironmentDynamics::flow(DynamicsData& data, double, ConstVectorRef x, ConstVectorRef u,
                                    VectorRef xdot) const {
  auto& d = static_cast<EnvData&>(data).robot;
  const int nv = model_.nv();
  d.external_force = external_force_;
  if (!model::environmentForwardDynamics(model_, d, env_, x.head(nv), x.tail(nv), u)) return false;
  xdot.head(nv) = x.tail(nv);
  xdot.tail(nv) = d.qdd;
  return true;
}

bool RobotEnvironmentDynamics::linearize(DynamicsData& data, double, ConstVectorRef x,
                                         ConstVectorRef u, VectorRef xdot, MatrixRef a,
                                         MatrixRef b) const {
  auto& d = static_cast<EnvData&>(data).robot;
  const int nv = model_.nv();
  d.external_force = external_force_;
  if (!model::environmentForwardDynamicsDerivatives(model_, d, env_, x.head(nv), x.tail(nv), u))
    return false;
  xdot.head(nv) = x.tail(nv);
  xdot.tail(nv) = d.qdd;
  model::assembleStateSpaceJacobians(d, a, b);
  return true;
}

ParameterUpdate RobotEnvironmentDynamics::setParameters(const model::EnvironmentParameters& r,
                                                        double dt) {
  ParameterUpdate up;
  if (!std::isfinite(r.mass) || !std::isfinite(r.damping) || !std::isfinite(r.stiffness) ||
      !std::isfinite(r.static_force) || !std::isfinite(r.equilibrium) || !r.direction.allFinite() ||
      !(r.direction.norm() > 1e-9) || !r.virtual_force.allFinite() || !std::isfinite(dt) ||
      !std::isfinite(r.guide_mass) || !(r.guide_mass >= 0) || !std::isfinite(r.guide_stiffness) ||
      !(r.guide_stiffness >= 0) || !std::isfinite(r.guide_damping) || !(r.guide_damping >= 0) ||
      !r.guide_anchor.allFinite()) {
    up.rejected = true;
    return up;
  }
  double m = r.mass, b = r.damping, k = r.stiffness;
  if (m < 0 || b < 0 || k < 0) up.projected = true;
  m = std::max(0.0, m);
  b = std::max(0.0, b);
  k = std::max(0.0, k);
  env_.mass = limited(env_.mass, m, limits_.mass, dt, up.rate_limited);
  env_.damping = limited(env_.damping, b, limits_.damping, dt, up.rate_limited);
  env_.stiffness = limited(env_.stiffness, k, limits_.stiffness, dt, up.rate_limited);
  env_.static_force =
      limited(env_.static_force, r.static_force, limits_.static_force, dt, up.rate_limited);
  for (int i = 0; i < 3; ++i)
    env_.virtual_force[i] = limited(env_.virtual_force[i], r.virtual_force[i],
                                    limits_.virtual_force, dt, up.rate_limited);
  env_.equilibrium = r.equilibrium;
  env_.direction = r.direction.normalized();
  env_.guide_mass = r.guide_mass;  // task structure, not estimated: not rate-limited
  env_.guide_stiffness = r.guide_stiffness;
  env_.guide_damping = r.guide_damping;
  env_.guide_anchor = r.guide_anchor;
  return up;
}

}  // namespace aimpc::ocp

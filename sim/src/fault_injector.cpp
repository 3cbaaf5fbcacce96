#include "aimpc/sim/fault_injector.h"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace aimpc::sim {
namespace {

bool isSensorFault(FaultKind k) {
  return k == FaultKind::kDropoutHold || k == FaultKind::kDropout || k == FaultKind::kNan ||
         k == FaultKind::kInf || k == FaultKind::kSpike || k == FaultKind::kFrozen ||
         k == FaultKind::kBias || k == FaultKind::kNoise;
}

// Copies the channel's values of `from` into `to`.
void copyChannel(SensorChannel c, const control::SensorReadings& from,
                 control::SensorReadings& to) {
  switch (c) {
    case SensorChannel::kArmEncoders:
      to.joint_position = from.joint_position;
      to.joint_velocity = from.joint_velocity;
      break;
    case SensorChannel::kWheelEncoders:
      to.wheel_angle = from.wheel_angle;
      to.wheel_rate = from.wheel_rate;
      break;
    case SensorChannel::kImu:
      to.imu_orientation = from.imu_orientation;
      to.imu_angular_velocity = from.imu_angular_velocity;
      break;
    case SensorChannel::kTorqueSensors:
      to.joint_torque = from.joint_torque;
      break;
    case SensorChannel::kForceSensor:
      to.wrist_wrench = from.wrist_wrench;
      break;
  }
}

}  // namespace

const char* toString(FaultKind kind) {
  switch (kind) {
    case FaultKind::kDropoutHold:
      return "dropout_hold";
    case FaultKind::kDropout:
      return "dropout";
    case FaultKind::kNan:
      return "nan";
    case FaultKind::kInf:
      return "inf";
    case FaultKind::kSpike:
      return "spike";
    case FaultKind::kFrozen:
      return "frozen";
    case FaultKind::kBias:
      return "bias";
    case FaultKind::kNoise:
      return "noise";
    case FaultKind::kPush:
      return "push";
    case FaultKind::kWeakMotor:
      return "weak_motor";
    case FaultKind::kDeadMotor:
      return "dead_motor";
    case FaultKind::kSaturation:
      return "saturation";
    case FaultKind::kMpcStall:
      return "mpc_stall";
    case FaultKind::kMpcFailure:
      return "mpc_failure";
  }
  return "unknown";
}

const char* toString(SensorChannel channel) {
  switch (channel) {
    case SensorChannel::kArmEncoders:
      return "arm_encoders";
    case SensorChannel::kWheelEncoders:
      return "wheel_encoders";
    case SensorChannel::kImu:
      return "imu";
    case SensorChannel::kTorqueSensors:
      return "torque_sensors";
    case SensorChannel::kForceSensor:
      return "force_sensor";
  }
  return "unknown";
}

FaultInjector::FaultInjector(std::vector<Fault> faults, const model::RobotModel& planning,
                             unsigned seed)
    : faults_(std::move(faults)), rng_(seed * 7919u + 17u) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    const auto fail = [&](const std::string& what) {
      throw std::invalid_argument(fmt::format("faults[{}] ({}): {}", i, toString(f.kind), what));
    };
    if (!(std::isfinite(f.start) && f.start >= 0.0)) fail("start must be finite and >= 0");
    if (!(std::isfinite(f.duration) && f.duration > 0.0)) fail("duration must be finite and > 0");
    if (!std::isfinite(f.magnitude) || ((f.kind == FaultKind::kNoise) && f.magnitude < 0.0))
      fail("magnitude must be finite (and >= 0 for noise)");
    if (!f.force.allFinite()) fail("force must be finite");
    if (!(f.scale >= 0.0 && f.scale <= 1.0)) fail("scale must be in [0, 1]");
    if (!(std::isfinite(f.limit) && f.limit >= 0.0)) fail("limit must be finite and >= 0");
    int input = -1;
    if (f.input != "all") {
      input = planning.inputIndex(f.input);
      if (input < 0) fail("the robot has no input '" + f.input + "'");
    }
    inputs_.push_back(input);
  }
  held_.resize(faults_.size());
  holding_.assign(faults_.size(), false);
}

void FaultInjector::corruptReadings(double tau, control::SensorReadings& r) {
  if (faults_.empty()) return;
  if (!have_last_) {  // sizes the copies once (the first tick is the warm-up)
    last_ = current_ = r;
    for (auto& h : held_)
      h = r;
    have_last_ = true;
  }
  current_ = r;  // this tick's clean readings, the next tick's `last_`
  const control::SensorReadings& clean = last_;  // the previous tick's, uncorrupted
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (!isSensorFault(f.kind)) continue;
    if (!f.active(tau)) {
      holding_[i] = false;
      continue;
    }
    const bool first = !holding_[i];
    holding_[i] = true;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    switch (f.kind) {
      case FaultKind::kDropoutHold:
        if (first) copyChannel(f.channel, clean, held_[i]);
        copyChannel(f.channel, held_[i], r);
        continue;
      case FaultKind::kFrozen:
        if (first) copyChannel(f.channel, r, held_[i]);
        copyChannel(f.channel, held_[i], r);
        continue;
      default:
        break;
    }
    // value-wise faults
    const auto apply = [&](auto&& vec) {
      for (int k = 0; k < vec.size(); ++k) {
        double& v = vec[k];
        switch (f.kind) {
          case FaultKind::kDropout:
          case FaultKind::kNan:
            v = nan;
            break;
          case FaultKind::kInf:
            v = inf;
            break;
          case FaultKind::kSpike:
          case FaultKind::kBias:
            v += f.magnitude;
            break;
          case FaultKind::kNoise:
            v += f.magnitude * normal_(rng_);
            break;
          default:
            break;
        }
      }
    };
    switch (f.channel) {
      case SensorChannel::kArmEncoders:
        apply(r.joint_position);
        apply(r.joint_velocity);
        break;
      case SensorChannel::kWheelEncoders:
        apply(r.wheel_angle);
        apply(r.wheel_rate);
        break;
      case SensorChannel::kImu: {
        apply(r.imu_angular_velocity);
        if (f.kind == FaultKind::kSpike || f.kind == FaultKind::kBias) {
          r.imu_orientation = r.imu_orientation * Eigen::Quaterniond(Eigen::AngleAxisd(
                                                      f.magnitude, Eigen::Vector3d::UnitX()));
        } else if (f.kind == FaultKind::kNoise) {
          const Eigen::Vector3d w(normal_(rng_), normal_(rng_), normal_(rng_));
          const double angle = f.magnitude * w.norm();
          if (angle > 0.0)
            r.imu_orientation =
                r.imu_orientation * Eigen::Quaterniond(Eigen::AngleAxisd(angle, w.normalized()));
        } else {
          apply(r.imu_orientation.coeffs());
        }
        break;
      }
      case SensorChannel::kTorqueSensors:
        apply(r.joint_torque);
        break;
      case SensorChannel::kForceSensor:
        apply(r.wrist_wrench);
        break;
    }
  }
  std::swap(last_, current_);
}

void FaultInjector::corruptTorques(double tau, Eigen::Ref<Eigen::VectorXd> torque) const {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    const Fault& f = faults_[i];
    if (!f.active(tau)) continue;
    if (f.kind != FaultKind::kWeakMotor && f.kind != FaultKind::kDeadMotor &&
        f.kind != FaultKind::kSaturation)
      continue;
    for (int k = 0; k < torque.size(); ++k) {
      if (inputs_[i] >= 0 && inputs_[i] != k) continue;
      if (f.kind == FaultKind::kWeakMotor) torque[k] *= f.scale;
      if (f.kind == FaultKind::kDeadMotor) torque[k] = 0.0;
      if (f.kind == FaultKind::kSaturation) torque[k] = std::clamp(torque[k], -f.limit, f.limit);
    }
  }
}

Eigen::Vector3d FaultInjector::basePush(double tau) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Fault& f : faults_)
    if (f.kind == FaultKind::kPush && f.target == PushTarget::kBase && f.active(tau))
      sum += f.force;
  return sum;
}

Eigen::Vector3d FaultInjector::gripperPush(double tau) const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Fault& f : faults_)
    if (f.kind == FaultKind::kPush && f.target == PushTarget::kGripper && f.active(tau))
      sum += f.force;
  return sum;
}

control::MpcFault FaultInjector::mpcFault(double tau) const {
  control::MpcFault out = control::MpcFault::kNone;
  for (const Fault& f : faults_) {
    if (!f.active(tau)) continue;
    if (f.kind == FaultKind::kMpcFailure) return control::MpcFault::kFail;
    if (f.kind == FaultKind::kMpcStall) out = control::MpcFault::kStall;
  }
  return out;
}

}  // namespace aimpc::sim

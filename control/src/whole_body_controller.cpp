#include "aimpc/control/whole_body_controller.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "aimpc/interaction/augmented_jacobian_force.h"
#include "aimpc/model/actuation.h"
#include "aimpc/model/frame_kinematics.h"
#include "aimpc/model/kinematics.h"
#include "aimpc/ocp/robot_problem.h"

namespace aimpc::control {

const char* toString(CommandStatus status) {
  switch (status) {
    case CommandStatus::kOk:
      return "ok";
    case CommandStatus::kNoPolicy:
      return "no_policy";
    case CommandStatus::kBadReading:
      return "bad_reading";
    case CommandStatus::kNonFinite:
      return "non_finite";
    case CommandStatus::kStopped:
      return "stopped";
  }
  return "unknown";
}

namespace {

const model::RobotModel& requireRobot(const ControllerConfig& c) {
  if (!c.robot) throw std::invalid_argument("controller: no robot model");
  return *c.robot;
}

}  // namespace

Eigen::VectorXd initialState(const model::RobotModel& robot, const TaskSettings& task) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(robot.nx());
  for (const auto& [name, value] : task.initial_pose) {
    const int i = robot.dofIndex(name);
    if (i < 0)
      throw std::invalid_argument("controller: initial pose names '" + name +
                                  "', which is not a dof of the planning model");
    if (!std::isfinite(value))
      throw std::invalid_argument("controller: initial pose of '" + name + "' is not finite");
    x[i] = value;
  }
  return x;
}

namespace {

ocp::RobotProblemSettings problemSettings(const model::RobotModel& robot, const TaskSettings& s) {
  ocp::RobotProblemSettings weights = ocp::defaultRobotProblemSettings(robot);
  if (s.task == TaskType::kBalance || s.task == TaskType::kDrive) return weights;
  weights.end_effector_cost = true;
  weights.end_effector_weights << s.ee_position_weight, s.ee_position_weight, s.ee_position_weight,
      s.ee_orientation_weight, s.ee_orientation_weight, s.ee_orientation_weight;
  for (const int i : nonBaseJointDofs(robot)) {
    weights.state_weights[i] = 1.0;
    weights.terminal_weights[i] = 10.0;
  }
  if (s.task == TaskType::kDoor && s.door_ball_weight > 0.0 && robot.hasOmniwheels())
    for (const int i : {robot.omniwheels().dof_x, robot.omniwheels().dof_y}) {
      weights.state_weights[i] = s.door_ball_weight;
      weights.terminal_weights[i] = 10.0 * s.door_ball_weight;
    }
  return weights;
}

}  // namespace

WholeBodyController::WholeBodyController(ControllerConfig config)
    : config_(std::move(config)),
      robot_(config_.robot),
      nv_(requireRobot(config_).nv()),
      nx_(robot_->nx()),
      nu_(robot_->nu()),
      grasp_(robot_->frameIndex(config_.grasp_frame)),
      x_start_(control::initialState(*robot_, config_.task)),
      estimator_(*robot_),
      force_observer_(*robot_, config_.task.force_observer_gain),
      kin_(*robot_),
      ref_(nx_, nu_, 128),
      offset_(Eigen::VectorXd::Zero(nv_)),
      last_torque_(Eigen::VectorXd::Zero(nu_)),
      jee_(3, nv_),
      jee_rot_(3, nv_),
      supervisor_(config_.safety, config_.control_period > 0.0 ? config_.control_period : 1.0) {
  const TaskSettings& s = config_.task;
  if (grasp_ < 0)
    throw std::invalid_argument("controller: the planning model has no frame '" +
                                config_.grasp_frame + "'");
  if (!(config_.control_period > 0.0) || !std::isfinite(config_.control_period))
    throw std::invalid_argument("controller: control_period must be > 0");
  const double ratio = s.mpc_period / config_.control_period;
  mpc_every_ = static_cast<int>(std::lround(ratio));
  if (mpc_every_ < 1 || std::abs(ratio - mpc_every_) > 1e-6 * ratio)
    throw std::invalid_argument("controller: mpc_period " + std::to_string(s.mpc_period) +
                                " s is not a whole multiple of the control period " +
                                std::to_string(config_.control_period) + " s");
  n_base_ = robot_->hasOmniwheels() ? 5 : 0;
  if (config_.safety.enabled)
    fallback_.emplace(*robot_, x_start_, config_.control_period, config_.fallback);

  // The grasp-point pose at the start state with the base upright: the task's first reference.
  Eigen::VectorXd x_up = x_start_;
  if (robot_->hasOmniwheels())
    x_up[robot_->omniwheels().dof_pitch] = x_up[robot_->omniwheels().dof_roll] = 0.0;
  model::forwardKinematics(*robot_, kin_, x_up.head(nv_));
  const model::FramePose pose0 = model::framePose(*robot_, kin_, grasp_);
  const Eigen::Quaterniond q0(pose0.rotation);
  if (s.task == TaskType::kDoor) {
    tasks::DoorTaskSettings d;
    d.target = s.door_target_deg * M_PI / 180.0;
    d.max_rate = s.door_max_rate;
    d.max_acceleration = s.door_max_acceleration;
    d.nominal_radius = s.door_nominal_radius;
    d.ball_arc = s.door_ball_arc && robot_->hasOmniwheels();
    d.ekf.measurement_std = s.door_measurement_std;
    d.ekf.gate_nis = s.door_gate_nis;
    d.replan_time_constant = s.door_replan_time_constant;
    d.hinge_side = s.door_hinge_side;
    d.direction_from_motion = s.door_direction_from_motion;
    d.yaw_std = s.door_yaw_std;
    door_.emplace(d);
  }
  task_.emplace(config_.task, *robot_, x_start_, pose0.translation,
                Eigen::Vector4d(q0.w(), q0.x(), q0.y(), q0.z()), door_ ? &*door_ : nullptr);

  problem_ = ocp::makeRobotProblem(*robot_, problemSettings(*robot_, s));
  robot_dynamics_ = dynamic_cast<ocp::RobotDynamics*>(problem_.dynamics.get());
  if (config_.interaction) {
    env_dynamics_ = std::make_shared<ocp::RobotEnvironmentDynamics>(*robot_, config_.grasp_frame);
    problem_.dynamics = env_dynamics_;
    diag_.environment = env_dynamics_->parameters();
    config_.interaction->reset();
  }
  if (s.offset_observer_gain > 0.0) offset_observer_.emplace(*robot_, s.offset_observer_gain);

  span_ = config_.mpc.grid.horizon() + 0.1;
  task_->fill(0.0, s.settle_time, span_, ref_);
  params_ = Eigen::VectorXd::Zero(nv_ + (env_dynamics_ ? 2 + model::kPackedEnvironmentSize : 0));
  // Applies the parameters of an observation to the model, right before the update using it.
  auto apply = [rd = robot_dynamics_, env = env_dynamics_, nv = nv_, period = s.mpc_period,
                last_t = -1.0](const Eigen::VectorXd& p) mutable {
    if (env)
      env->setExternalForce(p.head(nv));
    else
      rd->setExternalForce(p.head(nv));
    if (!env || p[nv] < 0.5) return;
    model::EnvironmentParameters e = env->parameters();
    model::unpackEnvironmentParameters(p.tail(model::kPackedEnvironmentSize), e);
    const double t = p[nv + 1];
    // the rate limit over the time since the last applied set (real-time updates can be skipped)
    env->setParameters(e, last_t >= 0.0 ? std::max(t - last_t, 0.0) : period);
    last_t = t;
  };
  mpc_ = std::make_unique<MpcDriver>(problem_, config_.mpc, ref_, s.mpc_period, s.mpc_latency,
                                     config_.realtime, apply, static_cast<int>(params_.size()));

  command_.torque = Eigen::VectorXd::Zero(nu_);
  diag_.x = x_start_;
  diag_.reference = x_start_;
}

void WholeBodyController::startTask(const Eigen::Vector3d& ee, const Eigen::VectorXd& x,
                                    bool grasp) {
  task_->rebaseEndEffector(ee);
  const TaskType type = config_.task.task;
  Eigen::Vector2d ball(ee.x(), ee.y());
  if (robot_->hasOmniwheels()) {
    const auto& w = robot_->omniwheels();
    ball = Eigen::Vector2d(x[w.dof_x], x[w.dof_y]);
    if (type == TaskType::kPush || type == TaskType::kDoor) task_->rebaseBall(ball);
  }
  if (door_ && grasp) door_->start(ee, ball);
}

void WholeBodyController::updateForceEstimate(const SensorReadings& readings) {
  const Eigen::VectorXd& x = estimator_.state();
  if (tick_ == 0) {
    force_observer_.reset(x.head(nv_), x.tail(nv_));
    return;
  }
  model::actuationForce(*robot_, kin_, x.head(nv_), readings.joint_torque, false);
  force_observer_.update(config_.control_period, x.head(nv_), x.tail(nv_), kin_.actuation_force);
  interaction::augmentedJacobianForce(jee_, force_observer_.externalForce(), n_base_, lambda_);
}

void WholeBodyController::updateMpc(double t) {
  const TaskSettings& s = config_.task;
  if (config_.mpc_fault) {
    const MpcFault fault = config_.mpc_fault(t);
    if (fault != MpcFault::kNone) {
      diag_.mpc_updated = false;
      mpc_failed_ = fault == MpcFault::kFail;
      return;
    }
  }
  task_->fill(t, s.settle_time, span_, ref_);
  params_.head(nv_) = offset_;
  if (env_dynamics_) {
    params_[nv_] = engaged_ ? 1.0 : 0.0;
    params_[nv_ + 1] = t;
    model::packEnvironmentParameters(diag_.environment,
                                     params_.tail(model::kPackedEnvironmentSize));
  }
  mpc_->update(t, estimator_.state(), ref_, params_);
  if (tick_ == 0) mpc_->waitForFirstUpdate();
  if (!mpc_->realtime()) {
    mpc_failed_ = !mpc_->lastUpdate().published;
    mpc_ok_ = !mpc_failed_;
  }
}

const Command& WholeBodyController::update(double t, const SensorReadings& readings) {
  const TaskSettings& s = config_.task;
  const double dt = config_.control_period;
  const double tau = t - s.settle_time;  // task clock
  command_.status = CommandStatus::kOk;
  if (tick_ == 0) estimator_.reset(config_.initial_ball_position, readings);
  if (!estimator_.update(readings)) command_.status = CommandStatus::kBadReading;
  const Eigen::VectorXd& x = estimator_.state();

  const Mode before = modes_.mode();
  const bool grasps = graspsObject(s.task);
  const Mode mode = modes_.step(tau, grasps, task_->motionDone(tau), graspTime(s));
  const bool starting = !task_started_ && modes_.taskActive();
  if (starting) task_started_ = true;
  // the interaction begins with the task, or with the grasp for a task that grasps
  const bool engaging = !engaged_ && (grasps ? mode == Mode::kGrasp : starting);
  if (engaging) engaged_ = true;
  if (mode == Mode::kStop && before != Mode::kStop) task_->freeze(tau);
  const bool running = task_started_ && mode != Mode::kStop && mode != Mode::kRelease;
  const bool interacting = running && engaged_;
  diag_.task_time = tau;
  diag_.ee_reference = task_->eePosition(tau);
  diag_.ee_tracking = task_->reaching(tau);

  // The grasp point seen through the estimate, once per tick for everything below.
  model::forwardKinematics(*robot_, kin_, x.head(nv_));
  model::frameJacobians(*robot_, kin_, grasp_, jee_, jee_rot_);
  const Eigen::Vector3d ee = model::framePose(*robot_, kin_, grasp_).translation;
  if (starting || engaging)  // the references start at the measured pose
    startTask(ee, x, engaging);
  else if (door_ && interacting)  // unusable readings hold the estimate: the EKF only predicts
    door_->update(dt, command_.status == CommandStatus::kBadReading
                          ? Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())
                          : ee);
  if (running) task_->setNow(tau);
  diag_.door = door_ && door_->started();
  if (diag_.door) {
    diag_.door_desired = door_->desiredAngle();
    diag_.door_estimated = door_->estimatedAngle();
    diag_.door_remaining = door_->remainingTime();
    diag_.door_yaw = door_->ekf().yaw();
  }

  updateForceEstimate(readings);
  if (config_.interaction && interacting) {
    const interaction::InteractionTask it = task_->interactionTask(tau);
    interaction::InteractionMeasurement im;
    im.p = ee;
    im.pdot.noalias() = jee_ * x.tail(nv_);
    im.force_applied = -lambda_;
    im.force_valid = t >= 5.0 / s.force_observer_gain;  // the observer has settled
    config_.interaction->update(dt, it, im, diag_.environment);
    diag_.terms = config_.interaction->terms();
  }
  if (mode == Mode::kRelease || mode == Mode::kStop) {  // let go: the MPC plans with the robot
                                                        // alone (rate-limited)
    const int frame = diag_.environment.frame;
    diag_.environment = model::EnvironmentParameters{};
    diag_.environment.frame = frame;
    diag_.terms = interaction::InteractionTerms{};
  }
  // Model offset from the commanded torques, frozen once an interaction starts.
  if (offset_observer_ && !(config_.interaction && engaged_)) {
    if (tick_ == 0) {
      offset_observer_->reset(x.head(nv_), x.tail(nv_));
    } else {
      model::actuationForce(*robot_, kin_, x.head(nv_), last_torque_, false);
      offset_observer_->update(dt, x.head(nv_), x.tail(nv_), kin_.actuation_force);
      offset_ += (dt * s.offset_observer_gain) * (offset_observer_->externalForce() - offset_);
    }
  }
  mpc_failed_ = mpc_ok_ = false;
  diag_.mpc_updated = tick_ % mpc_every_ == 0 && !fallback_engaged_;
  if (diag_.mpc_updated) updateMpc(t);
  if (mpc_->realtime()) {  // what the thread did since the last tick
    const long updates = mpc_->updates(), failures = mpc_->failures();
    mpc_failed_ = mpc_failed_ || failures > mpc_failures_seen_;
    mpc_ok_ = updates - failures > mpc_updates_seen_ - mpc_failures_seen_;
    mpc_updates_seen_ = updates;
    mpc_failures_seen_ = failures;
  }

  // The low level: tau = u*(t) + K(t) (x - x*(t)), limited.
  const mpc::Policy& policy = mpc_->policy(t);
  Eigen::VectorXd& u = command_.torque;
  bool saturated = false;
  const bool readings_ok = command_.status != CommandStatus::kBadReading;
  if (policy.evaluate(t, x, u)) {
    for (int k = 0; k < nu_; ++k) {
      const double limit = robot_->input(k).limit;
      saturated = saturated || std::abs(u[k]) >= limit;
      u[k] = std::clamp(u[k], -limit, limit);
    }
  } else {
    if (!policy.empty())
      command_.status = CommandStatus::kNonFinite;
    else if (command_.status == CommandStatus::kOk)
      command_.status = CommandStatus::kNoPolicy;
    u.setZero();
  }
  diag_.policy_age =
      policy.empty() ? std::numeric_limits<double>::quiet_NaN() : t - policy.times.front();

  // The safety supervisor (safety_supervisor.h) on what this tick saw.
  SafetyInputs in;
  in.time = t;
  in.state_finite = x.allFinite() && command_.status != CommandStatus::kNonFinite &&
                    lambda_.allFinite() && force_observer_.externalForce().allFinite();
  in.reading_ok = readings_ok;
  if (robot_->hasOmniwheels()) {
    const auto& w = robot_->omniwheels();
    in.tilt = std::hypot(x[w.dof_pitch], x[w.dof_roll]);
    in.tilt_rate = std::hypot(x[nv_ + w.dof_pitch], x[nv_ + w.dof_roll]);
  }
  in.policy_age = diag_.policy_age;
  in.mpc_update_failed = mpc_failed_;
  in.mpc_update_ok = mpc_ok_;
  const bool observer_settled = t >= 5.0 / s.force_observer_gain;
  if (config_.interaction && interacting && observer_settled) in.force = lambda_.norm();
  // Before the grasp of a task that grasps (settling, the approach) the arm is free: once the
  // observer has settled (5 / its gain) on usable readings, it should see no force at the
  // gripper. (Not after a release: the let-go transient; not for tasks without a grasp, whose
  // arm is never in contact: a residual there is an estimate error, not a contact.)
  if (!readings_ok) last_bad_reading_ = t;
  if (grasps && !engaged_ && t >= 5.0 / s.force_observer_gain &&
      t - last_bad_reading_ >= 5.0 / s.force_observer_gain)
    in.free_force = lambda_.norm();
  in.saturated = saturated;
  in.door_gated = door_ && door_->started() && door_->ekf().overGateInARow() > 0;
  in.filter_gated = config_.interaction && interacting && config_.interaction->lastSampleGated();
  if (interacting && diag_.ee_tracking) in.tracking_error = (ee - diag_.ee_reference).norm();
  in.fallback_failed = fallback_failed_;
  const SafetyAction action = supervisor_.step(in);
  if (action >= SafetyAction::kAbort && !modes_.aborted()) modes_.abort();
  diag_.fallback = false;
  if (action == SafetyAction::kFallback && fallback_) {
    if (!fallback_engaged_) fallback_->engage(x, offset_);
    fallback_engaged_ = true;
    fallback_failed_ = !fallback_->control(x, u);
    diag_.fallback = true;
    if (command_.status == CommandStatus::kNonFinite || command_.status == CommandStatus::kNoPolicy)
      command_.status = CommandStatus::kOk;
    if (fallback_failed_) command_.status = CommandStatus::kNonFinite;
  } else if (action == SafetyAction::kStop) {
    u.setZero();
    command_.status = CommandStatus::kStopped;
  }
  command_.safety = action;
  last_torque_ = u;
  command_.mode = mode;
  command_.grasp = modes_.grasping();
  diag_.x = x;
  task_->state(tau, diag_.reference);
  diag_.force_applied = -lambda_;
  ++tick_;
  return command_;
}

}  // namespace aimpc::control

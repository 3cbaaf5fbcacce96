#include "aimpc/sim/closed_loop.h"

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "aimpc/interaction/augmented_jacobian_force.h"
#include "aimpc/interaction/momentum_observer.h"
#include "aimpc/model/actuation.h"
#include "aimpc/model/frame_kinematics.h"
#include "aimpc/model/kinematics.h"
#include "aimpc/mpc/mpc_thread.h"
#include "aimpc/ocp/robot_dynamics.h"
#include "aimpc/ocp/robot_environment_dynamics.h"
#include "aimpc/ocp/robot_problem.h"
#include "aimpc/sim/ballbot_state.h"
#include "aimpc/sim/door_scene.h"
#include "aimpc/sim/measurement_model.h"
#include "aimpc/sim/mujoco_handle.h"
#include "aimpc/sim/robot_model_builder.h"
#include "aimpc/sim/statistics.h"
#include "aimpc/sim/task_reference.h"
#include "aimpc/tasks/door_task.h"

namespace aimpc::sim {

const char* toString(TaskType t) {
  switch (t) {
    case TaskType::kBalance:
      return "balance";
    case TaskType::kDrive:
      return "drive";
    case TaskType::kReach:
      return "reach";
    case TaskType::kPush:
      return "push";
    case TaskType::kDoor:
      return "door";
    case TaskType::kLift:
      return "lift";
  }
  return "unknown";
}

namespace {

using Clock = std::chrono::steady_clock;

// Force the robot applies through the active equality `eq` (a connect: its three constraint
// rows are world x, y, z on body1, the gripper) [N, world]; zero when inactive or absent.
Eigen::Vector3d graspForce(const mjModel* m, const mjData* d, int eq) {
  Eigen::Vector3d f = Eigen::Vector3d::Zero();
  if (eq < 0 || !m->eq_active[eq]) return f;
  for (int i = 0, row = 0; i < d->nefc && row < 3; ++i)
    if (d->efc_type[i] == mjCNSTR_EQUALITY && d->efc_id[i] == eq) f[row++] = -d->efc_force[i];
  return f;
}

// "geom_a / geom_b" of the first contact that involves a door_frame_* geom.
std::string frameContactPair(const mjModel* m, const mjData* d) {
  for (int i = 0; i < d->ncon; ++i) {
    const char* a = mj_id2name(m, mjOBJ_GEOM, d->contact[i].geom1);
    const char* b = mj_id2name(m, mjOBJ_GEOM, d->contact[i].geom2);
    const std::string sa = a ? a : "?", sb = b ? b : "?";
    if (sa.rfind("door_frame", 0) == 0 || sb.rfind("door_frame", 0) == 0) return sa + " / " + sb;
  }
  return "";
}

double tiltDeg(const model::RobotModel& m, const Eigen::VectorXd& x) {
  const auto& w = m.omniwheels();
  return std::acos(std::clamp(std::cos(x[w.dof_pitch]) * std::cos(x[w.dof_roll]), -1.0, 1.0)) *
         180.0 / M_PI;
}

}  // namespace

RunSummary runClosedLoop(const RunOptions& o, std::ostream& log, std::ostream& timing) {
  const Scenario& sc = o.scenario;
  const MjModelPtr truth =
      loadModel(!o.truth_model.empty() ? o.truth_model
                : sc.scene.empty()     ? truthModelPath()
                                       : modelsDirectory() + "/truth/" + sc.scene + ".xml");
  const int grasp_eq = mj_name2id(truth.get(), mjOBJ_EQUALITY, "grasp");
  const MjModelPtr planning_mj =
      loadModel(o.planning_model.empty() ? planningModelPath() : o.planning_model);
  const model::RobotModel robot = buildRobotModel(planning_mj.get());
  const int nv = robot.nv(), nx = robot.nx(), nu = robot.nu();
  // Profile mismatch: the truth base differs from what the planning model believes.
  const int base_body = mj_name2id(truth.get(), mjOBJ_BODY, "base");
  if (base_body < 0) throw MujocoError("truth model: body 'base' is missing");
  truth->body_mass[base_body] *= o.profile.base_mass_scale;
  truth->body_inertia[3 * base_body] *= o.profile.base_mass_scale;
  truth->body_inertia[3 * base_body + 1] *= o.profile.base_mass_scale;
  truth->body_inertia[3 * base_body + 2] *= o.profile.base_mass_scale;
  for (int i = 0; i < 3; ++i)
    truth->body_ipos[3 * base_body + i] += o.profile.base_com_offset[i];
  // A point mass at the grasp site, rigid on the gripper (inertia about the new COM kept: a
  // compact payload). The lift grasps it when its task starts; otherwise it is there from t = 0.
  const auto addPayload = [&]() {
    const int gb = mj_name2id(truth.get(), mjOBJ_BODY, "gripper");
    const int gs = mj_name2id(truth.get(), mjOBJ_SITE, "grasp");
    if (gb < 0 || gs < 0) throw MujocoError("truth model: gripper body or grasp site missing");
    const double m0 = truth->body_mass[gb], m1 = m0 + sc.payload_mass;
    for (int i = 0; i < 3; ++i)
      truth->body_ipos[3 * gb + i] =
          (m0 * truth->body_ipos[3 * gb + i] + sc.payload_mass * truth->site_pos[3 * gs + i]) / m1;
    truth->body_mass[gb] = m1;
  };
  if (sc.payload_mass > 0.0 && sc.task != TaskType::kLift) addPayload();
  if (sc.task == TaskType::kDoor) applyDoorParameters(truth.get(), sc.door_overrides);
  const MjDataPtr d = makeData(truth.get());
  const BallbotTruthState state(truth.get(), robot);
  for (int k = 0; k < nu; ++k)
    if (mj_name2id(truth.get(), mjOBJ_ACTUATOR, robot.input(k).name.c_str()) != k)
      throw MujocoError("truth model: actuator " + std::to_string(k) + " is not '" +
                        robot.input(k).name + "'");
  const int wrist_servo = mj_name2id(truth.get(), mjOBJ_ACTUATOR, "wrist_servo");
  const double dt = truth->opt.timestep;
  const int mpc_every = std::max(1, static_cast<int>(std::lround(sc.mpc_period / dt)));
  const int log_every = std::max(1, static_cast<int>(std::lround(sc.log_period / dt)));
  const long steps = std::lround((sc.settle_time + sc.duration) / dt);

  // Initial state and references.
  const auto& w = robot.omniwheels();
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(nx);
  const char* arm[3] = {"shoulder_yaw", "shoulder_pitch", "elbow"};
  for (int i = 0; i < 3; ++i)
    if (const int j = robot.dofIndex(arm[i]); j >= 0) x0[j] = sc.initial_arm[i];
  x0[w.dof_pitch] = sc.initial_pitch;
  x0[w.dof_roll] = sc.initial_roll;
  state.write(truth.get(), d.get(), x0);
  const int grasp = robot.frameIndex("grasp");
  model::RobotData kin(robot);
  Eigen::VectorXd x_up = x0;
  x_up[w.dof_pitch] = x_up[w.dof_roll] = 0.0;
  model::forwardKinematics(robot, kin, x_up.head(nv));
  const model::FramePose pose0 = model::framePose(robot, kin, grasp);
  const Eigen::Quaterniond q0(pose0.rotation);
  tasks::DoorTaskSettings door_settings;
  door_settings.target = sc.door_target_deg * M_PI / 180.0;
  door_settings.max_rate = sc.door_max_rate;
  door_settings.max_acceleration = sc.door_max_acceleration;
  door_settings.nominal_radius = sc.door_nominal_radius;
  door_settings.ball_arc = sc.door_ball_arc;
  door_settings.ekf.measurement_std = std::max(1e-3, o.profile.imu_angle_noise * 1.2);
  tasks::DoorTask door(door_settings);
  TaskReference task(sc, robot, x0, pose0.translation,
                     Eigen::Vector4d(q0.w(), q0.x(), q0.y(), q0.z()), &door);

  ocp::RobotProblemSettings weights = ocp::defaultRobotProblemSettings(robot);
  if (sc.task == TaskType::kReach || sc.task == TaskType::kPush || sc.task == TaskType::kDoor ||
      sc.task == TaskType::kLift) {
    weights.end_effector_cost = true;
    weights.end_effector_weights << sc.ee_position_weight, sc.ee_position_weight,
        sc.ee_position_weight, sc.ee_orientation_weight, sc.ee_orientation_weight,
        sc.ee_orientation_weight;
    for (const char* j : arm) {
      const int i = robot.dofIndex(j);
      weights.state_weights[i] = 1.0;
      weights.terminal_weights[i] = 10.0;
    }
    if (sc.task == TaskType::kDoor && sc.door_ball_weight > 0.0)
      for (const int i : {w.dof_x, w.dof_y}) {
        weights.state_weights[i] = sc.door_ball_weight;
        weights.terminal_weights[i] = 10.0 * sc.door_ball_weight;
      }
  }
  ocp::OptimalControlProblem problem = ocp::makeRobotProblem(robot, weights);
  auto* robot_dynamics = dynamic_cast<ocp::RobotDynamics*>(problem.dynamics.get());
  std::shared_ptr<ocp::RobotEnvironmentDynamics> env_dynamics;
  model::EnvironmentParameters env_params;
  if (o.controller) {
    env_dynamics = std::make_shared<ocp::RobotEnvironmentDynamics>(robot, "grasp");
    problem.dynamics = env_dynamics;
    env_params = env_dynamics->parameters();
    o.controller->reset();
  }
  const auto setOffset = [&](const Eigen::Ref<const Eigen::VectorXd>& f) {
    if (env_dynamics)
      env_dynamics->setExternalForce(f);
    else
      robot_dynamics->setExternalForce(f);
  };
  std::unique_ptr<interaction::MomentumObserver> observer;
  if (sc.offset_observer_gain > 0.0)
    observer = std::make_unique<interaction::MomentumObserver>(robot, sc.offset_observer_gain);
  Eigen::VectorXd offset = Eigen::VectorXd::Zero(nv);
  interaction::MomentumObserver force_observer(robot, sc.force_observer_gain);
  const int n_base = robot.hasOmniwheels() ? 5 : 0;
  const int gripper_body = mj_name2id(truth.get(), mjOBJ_BODY, "gripper");
  const int grasp_site = mj_name2id(truth.get(), mjOBJ_SITE, "grasp");
  Eigen::MatrixXd jee(3, nv), jee_r(3, nv);
  Eigen::Vector3d force_sum = Eigen::Vector3d::Zero(), lambda_est = Eigen::Vector3d::Zero();
  long force_n = 0;
  ocp::Reference ref(nx, nu, 128);
  const double span = o.mpc.grid.horizon() + 0.1;
  const double settle = sc.settle_time;
  task.fill(0.0, settle, span, ref);

  MeasurementModel sensors(robot, o.profile, o.seed);
  std::unique_ptr<mpc::Mpc> sync_mpc;
  std::unique_ptr<mpc::MpcThread> rt_mpc;
  // Real-time mode: the offset force, and with an interaction controller a flag (task started),
  // the observation time and the packed environment terms, go with each observation and are
  // applied in the MPC thread before the update that uses them:
  // [offset (nv), active, t, environment (model::kPackedEnvironmentSize)].
  const int n_rt = nv + (env_dynamics ? 2 + model::kPackedEnvironmentSize : 0);
  Eigen::VectorXd rt_params = Eigen::VectorXd::Zero(n_rt);
  if (o.realtime) {
    auto apply = [setOffset, env_dynamics, nv, period = sc.mpc_period,
                  last_t = -1.0](const Eigen::VectorXd& p) mutable {
      setOffset(p.head(nv));
      if (!env_dynamics || p[nv] < 0.5) return;
      model::EnvironmentParameters env = env_dynamics->parameters();
      model::unpackEnvironmentParameters(p.tail(model::kPackedEnvironmentSize), env);
      const double t = p[nv + 1];
      // the rate limit over the time since the last applied set (updates can be skipped)
      env_dynamics->setParameters(env, last_t >= 0.0 ? std::max(t - last_t, 0.0) : period);
      last_t = t;
    };
    rt_mpc = std::make_unique<mpc::MpcThread>(problem, o.mpc, ref, sc.mpc_period, apply, n_rt);
  } else {
    sync_mpc = std::make_unique<mpc::Mpc>(problem, o.mpc);
  }
  mpc::Policy active, pending;
  double pending_from = -1.0;

  // Log header.
  log << "time";
  for (int i = 0; i < nv; ++i)
    log << ",q_" << robot.dof(i).name;
  for (int i = 0; i < nv; ++i)
    log << ",v_" << robot.dof(i).name;
  for (int i = 0; i < nv; ++i)
    log << ",ref_q_" << robot.dof(i).name;
  for (int i = 0; i < nv; ++i)
    log << ",ref_v_" << robot.dof(i).name;
  for (int k = 0; k < nu; ++k)
    log << ",u_" << robot.input(k).name;
  for (int k = 0; k < nu; ++k)
    log << ",tau_meas_" << robot.input(k).name;
  log << ",ee_x,ee_y,ee_z,ee_ref_x,ee_ref_y,ee_ref_z,tilt_deg,mpc_status"
      << ",f_ee_x,f_ee_y,f_ee_z,env_mass,env_damping,env_stiffness,env_static_force"
      << ",term_feedback,term_adaptive,force_est_x,force_est_y,force_est_z"
      << ",grasp_force_x,grasp_force_y,grasp_force_z,door_ref_deg,door_est_deg,door_true_deg\n";
  timing << "time,solve_ms,status,iterations,cost\n";
  log.precision(9);
  timing.precision(9);

  RunSummary r;
  Eigen::VectorXd x(nx), xm(nx), u(nu), xr(nx), tau_meas = Eigen::VectorXd::Zero(nu);
  const int lat = std::max(0, o.profile.actuation_latency_ticks);
  std::vector<Eigen::VectorXd> queue(lat + 1, Eigen::VectorXd::Zero(nu));
  std::vector<double> solve_ms;
  solve_ms.reserve(steps / mpc_every + 2);
  const char* last_status = "none";
  double ee_sq = 0.0;
  long ee_n = 0;
  Eigen::Vector2d start(x0[w.dof_x], x0[w.dof_y]);
  bool task_started = false;
  bool rebase_pending = false;
  double door_ref_deg = 0.0, door_est_deg = 0.0, door_true_deg = 0.0;
  double door_sq_est = 0.0, door_sq_true = 0.0, lift_sq = 0.0;
  long door_n = 0, lift_n = 0, grasp_force_n = 0;
  double grasp_force_sum = 0.0;
  const Eigen::Vector2d path = sc.goal - start;
  const auto wall_start = Clock::now();
  for (long step = 0; step <= steps; ++step) {
    const double t = step * dt;
    state.read(truth.get(), d.get(), x);
    const double tau = t - settle;  // task clock
    const double tilt = tiltDeg(robot, x);
    const Eigen::Vector2d ball(x[w.dof_x], x[w.dof_y]);
    if (!task_started && tau >= -1e-12) {
      task_started = true;
      start = ball;
      rebase_pending = true;
      if (grasp_eq >= 0) {  // grasp: connect the grasp point where it is now
        const int b2 = truth->eq_obj2id[grasp_eq];
        const Eigen::Map<const Eigen::Vector3d> pg(d->site_xpos + 3 * grasp_site),
            pb(d->xpos + 3 * b2);
        const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rb(d->xmat + 9 * b2);
        Eigen::Map<Eigen::Vector3d>(truth->eq_data + mjNEQDATA * grasp_eq + 3) =
            rb.transpose() * (pg - pb);
        truth->eq_active[grasp_eq] = 1;
      }
      if (sc.task == TaskType::kLift && sc.payload_mass > 0.0) addPayload();
    }
    if (task_started) {
      r.max_tilt_deg = std::max(r.max_tilt_deg, tilt);
      r.drift = std::max(r.drift, (ball - start).norm());
      if (sc.task == TaskType::kDrive && path.norm() > 0)
        r.overshoot = std::max(r.overshoot, (ball - sc.goal).dot(path.normalized()));
    } else {
      r.settle_max_tilt_deg = std::max(r.settle_max_tilt_deg, tilt);
      r.settle_drift = std::max(r.settle_drift, (ball - start).norm());
    }
    model::forwardKinematics(robot, kin, x.head(nv));
    const Eigen::Vector3d ee = model::framePose(robot, kin, grasp).translation;
    const Eigen::Vector3d ee_ref = task.eePosition(tau);
    if (task.reaching(tau)) {
      const double e = (ee - ee_ref).norm();
      ee_sq += e * e;
      ++ee_n;
      r.ee_max_error = std::max(r.ee_max_error, e);
    }
    if (tilt > sc.fall_tilt_deg) {
      r.fell = true;
      r.fault = fmt::format("fell over at t = {:.3f} s (tilt {:.1f} deg)", t, tilt);
    }
    if (step == steps || r.fell) {
      r.sim_time = t;
      r.final_error = sc.task == TaskType::kDrive ? (ball - sc.goal).norm() : 0.0;
      break;
    }
    sensors.measureState(x, xm);
    // Grasp point seen through the measurements, once per tick for everything below.
    model::forwardKinematics(robot, kin, xm.head(nv));
    model::frameJacobians(robot, kin, grasp, jee, jee_r);
    const Eigen::Vector3d ee_measured = model::framePose(robot, kin, grasp).translation;
    if (rebase_pending) {  // the grasp-point reference starts at the measured grasp point
      task.rebaseEndEffector(ee_measured);
      const Eigen::Vector2d ball_measured(xm[w.dof_x], xm[w.dof_y]);
      if (sc.task == TaskType::kPush || sc.task == TaskType::kDoor) task.rebaseBall(ball_measured);
      if (sc.task == TaskType::kDoor) door.start(ee_measured, ball_measured);
      rebase_pending = false;
    } else if (sc.task == TaskType::kDoor && task_started) {
      door.update(dt, ee_measured);
    }
    task.setNow(tau);
    if (sc.task == TaskType::kDoor && task_started) {
      const DoorTruth truth_door = doorTruth(truth.get(), d.get());
      const double th_d = door.desiredAngle(), th_e = door.estimatedAngle();
      door_ref_deg = th_d * 180.0 / M_PI;
      door_est_deg = th_e * 180.0 / M_PI;
      door_true_deg = truth_door.angle * 180.0 / M_PI;
      door_sq_est += (door_ref_deg - door_est_deg) * (door_ref_deg - door_est_deg);
      door_sq_true += (door_ref_deg - door_true_deg) * (door_ref_deg - door_true_deg);
      ++door_n;
      r.door_final_error_estimated_deg = sc.door_target_deg - door_est_deg;
      r.door_final_error_true_deg = sc.door_target_deg - door_true_deg;
      r.door_max_angle_deg = std::max(r.door_max_angle_deg, door_true_deg);
      if (const int c = frameContacts(truth.get(), d.get()); c > 0 && r.fault.empty()) {
        r.frame_contact = true;
        r.fault = fmt::format("touched the door frame at t = {:.3f} s ({} contact(s), {})", t, c,
                              frameContactPair(truth.get(), d.get()));
      }
    }
    if (sc.task == TaskType::kLift && task_started) {
      const double e = ee_ref.z() - ee.z();
      lift_sq += e * e;
      ++lift_n;
      r.lift_final_error = e;
    }
    if (r.frame_contact) {
      r.sim_time = t;
      break;
    }
    // End-effector force estimate from the measured torques of the previous tick.
    if (step == 0) {
      force_observer.reset(xm.head(nv), xm.tail(nv));
    } else {
      model::actuationForce(robot, kin, xm.head(nv), tau_meas, false);
      force_observer.update(dt, xm.head(nv), xm.tail(nv), kin.actuation_force);
      if (interaction::augmentedJacobianForce(jee, force_observer.externalForce(), n_base,
                                              lambda_est) &&
          tau > sc.duration - 1.0) {
        force_sum += lambda_est;
        ++force_n;
      }
    }
    if (o.controller && task_started) {
      const interaction::InteractionTask it = task.interactionTask(tau);
      interaction::InteractionMeasurement im;
      im.p = ee_measured;
      im.pdot.noalias() = jee * xm.tail(nv);
      im.force_applied = -lambda_est;
      im.force_valid = t >= 5.0 / sc.force_observer_gain;  // the observer has settled
      o.controller->update(dt, it, im, env_params);
    }
    if (observer && !(o.controller && task_started)) {  // frozen once an interaction starts
      if (step == 0) {
        observer->reset(xm.head(nv), xm.tail(nv));
      } else {
        model::actuationForce(robot, kin, xm.head(nv), queue.front(), false);
        observer->update(dt, xm.head(nv), xm.tail(nv), kin.actuation_force);
        offset += (dt * sc.offset_observer_gain) * (observer->externalForce() - offset);
      }
    }
    // MPC update.
    if (step % mpc_every == 0) {
      task.fill(t, settle, span, ref);
      if (o.realtime) {
        rt_mpc->setReference(ref);
        rt_params.head(nv) = offset;
        if (env_dynamics) {
          rt_params[nv] = task_started ? 1.0 : 0.0;
          rt_params[nv + 1] = t;
          model::packEnvironmentParameters(env_params,
                                           rt_params.tail(model::kPackedEnvironmentSize));
        }
        rt_mpc->postObservation(t, xm, rt_params);
        if (step == 0) rt_mpc->waitForUpdates(1);
      } else {
        setOffset(offset);
        if (env_dynamics && task_started) env_dynamics->setParameters(env_params, sc.mpc_period);
        const auto s0 = Clock::now();
        const mpc::MpcUpdate up = sync_mpc->update(t, xm, ref);
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - s0).count();
        solve_ms.push_back(ms);
        ++r.mpc_updates;
        last_status = solver::toString(up.solve.status);
        if (up.restarted) ++r.mpc_restarts;
        timing << t << ',' << ms << ',' << last_status << ',' << up.solve.iterations << ','
               << up.solve.cost << '\n';
        if (up.published) {
          pending = sync_mpc->policy();
          pending_from = t + sc.mpc_latency;
        } else {
          ++r.mpc_failures;
        }
      }
    }
    if (!o.realtime && pending_from >= 0 && t + 1e-12 >= pending_from) {
      std::swap(active, pending);
      pending_from = -1.0;
    }
    const mpc::Policy& policy = o.realtime ? rt_mpc->latestPolicy() : active;
    // Control at the simulation rate.
    if (policy.evaluate(t, xm, u)) {
      for (int k = 0; k < nu; ++k)
        u[k] = std::clamp(u[k], -robot.input(k).limit, robot.input(k).limit);
    } else if (!policy.empty()) {
      r.fault = fmt::format("non-finite control at t = {:.3f} s", t);
      r.sim_time = t;
      break;
    } else {
      u.setZero();
    }
    std::rotate(queue.begin(), queue.begin() + 1, queue.end());
    queue.back() = u;
    const Eigen::VectorXd& applied = queue.front();
    for (int k = 0; k < nu; ++k)
      d->ctrl[k] = applied[k];
    if (wrist_servo >= 0) d->ctrl[wrist_servo] = 0.0;
    sensors.measureTorques(applied, tau_meas);
    if (gripper_body >= 0 && grasp_site >= 0) {  // disturbance at the grasp point
      const Eigen::Vector3d f =
          tau >= sc.disturbance_start ? sc.disturbance_force : Eigen::Vector3d::Zero();
      const Eigen::Map<const Eigen::Vector3d> at(d->site_xpos + 3 * grasp_site);
      const Eigen::Map<const Eigen::Vector3d> com(d->xipos + 3 * gripper_body);
      Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * gripper_body) = f;
      Eigen::Map<Eigen::Vector3d>(d->xfrc_applied + 6 * gripper_body + 3) = (at - com).cross(f);
      r.ee_force_applied = f;
    }
    if (step % log_every == 0) {
      task.state(tau, xr);
      log << t;
      for (int i = 0; i < nx; ++i)
        log << ',' << x[i];
      for (int i = 0; i < nx; ++i)
        log << ',' << xr[i];
      for (int k = 0; k < nu; ++k)
        log << ',' << applied[k];
      for (int k = 0; k < nu; ++k)
        log << ',' << tau_meas[k];
      log << ',' << ee.x() << ',' << ee.y() << ',' << ee.z() << ',' << ee_ref.x() << ','
          << ee_ref.y() << ',' << ee_ref.z() << ',' << tilt << ','
          << (o.realtime ? "async" : last_status);
      const interaction::InteractionTerms terms =
          o.controller ? o.controller->terms() : interaction::InteractionTerms{};
      const Eigen::Vector3d grasp_force = graspForce(truth.get(), d.get(), grasp_eq);
      log << ',' << env_params.virtual_force.x() << ',' << env_params.virtual_force.y() << ','
          << env_params.virtual_force.z() << ',' << env_params.mass << ',' << env_params.damping
          << ',' << env_params.stiffness << ',' << env_params.static_force << ',' << terms.feedback
          << ',' << terms.adaptive << ',' << -lambda_est.x() << ',' << -lambda_est.y() << ','
          << -lambda_est.z() << ',' << grasp_force.x() << ',' << grasp_force.y() << ','
          << grasp_force.z() << ',' << door_ref_deg << ',' << door_est_deg << ',' << door_true_deg
          << '\n';
      if (task_started && grasp_eq >= 0) {
        const double fn = grasp_force.norm();
        r.grasp_force_max = std::max(r.grasp_force_max, fn);
        grasp_force_sum += fn;
        ++grasp_force_n;
      }
    }
    mj_step(truth.get(), d.get());
    if (const std::string warn = activeWarning(d.get()); !warn.empty()) {
      r.sim_warnings.push_back(warn);
      r.fault = "MuJoCo warning " + warn;
      r.sim_time = t;
      break;
    }
    if (o.realtime)
      std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(t + dt)));
  }
  r.wall_time = std::chrono::duration<double>(Clock::now() - wall_start).count();
  r.real_time_factor = r.wall_time > 0 ? r.sim_time / r.wall_time : 0.0;
  if (o.realtime) {
    r.mpc_updates = rt_mpc->updates();
    r.mpc_failures = rt_mpc->failures();
    r.overruns = rt_mpc->overruns();
    r.solve_ms_p50 = rt_mpc->solveTimePercentile(0.5);
    r.solve_ms_p99 = rt_mpc->solveTimePercentile(0.99);
    r.solve_ms_max = rt_mpc->maxSolveTime();
  } else {
    for (double ms : solve_ms)
      if (ms > 1e3 * sc.mpc_period) ++r.overruns;
  }
  if (!o.realtime) {
    r.solve_ms_p50 = percentile(solve_ms, 0.5);
    r.solve_ms_p99 = percentile(solve_ms, 0.99);
    r.solve_ms_max = solve_ms.empty() ? 0.0 : *std::max_element(solve_ms.begin(), solve_ms.end());
  }
  r.ee_rmse = ee_n ? std::sqrt(ee_sq / ee_n) : 0.0;
  r.door_rmse_estimated_deg = door_n ? std::sqrt(door_sq_est / door_n) : 0.0;
  r.door_rmse_true_deg = door_n ? std::sqrt(door_sq_true / door_n) : 0.0;
  r.lift_rmse = lift_n ? std::sqrt(lift_sq / lift_n) : 0.0;
  r.grasp_force_mean = grasp_force_n ? grasp_force_sum / grasp_force_n : 0.0;
  if (force_n > 0) r.ee_force_estimate = force_sum / force_n;
  r.environment = env_params;
  log.flush();
  timing.flush();
  return r;
}

std::string summaryJson(const RunOptions& o, const RunSummary& r) {
  std::string warnings = "[";
  for (size_t i = 0; i < r.sim_warnings.size(); ++i)
    warnings += (i ? ", \"" : "\"") + r.sim_warnings[i] + "\"";
  warnings += "]";
  std::string json = fmt::format(
      "{{\n  \"scenario\": \"{}\",\n  \"task\": \"{}\",\n  \"profile\": \"{}\",\n  \"mode\": "
      "\"{}\",\n"
      "  \"seed\": {},\n  \"success\": {},\n  \"fell\": {},\n  \"fault\": \"{}\",\n"
      "  \"max_tilt_deg\": {:.4f},\n  \"sim_warnings\": {},\n"
      "  \"mpc_solve_ms\": {{\"p50\": {:.4f}, \"p99\": {:.4f}, \"max\": {:.4f}}},\n"
      "  \"mpc_updates\": {},\n  \"mpc_failures\": {},\n  \"mpc_restarts\": {},\n  \"overruns\": "
      "{},\n"
      "  \"sim_time_s\": {:.4f},\n  \"wall_time_s\": {:.4f},\n  \"real_time_factor\": {:.3f},\n"
      "  \"settle_time_s\": {:.3f},\n  \"settle_max_tilt_deg\": {:.4f},\n"
      "  \"settle_drift_m\": {:.5f},\n  \"drift_m\": {:.5f},\n  \"final_error_m\": {:.5f},\n  "
      "\"overshoot_m\": {:.5f},\n"
      "  \"ee_rmse_m\": {:.5f},\n  \"ee_max_error_m\": {:.5f},\n"
      "  \"ee_force_estimate_n\": [{:.4f}, {:.4f}, {:.4f}],\n"
      "  \"ee_force_applied_n\": [{:.4f}, {:.4f}, {:.4f}],\n"
      "  \"controller\": \"{}\",\n  \"environment\": {{\"mass\": {:.4f}, \"damping\": {:.4f}, "
      "\"stiffness\": {:.4f}, \"static_force\": {:.4f}, \"virtual_force\": [{:.4f}, {:.4f}, "
      "{:.4f}]}}\n}}\n",
      o.scenario.name, toString(o.scenario.task), o.profile.name, o.realtime ? "realtime" : "sync",
      o.seed, r.succeeded(), r.fell, r.fault, r.max_tilt_deg, warnings, r.solve_ms_p50,
      r.solve_ms_p99, r.solve_ms_max, r.mpc_updates, r.mpc_failures, r.mpc_restarts, r.overruns,
      r.sim_time, r.wall_time, r.real_time_factor, o.scenario.settle_time, r.settle_max_tilt_deg,
      r.settle_drift, r.drift, r.final_error, r.overshoot, r.ee_rmse, r.ee_max_error,
      r.ee_force_estimate.x(), r.ee_force_estimate.y(), r.ee_force_estimate.z(),
      r.ee_force_applied.x(), r.ee_force_applied.y(), r.ee_force_applied.z(),
      o.controller ? o.controller->name() : "none", r.environment.mass, r.environment.damping,
      r.environment.stiffness, r.environment.static_force, r.environment.virtual_force.x(),
      r.environment.virtual_force.y(), r.environment.virtual_force.z());
  // task-specific metrics, before the closing brace
  std::string extra = fmt::format(",\n  \"grasp_force_n\": {{\"mean\": {:.4f}, \"max\": {:.4f}}}",
                                  r.grasp_force_mean, r.grasp_force_max);
  if (o.scenario.task == TaskType::kDoor)
    extra += fmt::format(
        ",\n  \"door\": {{\"rmse_estimated_deg\": {:.4f}, \"rmse_true_deg\": {:.4f}, "
        "\"final_error_estimated_deg\": {:.4f}, \"final_error_true_deg\": {:.4f}, "
        "\"max_angle_deg\": {:.4f}, \"frame_contact\": {}}}",
        r.door_rmse_estimated_deg, r.door_rmse_true_deg, r.door_final_error_estimated_deg,
        r.door_final_error_true_deg, r.door_max_angle_deg, r.frame_contact);
  if (o.scenario.task == TaskType::kLift)
    extra += fmt::format(",\n  \"lift\": {{\"height_rmse_m\": {:.5f}, \"final_error_m\": {:.5f}}}",
                         r.lift_rmse, r.lift_final_error);
  json.insert(json.size() - 3, extra);  // before "\n}\n"
  return json;
}

}  // namespace aimpc::sim

#include "aimpc/sim/episode.h"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <thread>

#include "aimpc/sim/episode_metrics.h"
#include "aimpc/sim/mujoco_handle.h"
#include "aimpc/sim/recorder.h"
#include "aimpc/sim/robot_model_builder.h"
#include "aimpc/sim/statistics.h"
#include "aimpc/sim/world.h"

namespace aimpc::sim {

control::ControllerConfig controllerConfig(
    const Scenario& scenario, const RobotSpec& robot, const mpc::MpcSettings& mpc,
    std::shared_ptr<interaction::InteractionController> interaction, bool realtime) {
  control::ControllerConfig c;
  const std::string planning =
      robot.planning_model.empty() ? planningModelPath() : robot.planning_model;
  const MjModelPtr mj = loadModel(planning);
  RobotModelOptions options;
  options.frames = {robot.grasp_frame};
  c.robot = std::make_shared<const model::RobotModel>(buildRobotModel(mj.get(), options));
  c.grasp_frame = robot.grasp_frame;
  c.task = scenario;  // the robot-side part of the scenario
  c.task.initial_pose = robot.initial_pose;
  for (const auto& [name, value] : scenario.initial_pose)
    c.task.initial_pose[name] = value;
  c.mpc = mpc;
  c.safety = scenario.safety;
  c.interaction = std::move(interaction);
  c.realtime = realtime;
  return c;
}

ApplicableMetrics applicableMetrics(const RunOptions& o, const RunSummary& r) {
  const TaskType t = o.scenario.task;
  ApplicableMetrics a;
  a.tilt = r.mobile_base;
  a.drift =
      r.mobile_base && (t == TaskType::kBalance || t == TaskType::kReach || t == TaskType::kLift);
  a.drive = t == TaskType::kDrive;
  a.ee_tracking =
      t == TaskType::kReach || t == TaskType::kPush || t == TaskType::kDoor || t == TaskType::kLift;
  a.grasp_force = t == TaskType::kPush || t == TaskType::kDoor;
  a.door = t == TaskType::kDoor;
  a.lift = t == TaskType::kLift;
  a.environment = o.controller != nullptr;
  a.disturbance = !o.scenario.disturbance_force.isZero(0.0);
  a.mpc_not_started = o.realtime;
  return a;
}

RunSummary runEpisode(const RunOptions& o, std::ostream& log, std::ostream& timing) {
  using Clock = std::chrono::steady_clock;
  const Scenario& sc = o.scenario;
  control::ControllerConfig config = controllerConfig(sc, o.robot, o.mpc, o.controller, o.realtime);
  const model::RobotModel& robot = *config.robot;
  RobotSpec spec = o.robot;
  if (!o.truth_model.empty()) spec.truth_model = o.truth_model;
  Scenario world_scenario = sc;
  if (!o.truth_model.empty()) world_scenario.scene.clear();
  World world(world_scenario, o.profile, spec, robot, control::initialState(robot, config.task),
              o.seed);
  config.control_period = world.timestep();
  FaultInjector faults(sc.faults, robot, o.seed);
  const double settle = sc.settle_time;
  if (!faults.empty())  // kNone outside an MPC fault's window
    config.mpc_fault = [&faults, settle](double t) { return faults.mpcFault(t - settle); };
  control::WholeBodyController controller(config);
  control::SensorReadings faulty_readings;
  control::Command faulty_command;
  RunSummary r;
  r.mobile_base = robot.hasOmniwheels();
  EpisodeMetrics metrics(sc, robot, config.grasp_frame, r);
  Recorder recorder(robot, sc.settle_time, log, timing);
  recorder.writeHeaders();

  const double dt = world.timestep();
  const int log_every = std::max(1, static_cast<int>(std::lround(sc.log_period / dt)));
  const long steps = std::lround((sc.settle_time + sc.duration) / dt);
  std::vector<double> solve_ms;
  solve_ms.reserve(steps * dt / sc.mpc_period + 2);
  control::MpcUpdateInfo realtime_update;  // real time: the MPC thread's records, for timing.csv
  long realtime_restarts = 0, realtime_retries = 0;
  auto recordRealtime = [&](const control::MpcUpdateInfo& u) {
    recorder.timingRow(u);
    realtime_restarts += u.restarted;
    realtime_retries += u.exact_model_retry;
  };
  const auto wall_start = Clock::now();
  for (long step = 0; step <= steps; ++step) {
    const double t = step * dt, tau = t - sc.settle_time;
    const Eigen::VectorXd& x = world.truthState();
    const double tilt = metrics.observeTruth(tau, x, world);
    r.sim_time = t;
    if (tilt > sc.fall_tilt_deg) {
      r.fell = true;
      r.max_tilt_deg = std::max(r.max_tilt_deg, tilt);  // also for a fall while settling
      r.fault = fmt::format("fell over at t = {:.3f} s (tilt {:.1f} deg)", t, tilt);
    }
    if (step == steps || r.fell) break;
    if (o.stop_requested && o.stop_requested->load(std::memory_order_relaxed)) {
      r.interrupted = true;
      r.fault = fmt::format("interrupted at t = {:.3f} s", t);
      break;
    }

    const control::SensorReadings* readings = &world.sense();
    if (!faults.empty()) {
      faulty_readings = *readings;
      faults.corruptReadings(tau, faulty_readings);
      readings = &faulty_readings;
    }
    const control::Command& command = controller.update(t, *readings);
    if (command.status == control::CommandStatus::kNonFinite) {
      r.fault = fmt::format("non-finite control at t = {:.3f} s", t);
      break;
    }
    if (command.status == control::CommandStatus::kStopped) {
      r.fault = fmt::format("the safety supervisor stopped the robot at t = {:.3f} s", t);
      break;
    }
    if (controller.diagnostics().mpc_updated && !o.realtime) {
      recorder.timingRow(controller.lastMpcUpdate());
      solve_ms.push_back(controller.lastMpcUpdate().solve_ms);
    }
    while (o.realtime && controller.popRealtimeMpcUpdate(realtime_update))
      recordRealtime(realtime_update);
    if (faults.empty()) {
      world.act(command, tau);
    } else {
      faulty_command = command;
      faults.corruptTorques(tau, faulty_command.torque);
      world.setPushes(faults.basePush(tau), faults.gripperPush(tau));
      world.act(faulty_command, tau);
    }
    if (!world.graspMiss().empty()) {
      r.fault = fmt::format("grasp missed at t = {:.3f} s: {}", t, world.graspMiss());
      break;
    }
    metrics.observeTick(tau, controller.diagnostics(), x, world);
    if (const std::string c = world.hasDoor() ? world.frameContact() : ""; !c.empty()) {
      r.frame_contact = true;
      r.fault = fmt::format("touched the door frame at t = {:.3f} s ({})", t, c);
      break;
    }
    r.ee_force_applied = world.disturbance();
    if (step % log_every == 0) {
      const Eigen::Vector3d grasp_force = world.graspForce();
      if (world.grasped()) metrics.observeGraspForce(tau, grasp_force);
      recorder.logRow(t, x, metrics.eeTrue(), tilt, metrics.doorTrueDeg(), grasp_force, world,
                      controller);
    }
    if (!o.observers.empty()) {
      const EpisodeTick now{t, tau, tilt, metrics.eeTrue(), metrics.doorTrueDeg()};
      for (EpisodeObserver* observer : o.observers)
        observer->tick(now, world, controller);
    }
    if (const std::string fault = world.step(); !fault.empty()) {
      r.sim_warnings.push_back(fault.substr(std::string("MuJoCo warning ").size()));
      r.fault = fault;
      break;
    }
    if (o.realtime)
      std::this_thread::sleep_until(wall_start + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(t + dt)));
  }
  const control::SafetySupervisor& safety = controller.safety();
  for (std::size_t i = 0; i < safety.eventCount(); ++i) {
    const control::SafetyEvent& e = safety.events()[i];
    r.safety_events.push_back(
        {e.time, control::toString(e.trigger), control::toString(e.action), e.value, e.limit});
  }
  r.safety_events_seen = static_cast<long>(safety.eventsSeen());
  r.safety_aborted = safety.aborted();
  if (r.safety_aborted) {
    const control::SafetyEvent& e = safety.reason();
    r.safety_reason = fmt::format("{} ({:.4g} over the limit {:.4g}) at t = {:.3f} s: {}",
                                  control::toString(e.trigger), e.value, e.limit, e.time,
                                  control::toString(e.action));
  }
  while (o.realtime && controller.popRealtimeMpcUpdate(realtime_update))  // those of the end
    recordRealtime(realtime_update);
  r.wall_time = std::chrono::duration<double>(Clock::now() - wall_start).count();
  r.real_time_factor = r.wall_time > 0 ? r.sim_time / r.wall_time : 0.0;
  const control::MpcStatistics st = controller.mpcStatistics();
  r.mpc_updates = st.updates;
  r.mpc_failures = st.failures;
  // real time: counted over the updates recorded in timing.csv
  r.mpc_restarts = o.realtime ? realtime_restarts : st.restarts;
  r.mpc_exact_model_retries = o.realtime ? realtime_retries : st.exact_model_retries;
  r.mpc_not_started = st.not_started;
  r.mpc_records_dropped = st.records_dropped;
  r.overruns = st.overruns;
  if (o.realtime) {
    r.solve_ms_p50 = st.solve_ms_p50;
    r.solve_ms_p99 = st.solve_ms_p99;
    r.solve_ms_max = st.solve_ms_max;
  } else {
    r.solve_ms_p50 = percentile(solve_ms, 0.5);
    r.solve_ms_p99 = percentile(solve_ms, 0.99);
    r.solve_ms_max = solve_ms.empty() ? 0.0 : *std::max_element(solve_ms.begin(), solve_ms.end());
  }
  r.final_mode = control::toString(controller.mode());
  metrics.finish(world.truthState());
  r.environment = controller.diagnostics().environment;
  recorder.flush();
  return r;
}

}  // namespace aimpc::sim

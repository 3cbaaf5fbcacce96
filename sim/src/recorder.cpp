#include "aimpc/sim/recorder.h"

#include <nlohmann/json.hpp>

namespace aimpc::sim {

// The logged codes are the enum's values (docs/log-format.md): they must not move.
static_assert(static_cast<int>(solver::SolverStatus::kConverged) == 0 &&
              static_cast<int>(solver::SolverStatus::kIterationLimit) == 1 &&
              static_cast<int>(solver::SolverStatus::kNoDescent) == 2 &&
              static_cast<int>(solver::SolverStatus::kNonFinite) == 3 &&
              static_cast<int>(solver::SolverStatus::kRegularizationLimit) == 4);

int mpcStatusCode(solver::SolverStatus status) {
  return static_cast<int>(status);
}

std::string positionUnit(const model::DofDescription& dof) {
  return dof.type == model::JointType::kPrismatic ? "m" : "rad";
}

std::string rateUnit(const model::DofDescription& dof) {
  return positionUnit(dof) + "_s";
}

std::string inputUnit(const model::RobotModel& planning, int k) {
  const model::InputDescription& in = planning.input(k);
  const bool slide = in.kind == model::InputKind::kJoint &&
                     planning.dof(in.index).type == model::JointType::kPrismatic;
  return slide ? "n" : "nm";
}

Recorder::Recorder(const model::RobotModel& planning, double settle_time, std::ostream& log,
                   std::ostream& timing)
    : planning_(planning), settle_time_(settle_time), log_(log), timing_(timing) {}

void Recorder::writeHeaders() {
  const int nv = planning_.nv(), nu = planning_.nu();
  // prefix<dof>_<unit> for every dof, positions or rates
  const auto dofs = [&](const char* prefix, bool rate) {
    for (int i = 0; i < nv; ++i)
      log_ << ',' << prefix << planning_.dof(i).name << '_'
           << (rate ? rateUnit(planning_.dof(i)) : positionUnit(planning_.dof(i)));
  };
  const auto inputs = [&](const char* prefix) {
    for (int k = 0; k < nu; ++k)
      log_ << ',' << prefix << planning_.input(k).name << '_' << inputUnit(planning_, k);
  };
  log_ << "time_s,task_time_s";
  dofs("q_", false);
  dofs("v_", true);
  dofs("ref_q_", false);
  dofs("ref_v_", true);
  inputs("u_");
  inputs("tau_meas_");
  log_ << ",ee_x_m,ee_y_m,ee_z_m,ee_ref_x_m,ee_ref_y_m,ee_ref_z_m,tilt_deg,mpc_status"
       << ",f_ee_x_n,f_ee_y_n,f_ee_z_n,env_mass_kg,env_damping_ns_per_m,env_stiffness_n_per_m"
       << ",env_static_force_n,term_feedback_n,term_adaptive_n"
       << ",force_est_x_n,force_est_y_n,force_est_z_n"
       << ",grasp_force_x_n,grasp_force_y_n,grasp_force_z_n"
       << ",door_ref_deg,door_est_deg,door_true_deg,door_remaining_s";
  dofs("est_q_", false);
  dofs("est_v_", true);
  log_ << ",policy_age_s,safety,mode\n";
  timing_ << "time_s,solve_ms,status,iterations,cost\n";
  log_.precision(9);
  timing_.precision(9);
}

void Recorder::logRow(double t, const Eigen::VectorXd& x, const Eigen::Vector3d& ee, double tilt,
                      double door_true_deg, const Eigen::Vector3d& grasp_force, const World& world,
                      const control::WholeBodyController& controller) {
  const control::ControllerDiagnostics& d = controller.diagnostics();
  const Eigen::VectorXd& applied = world.appliedTorque();
  const Eigen::VectorXd& measured = world.measuredTorque();
  log_ << t << ',' << t - settle_time_;
  for (int i = 0; i < x.size(); ++i)
    log_ << ',' << x[i];
  for (int i = 0; i < d.reference.size(); ++i)
    log_ << ',' << d.reference[i];
  for (int k = 0; k < applied.size(); ++k)
    log_ << ',' << applied[k];
  for (int k = 0; k < measured.size(); ++k)
    log_ << ',' << measured[k];
  const Eigen::Vector3d& r = d.ee_reference;
  const model::EnvironmentParameters& e = d.environment;
  log_ << ',' << ee.x() << ',' << ee.y() << ',' << ee.z() << ',' << r.x() << ',' << r.y() << ','
       << r.z() << ',' << tilt << ',' << last_status_;
  log_ << ',' << e.virtual_force.x() << ',' << e.virtual_force.y() << ',' << e.virtual_force.z()
       << ',' << e.mass << ',' << e.damping << ',' << e.stiffness << ',' << e.static_force << ','
       << d.terms.feedback << ',' << d.terms.adaptive << ',' << d.force_applied.x() << ','
       << d.force_applied.y() << ',' << d.force_applied.z() << ',' << grasp_force.x() << ','
       << grasp_force.y() << ',' << grasp_force.z() << ',' << d.door_desired * 180.0 / M_PI << ','
       << d.door_estimated * 180.0 / M_PI << ',' << door_true_deg << ',' << d.door_remaining;
  for (int i = 0; i < d.x.size(); ++i)
    log_ << ',' << d.x[i];
  log_ << ',' << d.policy_age << ',' << control::toString(controller.safety().action()) << ','
       << control::toString(controller.mode()) << '\n';
}

void Recorder::timingRow(const control::MpcUpdateInfo& u) {
  last_status_ = mpcStatusCode(u.status);
  timing_ << u.time << ',' << u.solve_ms << ',' << last_status_ << ',' << u.iterations << ','
          << u.cost << '\n';
}

void Recorder::flush() {
  log_.flush();
  timing_.flush();
}

std::string summaryJson(const RunOptions& o, const RunSummary& r) {
  using Json = nlohmann::ordered_json;  // the keys in the order below
  const auto vec3 = [](const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); };
  const ApplicableMetrics a = applicableMetrics(o, r);
  Json j;
  j["scenario"] = o.scenario.name;
  j["robot"] = o.robot.name;
  j["task"] = control::toString(o.scenario.task);
  j["profile"] = o.profile.name;
  j["mode"] = o.realtime ? "realtime" : "sync";
  j["seed"] = o.seed;
  j["success"] = r.succeeded();
  j["fell"] = r.fell;
  j["interrupted"] = r.interrupted;
  j["fault"] = r.fault;
  j["final_mode"] = r.final_mode;
  if (a.tilt) j["max_tilt_deg"] = r.max_tilt_deg;
  j["sim_warnings"] = r.sim_warnings;
  j["mpc_solve_ms"] = {{"p50", r.solve_ms_p50}, {"p99", r.solve_ms_p99}, {"max", r.solve_ms_max}};
  j["mpc_updates"] = r.mpc_updates;
  j["mpc_failures"] = r.mpc_failures;
  j["mpc_restarts"] = r.mpc_restarts;
  j["mpc_exact_model_retries"] = r.mpc_exact_model_retries;
  j["overruns"] = r.overruns;
  if (a.mpc_not_started) {
    j["mpc_updates_not_started"] = r.mpc_not_started;
    j["mpc_timing_rows_dropped"] = r.mpc_records_dropped;
  }
  j["sim_time_s"] = r.sim_time;
  j["wall_time_s"] = r.wall_time;
  j["real_time_factor"] = r.real_time_factor;
  j["settle_time_s"] = o.scenario.settle_time;
  if (a.tilt) {
    j["settle_max_tilt_deg"] = r.settle_max_tilt_deg;
    j["settle_drift_m"] = r.settle_drift;
  }
  if (a.drift) j["drift_m"] = r.drift;
  if (a.drive) {
    j["final_error_m"] = r.final_error;
    j["overshoot_m"] = r.overshoot;
  }
  if (a.ee_tracking) {
    j["ee_rmse_m"] = r.ee_rmse;
    j["ee_max_error_m"] = r.ee_max_error;
  }
  if (a.tilt) {
    j["estimate_ball_error_m"] = r.estimate_ball_error;
    j["estimate_ball_rate_error_m_s"] = r.estimate_ball_rate_error;
  }
  j["ee_force_estimate_n"] = vec3(r.ee_force_estimate);
  if (a.disturbance) j["ee_force_applied_n"] = vec3(r.ee_force_applied);
  j["controller"] = o.controller ? o.controller->name() : "none";
  const model::EnvironmentParameters& e = r.environment;
  if (a.environment)
    j["environment"] = {{"mass", e.mass},
                        {"damping", e.damping},
                        {"stiffness", e.stiffness},
                        {"static_force", e.static_force},
                        {"virtual_force", vec3(e.virtual_force)}};
  Json events = Json::array();
  for (const RunSummary::SafetyEvent& ev : r.safety_events)
    events.push_back({{"time_s", ev.time},
                      {"trigger", ev.trigger},
                      {"action", ev.action},
                      {"value", ev.value},
                      {"limit", ev.limit}});
  j["safety"] = {{"aborted", r.safety_aborted},
                 {"reason", r.safety_reason},
                 {"events", events},
                 {"events_seen", r.safety_events_seen}};
  // task-specific metrics
  if (a.grasp_force)
    j["grasp_force_n"] = {{"mean", r.grasp_force_mean}, {"max", r.grasp_force_max}};
  if (a.door)
    j["door"] = {{"rmse_estimated_deg", r.door_rmse_estimated_deg},
                 {"rmse_true_deg", r.door_rmse_true_deg},
                 {"final_error_estimated_deg", r.door_final_error_estimated_deg},
                 {"final_error_true_deg", r.door_final_error_true_deg},
                 {"max_angle_deg", r.door_max_angle_deg},
                 {"frame_contact", r.frame_contact},
                 {"yaw_estimated_deg", r.door_yaw_estimated_deg},
                 {"yaw_true_deg", o.scenario.door_overrides.yaw * 180.0 / M_PI}};
  if (a.lift) j["lift"] = {{"height_rmse_m", r.lift_rmse}, {"final_error_m", r.lift_final_error}};
  // non-finite numbers become null; text that is not UTF-8 is replaced, never thrown on
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace aimpc::sim

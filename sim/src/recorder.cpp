#include "aimpc/sim/recorder.h"

#include <nlohmann/json.hpp>

namespace aimpc::sim {

Recorder::Recorder(const model::RobotModel& planning, bool realtime, std::ostream& log,
                   std::ostream& timing)
    : planning_(planning), realtime_(realtime), log_(log), timing_(timing) {}

void Recorder::writeHeaders() {
  const int nv = planning_.nv(), nu = planning_.nu();
  log_ << "time";
  for (int i = 0; i < nv; ++i)
    log_ << ",q_" << planning_.dof(i).name;
  for (int i = 0; i < nv; ++i)
    log_ << ",v_" << planning_.dof(i).name;
  for (int i = 0; i < nv; ++i)
    log_ << ",ref_q_" << planning_.dof(i).name;
  for (int i = 0; i < nv; ++i)
    log_ << ",ref_v_" << planning_.dof(i).name;
  for (int k = 0; k < nu; ++k)
    log_ << ",u_" << planning_.input(k).name;
  for (int k = 0; k < nu; ++k)
    log_ << ",tau_meas_" << planning_.input(k).name;
  log_ << ",ee_x,ee_y,ee_z,ee_ref_x,ee_ref_y,ee_ref_z,tilt_deg,mpc_status"
       << ",f_ee_x,f_ee_y,f_ee_z,env_mass,env_damping,env_stiffness,env_static_force"
       << ",term_feedback,term_adaptive,force_est_x,force_est_y,force_est_z"
       << ",grasp_force_x,grasp_force_y,grasp_force_z,door_ref_deg,door_est_deg,door_true_deg,door_"
          "remaining_s";
  for (int i = 0; i < nv; ++i)
    log_ << ",est_q_" << planning_.dof(i).name;
  for (int i = 0; i < nv; ++i)
    log_ << ",est_v_" << planning_.dof(i).name;
  log_ << ",policy_age_s,safety,mode\n";
  timing_ << "time,solve_ms,status,iterations,cost\n";
  log_.precision(9);
  timing_.precision(9);
}

void Recorder::logRow(double t, const Eigen::VectorXd& x, const Eigen::Vector3d& ee, double tilt,
                      double door_true_deg, const Eigen::Vector3d& grasp_force, const World& world,
                      const control::WholeBodyController& controller) {
  const control::ControllerDiagnostics& d = controller.diagnostics();
  const Eigen::VectorXd& applied = world.appliedTorque();
  const Eigen::VectorXd& measured = world.measuredTorque();
  log_ << t;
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
       << r.z() << ',' << tilt << ',' << (realtime_ ? "async" : last_status_);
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
  last_status_ = solver::toString(u.status);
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
  j["max_tilt_deg"] = r.max_tilt_deg;
  j["sim_warnings"] = r.sim_warnings;
  j["mpc_solve_ms"] = {{"p50", r.solve_ms_p50}, {"p99", r.solve_ms_p99}, {"max", r.solve_ms_max}};
  j["mpc_updates"] = r.mpc_updates;
  j["mpc_failures"] = r.mpc_failures;
  j["mpc_restarts"] = r.mpc_restarts;
  j["overruns"] = r.overruns;
  j["mpc_updates_not_started"] = r.mpc_not_started;
  j["sim_time_s"] = r.sim_time;
  j["wall_time_s"] = r.wall_time;
  j["real_time_factor"] = r.real_time_factor;
  j["settle_time_s"] = o.scenario.settle_time;
  j["settle_max_tilt_deg"] = r.settle_max_tilt_deg;
  j["settle_drift_m"] = r.settle_drift;
  j["drift_m"] = r.drift;
  j["final_error_m"] = r.final_error;
  j["overshoot_m"] = r.overshoot;
  j["ee_rmse_m"] = r.ee_rmse;
  j["ee_max_error_m"] = r.ee_max_error;
  j["estimate_ball_error_m"] = r.estimate_ball_error;
  j["estimate_ball_rate_error_m_s"] = r.estimate_ball_rate_error;
  j["ee_force_estimate_n"] = vec3(r.ee_force_estimate);
  j["ee_force_applied_n"] = vec3(r.ee_force_applied);
  j["controller"] = o.controller ? o.controller->name() : "none";
  const model::EnvironmentParameters& e = r.environment;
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
  j["grasp_force_n"] = {{"mean", r.grasp_force_mean}, {"max", r.grasp_force_max}};
  if (o.scenario.task == TaskType::kDoor)
    j["door"] = {{"rmse_estimated_deg", r.door_rmse_estimated_deg},
                 {"rmse_true_deg", r.door_rmse_true_deg},
                 {"final_error_estimated_deg", r.door_final_error_estimated_deg},
                 {"final_error_true_deg", r.door_final_error_true_deg},
                 {"max_angle_deg", r.door_max_angle_deg},
                 {"frame_contact", r.frame_contact},
                 {"yaw_estimated_deg", r.door_yaw_estimated_deg},
                 {"yaw_true_deg", o.scenario.door_overrides.yaw * 180.0 / M_PI}};
  if (o.scenario.task == TaskType::kLift)
    j["lift"] = {{"height_rmse_m", r.lift_rmse}, {"final_error_m", r.lift_final_error}};
  // non-finite numbers become null; text that is not UTF-8 is replaced, never thrown on
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace aimpc::sim

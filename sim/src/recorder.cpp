#include "aimpc/sim/recorder.h"

#include <fmt/format.h>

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
  std::string warnings = "[";
  for (size_t i = 0; i < r.sim_warnings.size(); ++i)
    warnings += (i ? ", \"" : "\"") + r.sim_warnings[i] + "\"";
  warnings += "]";
  std::string json = fmt::format(
      "{{\n  \"scenario\": \"{}\",\n  \"robot\": \"{}\",\n  \"task\": \"{}\",\n  \"profile\": "
      "\"{}\",\n  \"mode\": \"{}\",\n"
      "  \"seed\": {},\n  \"success\": {},\n  \"fell\": {},\n  \"fault\": \"{}\",\n"
      "  \"final_mode\": \"{}\",\n"
      "  \"max_tilt_deg\": {:.4f},\n  \"sim_warnings\": {},\n"
      "  \"mpc_solve_ms\": {{\"p50\": {:.4f}, \"p99\": {:.4f}, \"max\": {:.4f}}},\n"
      "  \"mpc_updates\": {},\n  \"mpc_failures\": {},\n  \"mpc_restarts\": {},\n  \"overruns\": "
      "{},\n"
      "  \"sim_time_s\": {:.4f},\n  \"wall_time_s\": {:.4f},\n  \"real_time_factor\": {:.3f},\n"
      "  \"settle_time_s\": {:.3f},\n  \"settle_max_tilt_deg\": {:.4f},\n"
      "  \"settle_drift_m\": {:.5f},\n  \"drift_m\": {:.5f},\n  \"final_error_m\": {:.5f},\n  "
      "\"overshoot_m\": {:.5f},\n"
      "  \"ee_rmse_m\": {:.5f},\n  \"ee_max_error_m\": {:.5f},\n"
      "  \"estimate_ball_error_m\": {:.6f},\n  \"estimate_ball_rate_error_m_s\": {:.6f},\n"
      "  \"ee_force_estimate_n\": [{:.4f}, {:.4f}, {:.4f}],\n"
      "  \"ee_force_applied_n\": [{:.4f}, {:.4f}, {:.4f}],\n"
      "  \"controller\": \"{}\",\n  \"environment\": {{\"mass\": {:.4f}, \"damping\": {:.4f}, "
      "\"stiffness\": {:.4f}, \"static_force\": {:.4f}, \"virtual_force\": [{:.4f}, {:.4f}, "
      "{:.4f}]}}\n}}\n",
      o.scenario.name, o.robot.name, control::toString(o.scenario.task), o.profile.name,
      o.realtime ? "realtime" : "sync", o.seed, r.succeeded(), r.fell, r.fault, r.final_mode,
      r.max_tilt_deg, warnings, r.solve_ms_p50, r.solve_ms_p99, r.solve_ms_max, r.mpc_updates,
      r.mpc_failures, r.mpc_restarts, r.overruns, r.sim_time, r.wall_time, r.real_time_factor,
      o.scenario.settle_time, r.settle_max_tilt_deg, r.settle_drift, r.drift, r.final_error,
      r.overshoot, r.ee_rmse, r.ee_max_error, r.estimate_ball_error, r.estimate_ball_rate_error,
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
        "\"max_angle_deg\": {:.4f}, \"frame_contact\": {}, \"yaw_estimated_deg\": {:.4f}, "
        "\"yaw_true_deg\": {:.4f}}}",
        r.door_rmse_estimated_deg, r.door_rmse_true_deg, r.door_final_error_estimated_deg,
        r.door_final_error_true_deg, r.door_max_angle_deg, r.frame_contact,
        r.door_yaw_estimated_deg, o.scenario.door_overrides.yaw * 180.0 / M_PI);
  if (o.scenario.task == TaskType::kLift)
    extra += fmt::format(",\n  \"lift\": {{\"height_rmse_m\": {:.5f}, \"final_error_m\": {:.5f}}}",
                         r.lift_rmse, r.lift_final_error);
  json.insert(json.size() - 3, extra);  // before "\n}\n"
  return json;
}

}  // namespace aimpc::sim

#include "aimpc/config/controller_settings.h"

#include <optional>
#include <stdexcept>

#include "aimpc/config/mpc_settings.h"
#include "aimpc/interaction/task_frame.h"

namespace aimpc::config {
namespace {

Eigen::Vector3d vec3(const YamlNode& n, const char* key, const Range& r) {
  const auto v = n.numbers(key, 3, r);
  return {v[0], v[1], v[2]};
}
Eigen::Vector4d vec4(const YamlNode& n, const char* key, const Range& r) {
  const auto v = n.numbers(key, 4, r);
  return {v[0], v[1], v[2], v[3]};
}
// Gains along the task frame's axes (interaction/task_frame.h), named: a positional list would
// not say which axis is which.
Eigen::Vector3d taskAxes(const YamlNode& pd, const char* key) {
  if (pd.has(key) && !pd.isMap(key)) {
    pd.reject(key,
              "expected a map {tangential, radial, vertical} (the gains along the "
              "manipulation direction, across it horizontally, and along the third axis)");
    return Eigen::Vector3d::Zero();
  }
  const YamlNode axes = pd.child(key);  // "missing key" when absent
  Eigen::Vector3d g;
  g[interaction::kTangential] = axes.number("tangential", nonNegative());
  g[interaction::kRadial] = axes.number("radial", nonNegative());
  g[interaction::kVertical] = axes.number("vertical", nonNegative());
  axes.finish();
  return g;
}
interaction::ImpedancePd readPd(const YamlNode& node) {
  const YamlNode pd = node.child("pd");
  return {taskAxes(pd, "stiffness"), taskAxes(pd, "damping")};
}

}  // namespace

std::string controllerPath(const std::string& s) {
  if (s == "pd" || s == "miac" || s == "mrac")
    return configDirectory() + "/controllers/" + s + ".yaml";
  return s;
}

std::unique_ptr<interaction::InteractionController> readController(const YamlNode& node,
                                                                   double control_period) {
  const ErrorCollector errors(node);
  const int before = node.errorCount();
  const std::string kind = node.choice("controller", {"pd", "miac", "mrac"});
  if (node.errorCount() > before) {  // which keys belong is unknown: that error alone
    errors.check();
    return nullptr;
  }
  std::unique_ptr<interaction::InteractionController> c;
  // Each law is built only from values read without error (its own cross-field checks throw
  // std::invalid_argument, reported at `controller`).
  const auto build = [&](const auto& make) {
    if (node.errorCount() > 0) return;
    try {
      c = make();
    } catch (const std::invalid_argument& e) {
      node.reject("controller", e.what());
    }
  };
  if (kind == "pd") {
    const interaction::ImpedancePd pd = readPd(node);
    build([&] { return std::make_unique<interaction::PdInteraction>(pd); });
  } else if (kind == "miac") {
    const interaction::ImpedancePd pd = readPd(node);
    const YamlNode f = node.child("filter");
    interaction::EnvironmentKalmanFilter::Settings s;
    s.initial_estimate = vec4(f, "initial_estimate", any());
    s.initial_covariance = vec4(f, "initial_covariance", greaterThan(0.0));
    s.process_noise = vec4(f, "process_noise", nonNegative());
    s.measurement_noise = f.number("measurement_noise", greaterThan(0.0));
    s.gate_threshold = f.number("gate_threshold", greaterThan(0.0));
    s.sample_time = control_period;
    const double bandwidth = f.number("measurement_bandwidth", nonNegative());
    build([&] { return std::make_unique<interaction::MiacInteraction>(pd, s, bandwidth); });
  } else {
    const YamlNode m = node.child("mrac");
    interaction::MracLaw::Settings s;
    s.lambda = m.number("lambda", greaterThan(0.0));
    s.k_s = m.number("k_s", greaterThan(0.0));
    s.k_pi_inv = vec4(m, "k_pi_inv", greaterThan(0.0));
    s.initial_estimate = vec4(m, "initial_estimate", any());
    s.max_impedance = vec3(m, "max_impedance", greaterThan(0.0));
    s.max_static_force = m.number("max_static_force", greaterThan(0.0));
    build([&] { return std::make_unique<interaction::MracInteraction>(s); });
  }
  node.finish();
  errors.check();
  return c;
}

std::shared_ptr<interaction::InteractionController> loadController(const std::string& name_or_file,
                                                                   double control_period) {
  return readController(loadYamlFile(controllerPath(name_or_file)).root(), control_period);
}

}  // namespace aimpc::config

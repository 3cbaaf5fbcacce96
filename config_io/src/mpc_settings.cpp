#include "aimpc/config/mpc_settings.h"

#include <cstdlib>

#include "aimpc/sim/mujoco_handle.h"

namespace aimpc::config {

std::string configDirectory() {
  return sim::findDataDirectory("config", "AIMPC_CONFIG_DIR");
}

std::string scriptsDirectory() {
  return sim::findDataDirectory("scripts", "");
}

mpc::MpcSettings readMpcSettings(const YamlNode& node) {
  mpc::MpcSettings s;
  const double horizon = node.number("horizon", greaterThan(0.0));
  const YamlNode grid = node.child("grid");
  const int intervals = grid.integer("intervals", 2, 100000);
  const double first_step = grid.number("first_step", greaterThan(0.0));
  if (first_step * intervals > horizon)
    grid.fail("first_step", "first_step * intervals exceeds the horizon");
  s.grid = solver::TimeGrid::geometric(intervals, horizon, first_step);
  s.slq.max_integration_step = grid.number("max_integration_step", nonNegative());
  s.iterations_per_update = node.integer("iterations_per_update", 1, 1000);
  const YamlNode solver = node.child("solver");
  s.slq.threads = solver.integer("threads", 1, 64);
  s.slq.relative_cost_tolerance = solver.number("relative_cost_tolerance", greaterThan(0.0));
  const YamlNode ls = solver.child("line_search");
  s.slq.min_step = ls.number("min_step", Range{0.0, 1.0, false, true});
  s.slq.step_factor = ls.number("step_factor", Range{0.0, 1.0, false, false});
  s.slq.armijo = ls.number("armijo", Range{0.0, 1.0, false, false});
  const YamlNode reg = solver.child("regularization");
  s.slq.initial_regularization = reg.number("initial", nonNegative());
  s.slq.min_regularization = reg.number("min", nonNegative());
  s.slq.max_regularization = reg.number("max", greaterThan(0.0));
  s.slq.regularization_factor = reg.number("factor", greaterThan(1.0));
  if (s.slq.min_regularization > s.slq.max_regularization) reg.fail("min", "must not exceed max");
  node.finish();
  return s;
}

}  // namespace aimpc::config

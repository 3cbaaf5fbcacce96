#include "aimpc/config/mpc_settings.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

#include "aimpc/sim/mujoco_handle.h"

namespace aimpc::config {
namespace {

std::string text(double x) {  // shortest round trip, as Range::describe writes bounds
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), x);
  return std::string(buffer, result.ptr);
}

std::string count(double n) {
  return std::to_string(static_cast<long long>(n));
}

// RK4 substeps of one interval h, as solver::rk4Substeps counts them, in double (no overflow).
double substeps(double h, double max_step) {
  if (!(max_step > 0.0) || !(h > max_step)) return 1.0;
  return std::ceil(h / max_step * (1.0 - 1e-9));
}

}  // namespace

std::string configDirectory() {
  return sim::findDataDirectory("config", "AIMPC_CONFIG_DIR");
}

std::string scriptsDirectory() {
  return sim::findDataDirectory("scripts", "");
}

mpc::MpcSettings readMpcSettings(const YamlNode& node) {
  const ErrorCollector errors(node);
  mpc::MpcSettings s;
  const double horizon = node.number("horizon", inRange(kMinHorizon, kMaxHorizon));
  const YamlNode grid = node.child("grid");
  const int intervals = grid.integer("intervals", 2, kMaxIntervals);
  const double first_step = grid.number("first_step", inRange(kMinStep, 1.0));
  const double max_step = grid.number("max_integration_step", inRange(0.0, 1.0));
  if (max_step > 0.0 && max_step < kMinStep)
    grid.reject("max_integration_step", "must be 0 (one RK4 step per interval) or in [" +
                                            text(kMinStep) + ", 1], got " + text(max_step));
  s.solver.max_integration_step = max_step;
  s.solver.adaptive_substeps = grid.booleanOr("adaptive_substeps", false);
  s.iterations_per_update = node.integer("iterations_per_update", 1, 1000);
  const YamlNode solver = node.child("solver");
  s.solver.algorithm = solver.choiceOr("algorithm", "slq", {"slq", "sqp"}) == "sqp"
                           ? solver::Algorithm::kSqp
                           : solver::Algorithm::kSlq;
  s.solver.threads = solver.integer("threads", 1, 64);
  const std::string linearization = solver.choiceOr(
      "linearization", "exact_rk4", {"exact_rk4", "node_exponential", "node_rk4", "midpoint_rk4"});
  s.solver.linearization = linearization == "node_exponential"
                               ? solver::Linearization::kNodeExponential
                           : linearization == "node_rk4"     ? solver::Linearization::kNodeRk4
                           : linearization == "midpoint_rk4" ? solver::Linearization::kMidpointRk4
                                                             : solver::Linearization::kExactRk4;
  s.solver.relative_cost_tolerance =
      solver.number("relative_cost_tolerance", Range{0.0, 1.0, false, true});
  const YamlNode ls = solver.child("line_search");
  s.solver.min_step = ls.number("min_step", inRange(1e-6, 1.0));
  s.solver.step_factor = ls.number("step_factor", inRange(0.01, 0.99));
  s.solver.armijo = ls.number("armijo", Range{0.0, 1.0, false, false});
  const YamlNode reg = solver.child("regularization");
  s.solver.initial_regularization = reg.number("initial", inRange(0.0, 1e12));
  s.solver.min_regularization = reg.number("min", inRange(0.0, 1e12));
  s.solver.max_regularization = reg.number("max", Range{0.0, 1e12, false, true});
  s.solver.regularization_factor = reg.number("factor", inRange(1.5, 1000.0));
  if (node.errorCount() == 0) {  // the cross-field checks, on values read without error
    if (s.solver.min_regularization > s.solver.max_regularization)
      reg.reject("min", "must not exceed max");
    if (s.solver.initial_regularization > s.solver.max_regularization)
      reg.reject("initial", "must not exceed max");
    // alpha = 1, step_factor, step_factor^2, ... down to min_step: rollouts per line search
    const double trials =
        std::floor(std::log(s.solver.min_step) / std::log(s.solver.step_factor) + 1e-9) + 1.0;
    if (trials > kMaxLineSearchTrials)
      ls.reject("min_step", "min_step " + text(s.solver.min_step) + " and step_factor " +
                                text(s.solver.step_factor) + " make " + count(trials) +
                                " line-search rollouts; the limit is " +
                                std::to_string(kMaxLineSearchTrials));
    if (first_step * intervals > horizon * (1 + 1e-12)) {
      grid.reject("first_step", "first_step * intervals exceeds the horizon");
    } else {
      s.grid = solver::TimeGrid::geometric(intervals, horizon, first_step);
      double per_rollout = 0.0;
      for (double h : s.grid.steps)
        per_rollout += substeps(h, max_step);
      const double per_update = per_rollout * s.iterations_per_update;
      if (per_update > kMaxSubstepsPerUpdate) {
        const bool grid_alone = per_rollout > kMaxSubstepsPerUpdate;
        const std::string steps = max_step > 0.0
                                      ? "RK4 substeps of at most " + text(max_step) + " s"
                                      : "one RK4 step each";
        (grid_alone ? grid : node)
            .reject(grid_alone ? "max_integration_step" : "iterations_per_update",
                    std::to_string(intervals) + " intervals over " + text(horizon) + " s with " +
                        steps + " make " + count(per_rollout) + " substeps per rollout, times " +
                        std::to_string(s.iterations_per_update) +
                        " iterations_per_update = " + count(per_update) +
                        " per MPC update; the limit is " + std::to_string(kMaxSubstepsPerUpdate) +
                        " (a longer max_integration_step, fewer intervals or iterations)");
      }
    }
  }
  node.finish();
  errors.check();
  return s;
}

}  // namespace aimpc::config

// `aimpc bench dynamics`: median wall time of our forward dynamics and full linearization
// (A, B of f(x, u)) of the planning model, and of one RK4 step of the model's timestep with its
// exact Jacobians (the discrete transition the solver linearizes), against MuJoCo's
// mjd_transitionFD (forward differences of the same discrete transition) on the same model and
// states, in one run. Prints one JSON object.
#pragma once

#include <string>

namespace aimpc::apps {

struct BenchDynamicsOptions {
  int states = 200;  // random seeded states
  int repeats = 50;  // timed calls per state and method (batched)
  unsigned seed = 1;
  std::string model_path;  // planning MJCF; empty = shipped model
};

// Returns the JSON text.
std::string benchDynamics(const BenchDynamicsOptions& options);

}  // namespace aimpc::apps

// `aimpc bench dynamics`: median wall time of our forward dynamics and full linearization
// (A, B of f(x, u)) of the planning model, against MuJoCo's mjd_transitionFD (forward
// differences) on the same model and states, in one run. Prints one JSON object.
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

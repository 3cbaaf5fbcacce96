// Reads MPC and SLQ settings (mpc::MpcSettings) from a strict YAML node; the shipped defaults and
// the documentation of every key, with its unit, are in config/mpc.yaml.
#pragma once

#include "aimpc/config/yaml_config.h"
#include "aimpc/mpc/mpc.h"

namespace aimpc::config {

// Limits of the settings (config/mpc.yaml documents them with their reasons). The work of one
// MPC update is bounded: the RK4 substeps of a rollout (sum over the intervals h_k of
// ceil(h_k / max_integration_step), at least 1 each) times iterations_per_update must not exceed
// kMaxSubstepsPerUpdate, 150 times the shipped file's 68 (about 0.5 s of one core per update).
inline constexpr double kMinHorizon = 0.01;      // [s] two MPC periods of the shipped scenarios
inline constexpr double kMaxHorizon = 10.0;      // [s]
inline constexpr int kMaxIntervals = 1000;       // grid nodes
inline constexpr double kMinStep = 1e-4;         // [s] first_step, max_integration_step (if > 0)
inline constexpr int kMaxLineSearchTrials = 30;  // rollouts of one line search
inline constexpr int kMaxSubstepsPerUpdate = 10000;

// Reads the keys of config/mpc.yaml under `node` (all required) and calls node.finish().
// Throws one ConfigError naming key and line of every error (ErrorCollector).
mpc::MpcSettings readMpcSettings(const YamlNode& node);
// The shipped config/ folder: $AIMPC_CONFIG_DIR, else $AIMPC_DATA_DIR/config, else
// <prefix>/share/aimpc/config of the install (or build tree) holding the library
// (sim::findDataDirectory, which throws std::runtime_error naming the places tried).
std::string configDirectory();
// The shipped scripts (plot_paper.py): $AIMPC_DATA_DIR/scripts, else <prefix>/share/aimpc/scripts.
std::string scriptsDirectory();

}  // namespace aimpc::config

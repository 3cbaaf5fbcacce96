// Reads MPC and SLQ settings (mpc::MpcSettings) from a strict YAML node; the shipped defaults and
// the documentation of every key, with its unit, are in config/mpc.yaml.
#pragma once

#include "aimpc/config/yaml_config.h"
#include "aimpc/mpc/mpc.h"

namespace aimpc::config {

// Reads the keys of config/mpc.yaml under `node` (all required) and calls node.finish().
// Throws ConfigError naming the key and line.
mpc::MpcSettings readMpcSettings(const YamlNode& node);
// The shipped config/ folder: $AIMPC_CONFIG_DIR, else $AIMPC_DATA_DIR/config, else
// <prefix>/share/aimpc/config of the install (or build tree) holding the library
// (sim::findDataDirectory, which throws std::runtime_error naming the places tried).
std::string configDirectory();
// The shipped scripts (plot_paper.py): $AIMPC_DATA_DIR/scripts, else <prefix>/share/aimpc/scripts.
std::string scriptsDirectory();

}  // namespace aimpc::config

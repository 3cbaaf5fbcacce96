// Reads MPC and SLQ settings (mpc::MpcSettings) from a strict YAML node; the shipped defaults and
// the documentation of every key, with its unit, are in config/mpc.yaml.
#pragma once

#include "aimpc/config/yaml_config.h"
#include "aimpc/mpc/mpc.h"

namespace aimpc::config {

// Reads the keys of config/mpc.yaml under `node` (all required) and calls node.finish().
// Throws ConfigError naming the key and line.
mpc::MpcSettings readMpcSettings(const YamlNode& node);
// Path of the shipped config/ folder (or $AIMPC_CONFIG_DIR).
std::string configDirectory();

}  // namespace aimpc::config

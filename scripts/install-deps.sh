#!/usr/bin/env bash
# Installs the Debian 12 packages aimpc needs to build, test and plot (chromium: the report's
# browser test, tests/apps/report_browser_test.py). Idempotent: packages
# already present are left alone; apt is called only when something is missing.
# Runs as root, or through sudo when available.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev
  libmujoco-dev libqhull-dev
  libyaml-cpp-dev libcli11-dev libfmt-dev libspdlog-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-matplotlib python3-numpy python3-pil
  libegl-dev libgl-dev libgl1-mesa-dri libglfw3-dev ffmpeg xvfb xauth xdotool chromium
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo)
  else
    echo "install-deps: missing packages (${missing[*]}) and not root; no sudo available" >&2
    exit 1
  fi
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"

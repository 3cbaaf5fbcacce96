#!/usr/bin/env bash
# Usage: install_test.sh BUILD_DIR SOURCE_DIR [CONFIG] [CXX_COMPILER]
# Installs BUILD_DIR into a fresh temporary prefix and checks that the install is complete and
# self-contained: examples/ configures (find_package(aimpc) via aimpc_DIR), builds and runs
# print_robot with no AIMPC_* variable from a folder outside the source tree; bin/aimpc runs;
# no installed file holds the source or build path; moved elsewhere, the install still finds
# its models and configs; env variables override, and a missing data folder is a clear error.
# Everything lives in one mktemp -d folder, removed at exit.
set -euo pipefail

build=$(realpath "$1")
source=$(realpath "$2")
config=${3:-Release}
[[ -n $config ]] || config=Release
cxx=${4:-}

# The install must find its data on its own.
while read -r var; do unset "$var"; done < <(compgen -e | grep '^AIMPC_' || true)

tmp=$(mktemp -d "${TMPDIR:-/tmp}/aimpc-install-test.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
tmp=$(realpath "$tmp")
prefix=$tmp/prefix
work=$tmp/work  # working directory of every run: outside the source and build trees
mkdir -p "$work"

step() { echo "-- $*"; }
fail() {
  echo "install test FAILED: $*" >&2
  exit 1
}
# run LOG CMD...: runs CMD in $work, output to LOG, shown on failure.
run() {
  local log=$1
  shift
  if ! (cd "$work" && "$@") >"$log" 2>&1; then
    cat "$log" >&2
    fail "$* (exit code != 0)"
  fi
}

step "cmake --install $build --prefix $prefix"
run "$tmp/install.log" cmake --install "$build" --prefix "$prefix" --config "$config"

step "layout"
for f in bin/aimpc \
  include/aimpc/model/robot_model.h include/aimpc/sim/mujoco_handle.h \
  include/aimpc/config/mpc_settings.h \
  share/aimpc/models/planning/ballbot.xml share/aimpc/models/common/params.xml \
  share/aimpc/models/truth/door.xml share/aimpc/config/mpc.yaml \
  share/aimpc/config/scenarios/balance.yaml share/aimpc/scripts/plot_paper.py; do
  [[ -e $prefix/$f ]] || fail "missing $prefix/$f"
done
for m in model ocp solver mpc interaction tasks control sim config; do
  [[ -d $prefix/include/aimpc/$m ]] || fail "missing headers $prefix/include/aimpc/$m"
done
config_file=$(find "$prefix" -name aimpcConfig.cmake -print -quit)
[[ -n $config_file ]] || fail "no aimpcConfig.cmake under $prefix"
cmake_dir=$(dirname "$config_file")
for f in aimpcConfigVersion.cmake aimpcTargets.cmake; do
  [[ -e $cmake_dir/$f ]] || fail "missing $cmake_dir/$f"
done
if find "$prefix" -name '*allocation_counter*' -o -name '*gtest*' | grep -q .; then
  fail "test helpers installed: $(find "$prefix" -name '*allocation_counter*' -o -name '*gtest*')"
fi

step "no source ($source) or build ($build) path under the prefix"
patterns=(-e "$source" -e "$build")
for p in "$1" "$2"; do [[ $p == /?* ]] && patterns+=(-e "${p%/}"); done  # as CMake spelled them
hits=$(grep -rlF "${patterns[@]}" "$prefix" || true)
[[ -z $hits ]] || fail "files holding a source or build path:"$'\n'"$hits"

step "bin/aimpc --help"
run "$tmp/help.log" "$prefix/bin/aimpc" --help
grep -q "run" "$tmp/help.log" || fail "aimpc --help printed no commands"

step "examples/ against the install ($cmake_dir)"
run "$tmp/configure.log" cmake -S "$source/examples" -B "$tmp/examples" \
  -DCMAKE_BUILD_TYPE="$config" -Daimpc_DIR="$cmake_dir" ${cxx:+-DCMAKE_CXX_COMPILER="$cxx"}
grep -qE "^aimpc_DIR:[A-Z]+=$cmake_dir\$" "$tmp/examples/CMakeCache.txt" ||
  fail "examples found another aimpc than $cmake_dir"
run "$tmp/build.log" cmake --build "$tmp/examples" -j2 --config "$config"

step "print_robot (no AIMPC_* variable, in $work)"
if compgen -G "$prefix/lib*/libaimpc_sim.so*" >/dev/null || compgen -G "$prefix/lib*/*/libaimpc_sim.so*" >/dev/null; then
  run "$tmp/print_robot.log" "$tmp/examples/print_robot"
else
  # -DBUILD_SHARED_LIBS=OFF: the code is inside the example, outside the prefix, so only the
  # variable can tell it where the data is (bin/aimpc still finds it from its own place).
  echo "   static libraries: print_robot needs AIMPC_DATA_DIR"
  run "$tmp/print_robot.log" env AIMPC_DATA_DIR="$prefix/share/aimpc" "$tmp/examples/print_robot"
fi
cat "$tmp/print_robot.log"
grep -qF "model: $prefix/share/aimpc/models/planning/ballbot.xml" "$tmp/print_robot.log" ||
  fail "print_robot did not load the installed model"
grep -q "total mass: [0-9]" "$tmp/print_robot.log" || fail "print_robot printed no total mass"

step "open_door_mrac and arm4_push: the controller driven from the examples' own MuJoCo loops"
data_env=()
compgen -G "$prefix/lib*/libaimpc_sim.so*" >/dev/null || data_env=(AIMPC_DATA_DIR="$prefix/share/aimpc")
run "$tmp/door.log" env "${data_env[@]}" "$tmp/examples/open_door_mrac"
tail -n 1 "$tmp/door.log"
grep -q "door opened to" "$tmp/door.log" || fail "open_door_mrac printed no result"
for law in pd miac mrac; do
  run "$tmp/arm4_$law.log" env "${data_env[@]}" "$tmp/examples/arm4_push" "$law"
  cat "$tmp/arm4_$law.log"
done

step "AIMPC_MODELS_DIR and AIMPC_DATA_DIR override"
if (cd "$work" && AIMPC_MODELS_DIR=$tmp/nowhere "$tmp/examples/print_robot") >"$tmp/env.log" 2>&1 ||
  ! grep -qF "$tmp/nowhere/planning/ballbot.xml" "$tmp/env.log"; then
  cat "$tmp/env.log" >&2
  fail "AIMPC_MODELS_DIR is not used first"
fi
if (cd "$work" && AIMPC_DATA_DIR=$tmp/nowhere "$tmp/examples/print_robot") >"$tmp/env.log" 2>&1 ||
  ! grep -qF "$tmp/nowhere/models/planning/ballbot.xml" "$tmp/env.log"; then
  cat "$tmp/env.log" >&2
  fail "AIMPC_DATA_DIR is not used"
fi

step "relocated install: bin/aimpc run --scenario balance (config and models from the prefix)"
mv "$prefix" "$tmp/moved"
run "$tmp/run.log" "$tmp/moved/bin/aimpc" run --scenario balance --duration 0.2 --out "$tmp/run"
[[ -s $tmp/run/summary.json ]] || fail "aimpc run wrote no summary.json"

step "no data folder: a clear error"
mv "$tmp/moved/share" "$tmp/moved/share.off"
if (cd "$work" && "$tmp/moved/bin/aimpc" run --scenario balance --duration 0.2 --out "$tmp/run2") \
  >"$tmp/missing.log" 2>&1 || ! grep -q "AIMPC_DATA_DIR" "$tmp/missing.log"; then
  cat "$tmp/missing.log" >&2
  fail "a missing share/aimpc is not reported naming AIMPC_DATA_DIR"
fi
sed 's/^/   /' "$tmp/missing.log"

echo "install test passed"

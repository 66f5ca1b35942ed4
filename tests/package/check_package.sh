#!/usr/bin/env bash
# check_package.sh BUILD_DIR CONSUMER_SOURCE WORK_DIR CMAKE CXX
# Installs BUILD_DIR into WORK_DIR/prefix, builds the consumer project against it, runs it with no
# JUMP_CONFIG_DIR in the environment (it must find the installed share directory by itself), and checks an
# installed program (jump_ctrl) runs from the prefix.
set -euo pipefail
build_dir=$1 consumer=$2 work=$3 cmake=$4 cxx=$5
prefix=$work/prefix
rm -rf "$work"
mkdir -p "$work"
start=$(date +%s%N)
"$cmake" --install "$build_dir" --prefix "$prefix" > "$work/install.log"
echo "installed into $prefix: $(find "$prefix" -type f | wc -l) files"
test -f "$prefix/lib/cmake/quadruped_jump/quadruped_jumpConfig.cmake"
test -f "$prefix/share/quadruped_jump/config/robot/mini_cheetah.yaml"
test -f "$prefix/share/quadruped_jump/config/controller/controller.yaml"

launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
generator=()
if command -v ninja > /dev/null; then generator=(-G Ninja); fi
unset JUMP_CONFIG_DIR
"$cmake" -S "$consumer" -B "$work/build" "${generator[@]}" "${launcher[@]}" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" > "$work/configure.log"
"$cmake" --build "$work/build" -j "${JUMP_JOBS:-2}" > "$work/build.log"
"$work/build/jump_consumer" "$prefix/share/quadruped_jump/config"

# An installed program runs from the prefix with the installed configuration (found beside its bin/).
if [ -x "$prefix/bin/jump_ctrl" ]; then
  (cd "$work" && "$prefix/bin/jump_ctrl" --backend test --synthetic-library --stand-up --fast --duration 2 \
     --lcm-url memq:// --insecure > "$work/jump_ctrl.log" 2>&1) || { cat "$work/jump_ctrl.log"; exit 1; }
  echo "installed jump_ctrl ran: $(tail -n 1 "$work/jump_ctrl.log")"
  # Relocated, with a broken controller config in the copy: the copy's jump_ctrl must read (and refuse) the
  # copy's configuration, not the build's or the first prefix's.
  cp -a "$prefix" "$work/moved"
  sed -i 's/^control_rate_hz:.*/control_rate_hz: 5/' "$work/moved/share/quadruped_jump/config/controller/controller.yaml"
  if (cd "$work" && "$work/moved/bin/jump_ctrl" --backend test --synthetic-library --fast --duration 0.1 \
        --lcm-url memq:// --insecure > "$work/jump_ctrl_moved.log" 2>&1); then
    echo "relocated jump_ctrl accepted control_rate_hz 5: it did not read its own prefix"; exit 1
  fi
  grep -q control_rate_hz "$work/jump_ctrl_moved.log" || { cat "$work/jump_ctrl_moved.log"; exit 1; }
  echo "relocated jump_ctrl read its own prefix: $(grep -m1 control_rate_hz "$work/jump_ctrl_moved.log")"
fi
end=$(date +%s%N)
echo "package test: $(( (end - start) / 1000000 )) ms"

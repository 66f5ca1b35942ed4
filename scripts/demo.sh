#!/usr/bin/env bash
# The main job: install, build, build the small library if missing, run a back flip and a window jump in
# MuJoCo, print the metrics and write the pictures (results/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$root/scripts/install_deps.sh"
"$root/scripts/build.sh"
echo "demo: the planner and simulator are not built yet (issues #3, #7)" >&2
exit 1

#!/usr/bin/env bash
# Installs the PyPI `lcm` package (Debian has no python3-lcm) into a venv under the build directory, for
# scripts/jump_cmd.py and the LCM tests (tests/lcm). Idempotent. Prints the venv's python path.
#   scripts/install_python_lcm.sh [VENV_DIR]     default: ${JUMP_BUILD_DIR:-<repo>/build}/venv-lcm
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
venv="${1:-${JUMP_BUILD_DIR:-$root/build}/venv-lcm}"
LCM_VERSION="1.5.3"   # wheels decode lcm 1.3.1 messages (docs/lcm-channels.md)
if [ -x "$venv/bin/python" ] && "$venv/bin/python" -c "import lcm" 2>/dev/null; then
  echo "$venv/bin/python"
  exit 0
fi
/usr/bin/python3 -m venv "$venv" >&2
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check "lcm==$LCM_VERSION" >&2
"$venv/bin/python" -c "import lcm" >&2
echo "$venv/bin/python"

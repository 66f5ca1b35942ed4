#!/usr/bin/env bash
# Installs every Debian package the project needs. Idempotent; run as root (or with sudo available).
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libyaml-cpp-dev libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev
  liblcm-dev liblcm-bin libglib2.0-dev libsodium-dev
  libnlopt-cxx-dev libnlopt-dev
  libmujoco-dev libqhull-dev libgl-dev libglx-dev libopengl-dev libegl-dev libgles-dev
  libegl-mesa0 libgl1-mesa-dri libosmesa6-dev libglfw3-dev zlib1g-dev
  can-utils iproute2 qemu-system-x86 busybox-static cpio kmod xz-utils
  python3 python3-matplotlib python3-numpy python3-yaml python3-pip python3-venv
  clang libclang-rt-14-dev
  slurmctld slurmd slurm-client munge
)
# clang + libclang-rt-14-dev: the libFuzzer harnesses under ASan + UBSan (scripts/fuzz.sh; the libFuzzer runtime
# libclang_rt.fuzzer is in libclang-rt-14-dev, libfuzzer-14-dev is not needed).
# slurmctld slurmd slurm-client munge: the single-node Slurm that tests/slurm starts for the library's job array.

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install_deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "install_deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"

#!/usr/bin/env bash
# Installs the Debian packages motionlab needs, only those that are missing. clang with its
# runtime libraries (libFuzzer, the sanitizers) and LLVM's OpenMP builds the fuzz preset.
# Sourced by scripts/run and scripts/test; safe to run on its own.
set -euo pipefail

MOTIONLAB_PACKAGES=(
  cmake g++ make pkg-config clang-format
  libglm-dev nlohmann-json3-dev
  googletest libgtest-dev libbenchmark-dev
  libtinyobjloader-dev libfcl-dev libccd-dev libeigen3-dev
  libopenvdb-dev libboost-dev libtbb-dev
  libimgui-dev libglfw3-dev libstb-dev libgl-dev libgl1-mesa-dri
  xvfb xauth
  clang libclang-rt-14-dev libomp-dev
)

motionlab_install_deps() {
  local missing=()
  local pkg
  for pkg in "${MOTIONLAB_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done
  if [ "${#missing[@]}" -eq 0 ]; then
    return 0
  fi
  echo "motionlab: installing missing Debian packages: ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then
      sudo=(sudo)
    else
      echo "motionlab: need root or sudo to install: ${missing[*]}" >&2
      return 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" apt-get update -qq
  "${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  motionlab_install_deps
fi

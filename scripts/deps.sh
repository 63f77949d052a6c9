#!/usr/bin/env bash
# Installs the Debian packages motionlab needs, only those that are missing. clang with its
# runtime libraries (libFuzzer, the sanitizers) and LLVM's OpenMP builds the fuzz preset;
# tinygltf writes glTF, ffmpeg encodes videos, nodejs runs the Khronos glTF validator, which
# motionlab_install_gltf_validator installs from the npm registry into build/tools/.
# Sourced by scripts/run and scripts/test; safe to run on its own (it then installs both).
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
  libtinygltf-dev ffmpeg nodejs
)

# The Khronos glTF validator (npm package gltf-validator), pinned, and the folder of the build
# tree it is installed into (CMake's MOTIONLAB_GLTF_VALIDATOR_DIR, tests/CMakeLists.txt).
MOTIONLAB_GLTF_VALIDATOR_VERSION="2.0.0-dev.3.10"
MOTIONLAB_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
MOTIONLAB_GLTF_VALIDATOR_DIR="$MOTIONLAB_ROOT/build/tools/gltf-validator"

motionlab_install_deps() {
  local missing=()
  local pkg
  for pkg in "${MOTIONLAB_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$pkg")
    fi
  done
  # NodeSource's nodejs brings npm; Debian's does not: then Debian's npm package is needed.
  if ! command -v npm >/dev/null 2>&1 &&
    ! dpkg-query -W -f='${Status}' npm 2>/dev/null | grep -q "install ok installed"; then
    missing+=(npm)
  fi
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

# Installs gltf-validator@MOTIONLAB_GLTF_VALIDATOR_VERSION into MOTIONLAB_GLTF_VALIDATOR_DIR
# when that version is not there; quiet when it is. Installed into a fresh folder first and
# moved into place, so an interrupted install leaves no half folder behind. Fails with a
# message when npm is missing or the registry cannot be reached.
motionlab_install_gltf_validator() {
  local dir="$MOTIONLAB_GLTF_VALIDATOR_DIR"
  local version="$MOTIONLAB_GLTF_VALIDATOR_VERSION"
  local manifest="$dir/node_modules/gltf-validator/package.json"
  if [ -f "$manifest" ] && command -v node >/dev/null 2>&1 &&
    [ "$(node -p "require(process.argv[1]).version" "$manifest" 2>/dev/null)" = "$version" ]; then
    return 0
  fi
  if ! command -v npm >/dev/null 2>&1; then
    echo "motionlab: npm is missing: run scripts/deps.sh as root to install nodejs and npm" >&2
    return 1
  fi
  echo "motionlab: installing gltf-validator@$version from the npm registry into $dir"
  local staging="$dir.staging.$$"
  rm -rf "$staging"
  mkdir -p "$staging"
  local log="$staging.log"
  if ! npm install --prefix "$staging" --no-audit --no-fund --no-save --loglevel=error \
    --fetch-retries=1 --fetch-timeout=60000 "gltf-validator@$version" >"$log" 2>&1; then
    echo "motionlab: could not install gltf-validator@$version with npm (registry" \
      "$(npm config get registry 2>/dev/null || echo '?'); is it reachable?):" >&2
    sed 's/^/  npm: /' "$log" | tail -n 15 >&2
    rm -rf "$staging" "$log"
    return 1
  fi
  rm -f "$log"
  rm -rf "$dir"
  mv "$staging" "$dir"
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then
  motionlab_install_deps
  motionlab_install_gltf_validator
fi

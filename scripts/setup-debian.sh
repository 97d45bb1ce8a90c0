#!/usr/bin/env bash
# Installs every Debian 12 package that agarre's build, tests, benchmarks and fuzzers need.
# Idempotent: when everything is installed already it changes nothing and needs no network.
# Runs apt through sudo when not root.
set -euo pipefail

packages=(
  # toolchain; ccache and mold make rebuilds and CI fast (docs/building.md), the build works without them
  cmake ninja-build g++ pkg-config ccache mold
  # framework and plugins
  libboost-dev libtinyxml2-dev libspdlog-dev libcli11-dev nlohmann-json3-dev libopencv-dev
  libeigen3-dev
  # YAML calibration files are checked by libyaml before OpenCV's parser sees them (it can hang)
  libyaml-dev
  # the simulation (sim/): Bullet physics, URDF and kinematics, offscreen OpenGL (EGL, OSMesa)
  libbullet-dev liburdfdom-dev liborocos-kdl-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libosmesa6
  # tests and benchmarks
  catch2 libbenchmark-dev libxml2-utils
  # the control law's peer test and benchmark against ViSP 3.5 (optional: skipped when absent)
  libvisp-dev
  # fuzzing: clang with libFuzzer and the sanitizer runtimes
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [[ "$status" == installed ]] || missing+=("$p")
done

if ((${#missing[@]} == 0)); then
  echo "setup-debian: all ${#packages[@]} packages are installed"
  exit 0
fi

if ((EUID == 0)); then
  as_root=()
elif command -v sudo >/dev/null; then
  as_root=(sudo)
else
  echo "setup-debian: missing ${missing[*]}; run as root or install sudo" >&2
  exit 1
fi

echo "setup-debian: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
"${as_root[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
echo "setup-debian: done"

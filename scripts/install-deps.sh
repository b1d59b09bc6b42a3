#!/usr/bin/env bash
# Installs the Debian 12 packages landsite builds, tests and runs with. Idempotent: it asks apt only
# for what is missing, so a second run on a ready machine does nothing and needs no network.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev libglm-dev libcli11-dev nlohmann-json3-dev libfast-float-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libopencv-dev libusb-1.0-0-dev libuvc-dev
  # USB devices emulated at the kernel's interface, for the capture tests (tests/capture/EmulatedUsb.h)
  umockdev libumockdev-dev
  libglfw3-dev libepoxy-dev libimgui-dev libstb-dev libegl-dev libgl1-mesa-dri libegl1
  xvfb xdotool x11-apps libx11-dev
  clang libclang-rt-14-dev
  # PCD and PLY (Open3D, in a module) and binary_compressed PCD in tests and benchmarks (liblzf)
  libopen3d-dev liblzf-dev
  # cpack -G DEB's dependency list (dpkg-shlibdeps, file) and scripts/package-check.sh's checks
  dpkg-dev file binutils util-linux
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "installing: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null

#!/usr/bin/env bash
# Installs every Debian 12 package cagekit needs (build, tests, real models, editor under Xvfb, the
# Python module and its tests, the Blender add-on's test, the Dask example).
# Idempotent: installs only what is missing. Needs root or sudo.
set -euo pipefail
PKGS=(
  build-essential cmake pkg-config
  libcgal-dev libcgal-demo libgmp-dev libmpfr-dev libboost-dev
  libopenmesh-dev libeigen3-dev libglm-dev libtbb-dev
  libgtest-dev libtinygltf-dev nlohmann-json3-dev
  libglfw3-dev libimgui-dev libstb-dev libepoxy-dev libgl-dev
  xvfb xauth xdotool imagemagick mesa-utils
  pybind11-dev python3-dev python3-numpy python3-pytest python3-dask python3-distributed blender
)
missing=()
for p in "${PKGS[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  echo "deps: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

#!/usr/bin/env bash
# Installs what a fresh Debian 12 machine lacks to build and test the project.
# Idempotent: does nothing (and needs no network) when everything is there.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  openjdk-17-jdk-headless
  libcglm-dev zlib1g-dev libpng-dev libgif-dev
  libtinygltf-dev libglm-dev libstb-dev
  libosmesa6-dev libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri
  googletest libgtest-dev
  junit4 libhamcrest-java
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ "${#missing[@]}" -gt 0 ]; then
  echo "bootstrap: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

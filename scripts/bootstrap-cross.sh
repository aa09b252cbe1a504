#!/usr/bin/env bash
# Installs the ARM cross compilers and qemu-user (Debian packages), for the
# cross builds and the emulated test runs. Idempotent.
set -euo pipefail
packages=(
  gcc-arm-linux-gnueabi g++-arm-linux-gnueabi
  gcc-arm-linux-gnueabihf g++-arm-linux-gnueabihf
  gcc-aarch64-linux-gnu g++-aarch64-linux-gnu
  qemu-user googletest
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "bootstrap-cross: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

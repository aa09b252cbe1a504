#!/usr/bin/env bash
# Installs the ARM cross compilers and qemu-user, and unpacks each target's
# zlib, libpng, EGL and GLES (Debian's packages for that architecture, fetched with
# `apt-get download`) into .deps/<triple>/, where the toolchain files in
# cmake/toolchains look for them (and qemu-user finds them at run time). Unpacking instead of installing them as
# multiarch packages keeps the host's own libraries (libc6 and the rest, which
# must then match version for version) untouched. Idempotent, and safe to
# run twice at once: a lock (flock on .deps/.bootstrap-cross.lock) makes a
# second run wait for the first, then find everything in place; each tree is
# unpacked beside its place and moved there whole, so an interrupted run
# leaves no half tree behind.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
mkdir -p "$root/.deps"
exec 9>"$root/.deps/.bootstrap-cross.lock"
if ! flock -n 9; then
  echo "bootstrap-cross: another run holds $root/.deps/.bootstrap-cross.lock; waiting for it"
  flock 9
fi
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"

tools=(
  gcc-arm-linux-gnueabi g++-arm-linux-gnueabi
  gcc-arm-linux-gnueabihf g++-arm-linux-gnueabihf
  gcc-aarch64-linux-gnu g++-aarch64-linux-gnu
  qemu-user googletest
)
# zlib and libpng (the loader); EGL and OpenGL ES 1.1 headers and libraries
# (the EGL backend; KHR/khrplatform.h ships in libgl-dev).
libs=(zlib1g zlib1g-dev libpng16-16 libpng-dev
      libglvnd0 libegl1 libegl-dev libgles1 libgles-dev libgl-dev)
declare -A triple=([armel]=arm-linux-gnueabi [armhf]=arm-linux-gnueabihf [arm64]=aarch64-linux-gnu)

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }

missing=()
for p in "${tools[@]}"; do installed "$p" || missing+=("$p"); done
if [ "${#missing[@]}" -gt 0 ]; then
  echo "bootstrap-cross: installing ${missing[*]}"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

updated=0
for a in armel armhf arm64; do
  dest="$root/.deps/${triple[$a]}"
  [ -f "$dest/.complete" ] && [ "$(cat "$dest/.complete")" = "${libs[*]}" ] && continue
  if ! dpkg --print-foreign-architectures | grep -qx "$a"; then
    $sudo dpkg --add-architecture "$a"
    updated=0
  fi
  if [ "$updated" = 0 ]; then
    $sudo apt-get update -qq
    updated=1
  fi
  echo "bootstrap-cross: unpacking ${libs[*]} for $a into $dest"
  tmp="$(mktemp -d)"
  (cd "$tmp" && apt-get download $(printf "%s:$a " "${libs[@]}") >/dev/null 2>&1) ||
    { echo "bootstrap-cross: apt-get download failed for $a" >&2; exit 1; }
  rm -rf "$dest.partial"
  mkdir -p "$dest.partial"
  for deb in "$tmp"/*.deb; do dpkg-deb -x "$deb" "$dest.partial"; done
  rm -rf "$tmp"
  # Absolute symlinks (libz.so -> /lib/...) must point inside the tree (at
  # its final place).
  find "$dest.partial" -type l | while read -r link; do
    target="$(readlink "$link")"
    case "$target" in /*) ln -sfn "$dest$target" "$link" ;; esac
  done
  echo "${libs[*]}" > "$dest.partial/.complete"
  rm -rf "$dest"
  mv "$dest.partial" "$dest"
done

#!/usr/bin/env bash
# Footprint report: per target, the stripped size (text/data/bss) of the core
# library and of the JNI library, and the heap bytes per object and per
# keyframe from tests/footprint/heap_footprint (run under qemu-user for ARM).
# Usage: scripts/footprint.sh [native|armv5te|armhf|aarch64 ...]  (default: all)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/bootstrap.sh"
"$root/scripts/bootstrap-cross.sh"

targets=("$@")
[ "${#targets[@]}" -gt 0 ] || targets=(native armv5te armhf aarch64)

for target in "${targets[@]}"; do
  case "$target" in
    native)  tc="";                                   triple="";                    jni=ON ;;
    armv5te) tc="arm-linux-gnueabi-xscale.cmake";     triple="arm-linux-gnueabi";   jni=ON ;;
    armhf)   tc="arm-linux-gnueabihf.cmake";          triple="arm-linux-gnueabihf"; jni=ON ;;
    aarch64) tc="aarch64-linux-gnu.cmake";            triple="aarch64-linux-gnu";   jni=ON ;;
    *) echo "unknown target $target" >&2; exit 2 ;;
  esac
  build="$root/build-footprint-$target"
  args=(-DCMAKE_BUILD_TYPE=MinSizeRel -DM3G_BUILD_BENCH=OFF -DM3G_BUILD_JNI=$jni)
  [ -z "$tc" ] || args+=(-DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/$tc")
  cmake -S "$root" -B "$build" -G Ninja "${args[@]}" >/dev/null
  cmake --build "$build" --target m3g heap_footprint $([ "$jni" = ON ] && echo m3gjni) >/dev/null
  prefix="${triple:+$triple-}"
  echo "== $target (MinSizeRel, stripped) =="
  for lib in "$build/libm3g.so" "$build/libm3gjni.so"; do
    [ -f "$lib" ] || continue
    "${prefix}strip" -o "$build/$(basename "$lib").stripped" "$lib"
    "${prefix}size" "$build/$(basename "$lib").stripped" | sed "s|$build/||"
  done
  if [ -z "$triple" ]; then
    "$build/tests/footprint/heap_footprint"
  else
    qemu="qemu-${triple%%-*}"; [ "$qemu" = qemu-aarch64 ] || qemu=qemu-arm
    libs="$root/.deps/$triple/lib/$triple:$root/.deps/$triple/usr/lib/$triple"
    "$qemu" -L "/usr/$triple" -E LD_LIBRARY_PATH="$libs" "$build/tests/footprint/heap_footprint"
  fi
  echo
done

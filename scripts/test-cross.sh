#!/usr/bin/env bash
# Cross-builds the core, the JNI library and the C test suite for an ARM
# target and runs the suite under qemu-user (CMAKE_CROSSCOMPILING_EMULATOR),
# with the same expected values as on the host.
# Usage: scripts/test-cross.sh armv5te|armv5te-thumb|armhf|aarch64
# armv5te-thumb is the small-device build whose size scripts/footprint.sh
# reports: ARMv5TE in Thumb code, MinSizeRel.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
target="${1:?usage: test-cross.sh armv5te|armv5te-thumb|armhf|aarch64}"
extra=()
case "$target" in
  armv5te) tc=arm-linux-gnueabi-xscale.cmake ;;
  armv5te-thumb)
    tc=arm-linux-gnueabi-xscale.cmake
    # CFLAGS come before the toolchain's flags on a folder's first configure
    export CFLAGS="-mthumb ${CFLAGS:-}" CXXFLAGS="-mthumb ${CXXFLAGS:-}"
    extra=(-DCMAKE_BUILD_TYPE=MinSizeRel) ;;
  armhf)   tc=arm-linux-gnueabihf.cmake ;;
  aarch64) tc=aarch64-linux-gnu.cmake ;;
  *) echo "unknown target $target" >&2; exit 2 ;;
esac
"$root/scripts/bootstrap.sh"
"$root/scripts/bootstrap-cross.sh"
build="${M3G_BUILD_DIR:-$root/build-$target}"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/$tc" \
  -DM3G_BUILD_JNI=ON -DM3G_BUILD_BENCH=ON ${extra[@]+"${extra[@]}"} >/dev/null
cmake --build "$build"
ctest --test-dir "$build" --output-on-failure -j2

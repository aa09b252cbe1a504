#!/usr/bin/env bash
# Builds m3g.jar with the JNI library of the host and of each cross target,
# each under its own folder (native/linux-x86_64, linux-armel, linux-armhf,
# linux-aarch64; the folder is read from the library's ELF header):
#   scripts/jar-all.sh [armv5te|armhf|aarch64 ...]   (default: all three)
# Cross libraries are built in build-<target> (the folders scripts/test-cross.sh
# uses, configured the same way), only their m3gjni target. The host build is
# build/ (or $M3G_BUILD_DIR), reconfigured with M3G_JAR_EXTRA_JNI. Then
# `mvn -B install` packs the same native tree into the Maven jar.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(armv5te armhf aarch64)
"$root/scripts/bootstrap.sh"
"$root/scripts/bootstrap-cross.sh"
extra=()
for target in "${targets[@]}"; do
  case "$target" in
    armv5te) tc=arm-linux-gnueabi-xscale.cmake ;;
    armhf)   tc=arm-linux-gnueabihf.cmake ;;
    aarch64) tc=aarch64-linux-gnu.cmake ;;
    *) echo "jar-all.sh: unknown target $target (armv5te, armhf, aarch64)" >&2; exit 2 ;;
  esac
  dir="$root/build-$target"
  cmake -S "$root" -B "$dir" -G Ninja -DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/$tc" \
    -DM3G_BUILD_JNI=ON -DM3G_BUILD_BENCH=ON >/dev/null
  cmake --build "$dir" --target m3gjni
  extra+=("$dir")
done
build="${M3G_BUILD_DIR:-$root/build}"
list="$(IFS=';'; echo "${extra[*]}")"
cmake -S "$root" -B "$build" -G Ninja "-DM3G_JAR_EXTRA_JNI=$list" >/dev/null
cmake --build "$build" --target m3g_jar
echo "$build/m3g.jar:"
"${JAVA_HOME:+$JAVA_HOME/bin/}jar" tf "$build/m3g.jar" | grep '^native/.*\.so$'

#!/usr/bin/env bash
# Footprint report, per target:
#  - the stripped text size of libm3g.so (MinSizeRel: -Os) for each feature
#    set a device might build (CMakeLists.txt's M3G_WITH_* options), as a
#    table, with the goals of issue 15 beside it;
#  - for the full library: text/data/bss of libm3g.so and libm3gjni.so, and
#    the heap bytes per object and per keyframe from
#    tests/footprint/heap_footprint (run under qemu-user for ARM).
# Usage: scripts/footprint.sh [native|armv5te|armhf|aarch64 ...]  (default: native armv5te)
# Set M3G_FOOTPRINT_FLAGS to try other compile flags on every set (e.g.
# "-ffunction-sections -fdata-sections").
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/bootstrap.sh"
"$root/scripts/bootstrap-cross.sh"

targets=("$@")
[ "${#targets[@]}" -gt 0 ] || targets=(native armv5te)

# name | options (on top of every feature off)
off=(-DM3G_WITH_LOADER=OFF -DM3G_WITH_PNG=OFF -DM3G_WITH_WRITER=OFF -DM3G_WITH_RENDER=OFF
     -DM3G_WITH_EGL=OFF -DM3G_WITH_OSMESA=OFF -DM3G_WITH_GLTF=OFF)
sets=(
  "anim+scene|"
  "anim+scene+loader|-DM3G_WITH_LOADER=ON"
  "anim+scene+loader+png|-DM3G_WITH_LOADER=ON -DM3G_WITH_PNG=ON"
  "anim+scene+loader+egl|-DM3G_WITH_LOADER=ON -DM3G_WITH_RENDER=ON -DM3G_WITH_EGL=ON"
  "anim+scene+loader+png+egl|-DM3G_WITH_LOADER=ON -DM3G_WITH_PNG=ON -DM3G_WITH_RENDER=ON -DM3G_WITH_EGL=ON"
  "+writer (target's defaults: full)|DEFAULTS"
)
# issue 15's goals on ARMv5TE, bytes (1 KB = 1024)
goal() {
  case "$1" in
    anim+scene+loader) echo "<= 102400" ;;
    anim+scene+loader+egl) echo "<= 115712" ;;
    *) echo "" ;;
  esac
}

text_of() { # stripped text of a shared library
  local prefix="$1" lib="$2"
  "${prefix}strip" -o "$lib.stripped" "$lib"
  "${prefix}size" "$lib.stripped" | awk 'NR == 2 { print $1 }'
}

declare -A table
for target in "${targets[@]}"; do
  case "$target" in
    native)  tc="";                               triple="" ;;
    armv5te) tc="arm-linux-gnueabi-xscale.cmake"; triple="arm-linux-gnueabi" ;;
    armhf)   tc="arm-linux-gnueabihf.cmake";      triple="arm-linux-gnueabihf" ;;
    aarch64) tc="aarch64-linux-gnu.cmake";        triple="aarch64-linux-gnu" ;;
    *) echo "unknown target $target" >&2; exit 2 ;;
  esac
  prefix="${triple:+$triple-}"
  common=(-G Ninja -DCMAKE_BUILD_TYPE=MinSizeRel -DM3G_BUILD_BENCH=OFF -DM3G_BUILD_TOOLS=OFF)
  [ -z "$tc" ] || common+=(-DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/$tc")
  [ -z "${M3G_FOOTPRINT_FLAGS:-}" ] || common+=("-DCMAKE_C_FLAGS=${M3G_FOOTPRINT_FLAGS}"
                                                "-DCMAKE_CXX_FLAGS=${M3G_FOOTPRINT_FLAGS}")
  i=0
  for s in "${sets[@]}"; do
    name="${s%%|*}"
    opts="${s#*|}"
    build="$root/build-footprint-$target-$i"
    if [ "$opts" = DEFAULTS ]; then
      # the full library: also the JNI library and the heap figures
      cmake -S "$root" -B "$build" "${common[@]}" -DM3G_BUILD_JNI=ON -DM3G_BUILD_TESTS=ON >/dev/null
      cmake --build "$build" --target m3g m3gjni heap_footprint >/dev/null
      full="$build"
    else
      # shellcheck disable=SC2086 # opts is a list of -D options
      cmake -S "$root" -B "$build" "${common[@]}" -DM3G_BUILD_JNI=OFF -DM3G_BUILD_TESTS=OFF \
        "${off[@]}" $opts >/dev/null
      cmake --build "$build" --target m3g >/dev/null
    fi
    table["$target|$i"]="$(text_of "$prefix" "$build/libm3g.so")"
    i=$((i + 1))
  done

  echo "== $target: the full library (MinSizeRel, stripped) =="
  for lib in "$full/libm3g.so" "$full/libm3gjni.so"; do
    text_of "$prefix" "$lib" >/dev/null
    "${prefix}size" "$lib.stripped" | sed "s|$full/||"
  done
  if [ -z "$triple" ]; then
    "$full/tests/footprint/heap_footprint"
  else
    qemu="qemu-${triple%%-*}"; [ "$qemu" = qemu-aarch64 ] || qemu=qemu-arm
    libs="$root/.deps/$triple/lib/$triple:$root/.deps/$triple/usr/lib/$triple"
    "$qemu" -L "/usr/$triple" -E LD_LIBRARY_PATH="$libs" "$full/tests/footprint/heap_footprint"
  fi
  echo
done

echo "== libm3g.so stripped text per feature set (MinSizeRel, bytes; KB = 1024) =="
printf "| feature set |"
for target in "${targets[@]}"; do printf " %s |" "$target"; done
printf " goal (ARMv5TE) |\n|---|"
for target in "${targets[@]}"; do printf -- "---:|"; done
printf -- "---|\n"
i=0
for s in "${sets[@]}"; do
  name="${s%%|*}"
  printf "| %s |" "$name"
  for target in "${targets[@]}"; do
    t="${table["$target|$i"]}"
    printf " %s (%d.%d KB) |" "$t" $((t / 1024)) $(((t % 1024) * 10 / 1024))
  done
  printf " %s |\n" "$(goal "$name")"
  i=$((i + 1))
done

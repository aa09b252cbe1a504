#!/usr/bin/env bash
# Footprint report, per target:
#  - for each feature set a device might build (CMakeLists.txt's M3G_WITH_*
#    options), MinSizeRel (-Os), as a table with the goals of issue 15 beside
#    it: the stripped text (code + read-only data, `size`) of libm3g.so, and
#    of libm3g.a's objects (what a static link into a VM adds at most: no
#    dynamic symbol tables, no libgcc soft-float routines);
#  - for the full library: text/data/bss of libm3g.so and libm3gjni.so, and
#    the heap bytes per object and per keyframe from
#    tests/footprint/heap_footprint (run under qemu-user for ARM).
# Usage: scripts/footprint.sh [native|armv5te|armv5te-thumb|armhf|aarch64 ...]
#        (default: native armv5te armv5te-thumb; armv5te-thumb is ARMv5TE with -mthumb)
# Set M3G_FOOTPRINT_FLAGS to try other compile flags on every set (e.g.
# "-ffunction-sections -fdata-sections").
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
"$root/scripts/bootstrap.sh"
"$root/scripts/bootstrap-cross.sh"

targets=("$@")
[ "${#targets[@]}" -gt 0 ] || targets=(native armv5te armv5te-thumb)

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
# issue 15's goals on ARMv5TE, KB
goal() {
  case "$1" in
    anim+scene+loader) echo "<= 100" ;;
    anim+scene+loader+egl) echo "<= 113" ;;
    *) echo "" ;;
  esac
}

text_of() { # stripped text of a shared library
  local prefix="$1" lib="$2"
  "${prefix}strip" -o "$lib.stripped" "$lib"
  "${prefix}size" "$lib.stripped" | awk 'NR == 2 { print $1 }'
}
archive_text() { # text of every object in a static library
  "${1}size" -t "$2" | awk 'END { print $1 }'
}
kb() { printf "%d.%d" $(($1 / 1024)) $((($1 % 1024) * 10 / 1024)); }

declare -A table archive
for target in "${targets[@]}"; do
  case "$target" in
    native)  tc="";                               triple="" ;;
    armv5te|armv5te-thumb) tc="arm-linux-gnueabi-xscale.cmake"; triple="arm-linux-gnueabi" ;;
    armhf)   tc="arm-linux-gnueabihf.cmake";      triple="arm-linux-gnueabihf" ;;
    aarch64) tc="aarch64-linux-gnu.cmake";        triple="aarch64-linux-gnu" ;;
    *) echo "unknown target $target" >&2; exit 2 ;;
  esac
  prefix="${triple:+$triple-}"
  common=(-G Ninja -DCMAKE_BUILD_TYPE=MinSizeRel -DM3G_BUILD_BENCH=OFF -DM3G_BUILD_TOOLS=OFF)
  [ -z "$tc" ] || common+=(-DCMAKE_TOOLCHAIN_FILE="$root/cmake/toolchains/$tc")
  # extra flags through CFLAGS/CXXFLAGS, which CMake puts before the
  # toolchain's own on the first configure of a build folder
  flags="${M3G_FOOTPRINT_FLAGS:-}"
  [ "$target" != armv5te-thumb ] || flags="-mthumb $flags"
  tag="$target"
  [ -z "${M3G_FOOTPRINT_FLAGS:-}" ] || tag="$target-$(printf "%s" "$flags" | md5sum | cut -c1-8)"
  i=0
  for s in "${sets[@]}"; do
    name="${s%%|*}"
    opts="${s#*|}"
    build="$root/build-footprint-$tag-$i"
    if [ "$opts" = DEFAULTS ]; then
      # the full library: also the JNI library and the heap figures
      CFLAGS="$flags" CXXFLAGS="$flags" cmake -S "$root" -B "$build" "${common[@]}" \
        -DM3G_BUILD_JNI=ON -DM3G_BUILD_TESTS=ON >/dev/null
      cmake --build "$build" --target m3g m3g_static m3gjni heap_footprint >/dev/null
      full="$build"
    else
      # shellcheck disable=SC2086 # opts is a list of -D options
      CFLAGS="$flags" CXXFLAGS="$flags" cmake -S "$root" -B "$build" "${common[@]}" \
        -DM3G_BUILD_JNI=OFF -DM3G_BUILD_TESTS=OFF "${off[@]}" $opts >/dev/null
      cmake --build "$build" --target m3g m3g_static >/dev/null
    fi
    table["$target|$i"]="$(text_of "$prefix" "$build/libm3g.so")"
    archive["$target|$i"]="$(archive_text "$prefix" "$build/libm3g.a")"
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

echo "== stripped text per feature set, MinSizeRel, KB (1024 bytes): libm3g.so / libm3g.a's objects =="
[ -z "${M3G_FOOTPRINT_FLAGS:-}" ] || echo "(with ${M3G_FOOTPRINT_FLAGS})"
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
    printf " %s / %s |" "$(kb "${table["$target|$i"]}")" "$(kb "${archive["$target|$i"]}")"
  done
  printf " %s |\n" "$(goal "$name")"
  i=$((i + 1))
done

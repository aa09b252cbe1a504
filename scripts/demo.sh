#!/usr/bin/env bash
# The main job: install what is missing, build, run the animation demo.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${M3G_BUILD_DIR:-$root/build}"
M3G_BUILD_DIR="$build" "$root/scripts/build.sh"
java -jar "$build/m3g-demo.jar"
# Real files (tests/data/m3g/NOTICE.md) rendered with Graphics3D on the
# default backend (OSMesa): an animated one through the Java API, frames as
# PNGs; a skinned, textured one through the C API (tools/m3g-render).
java -cp "$build/m3g-demo.jar" RenderDemo "$root/tests/data/m3g/robot.m3g" "$build/robot" 3
"$build/tools/m3g-render" "$root/tests/data/m3g/kitune-miko.m3g" "$build/kitune-miko.png" \
  --size 320x320 --time 0

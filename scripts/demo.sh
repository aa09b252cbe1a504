#!/usr/bin/env bash
# The main job: install what is missing, build what the demo runs (the demo
# jar with m3g.jar and its JNI library, and m3g-render; not the tests and
# benchmarks that scripts/build.sh builds), run the animation demo.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${M3G_BUILD_DIR:-$root/build}"
"$root/scripts/bootstrap.sh"
cmake -S "$root" -B "$build" -G Ninja "$@" >/dev/null
cmake --build "$build" --target m3g_demo m3g-render
java -jar "$build/m3g-demo.jar"
# Real files (tests/data/m3g/NOTICE.md) rendered with Graphics3D on the
# default backend: an animated one through the Java API, frames as PNGs; a
# skinned, textured one through the C API (tools/m3g-render), a still and
# (when the tools have GIF output) an animated GIF of its first second.
java -cp "$build/m3g-demo.jar" RenderDemo "$root/tests/data/m3g/robot.m3g" "$build/robot" 3
"$build/tools/m3g-render" "$root/tests/data/m3g/kitune-miko.m3g" "$build/kitune-miko.png" \
  --size 320x320 --time 0
rc=0
"$build/tools/m3g-render" "$root/tests/data/m3g/test.m3g" "$build/test-anim.gif" \
  --size 160x120 --frames 0:1000:50 >"$build/test-anim.log" || rc=$?
case "$rc" in
  0) tail -n 1 "$build/test-anim.log" ;;
  2) echo "demo: no animated GIF: m3g-render was built without giflib (libgif-dev)" ;;
  *) cat "$build/test-anim.log"; exit "$rc" ;;
esac

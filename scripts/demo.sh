#!/usr/bin/env bash
# The main job: install what is missing, build, run the animation demo.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${M3G_BUILD_DIR:-$root/build}"
M3G_BUILD_DIR="$build" "$root/scripts/build.sh"
java -jar "$build/m3g-demo.jar"

#!/usr/bin/env bash
# Every test: install what is missing, build, run the C and Java suites.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${M3G_BUILD_DIR:-$root/build}"
M3G_BUILD_DIR="$build" "$root/scripts/build.sh"
# Both rendering backends are installed by bootstrap.sh: their tests must
# run here, not skip (a cross build under qemu has no GL driver and skips).
export M3G_REQUIRE_BACKENDS="${M3G_REQUIRE_BACKENDS:-osmesa,egl}"
ctest --test-dir "$build" --output-on-failure -j2

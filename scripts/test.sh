#!/usr/bin/env bash
# Every test: install what is missing, build, run the C and Java suites.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${M3G_BUILD_DIR:-$root/build}"
M3G_BUILD_DIR="$build" "$root/scripts/build.sh"
ctest --test-dir "$build" --output-on-failure -j2

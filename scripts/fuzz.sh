#!/usr/bin/env bash
# Runs the loader's libFuzzer target under ASan + UBSan for a while (default
# 60 s), seeded with the real files in tests/data/m3g. Installs Debian's clang
# and its libFuzzer runtime when missing. A crash leaves its input in the
# corpus folder's parent (crash-*); turn it into a regression test in
# tests/c/test_loader.cpp.
# Usage: scripts/fuzz.sh [seconds]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds="${1:-60}"
"$root/scripts/bootstrap.sh"
pkgs=()
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || pkgs+=("$p")
done
if [ "${#pkgs[@]}" -gt 0 ]; then
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${pkgs[@]}" >/dev/null
fi
build="${M3G_BUILD_DIR:-$root/build-fuzz}"
CC=clang CXX=clang++ cmake -S "$root" -B "$build" -G Ninja -DM3G_FUZZ=ON -DM3G_SANITIZE=ON \
  -DM3G_BUILD_JNI=OFF -DM3G_BUILD_TESTS=OFF -DM3G_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=Debug >/dev/null
cmake --build "$build" --target fuzz_loader
mkdir -p "$build/corpus"
cd "$build"
./tests/fuzz/fuzz_loader -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=8192 \
  -print_final_stats=1 corpus "$root/tests/data/m3g"

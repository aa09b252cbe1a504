#!/usr/bin/env bash
# Runs the libFuzzer targets under ASan + UBSan for a while (default 60 s in
# all: half for the .m3g loader, half for the glTF importer when it is
# built). The loader's is seeded with the real files in tests/data/m3g and with the writer's
# output of every class (tests/fuzz/make_seeds, written afresh each run), with
# the structure-aware mutator (tests/fuzz/m3g_mutator.c) and the dictionary
# tests/fuzz/m3g.dict. The fuzz build's loader takes wrong checksums and
# TotalFileSize. Installs Debian's clang and its libFuzzer runtime when
# missing. A crash leaves its input in the build folder (crash-*); turn it
# into a regression test in tests/c/test_loader.cpp (fix_checksums there
# first if the input's checksums are wrong). The last line printed is the
# coverage reached (edges). The importer's (tests/fuzz/fuzz_gltf.c) is seeded
# with the .gltf test files and GLBs packed from them (make_glb), with the
# dictionary tests/fuzz/gltf.dict; its crash inputs are crash-* in
# build-fuzz/gltf/; turn one into a regression test of the importer.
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
cmake --build "$build" --target fuzz_loader make_seeds
gltf=0
if grep -q '^build fuzz_gltf:' "$build/build.ninja"; then # configured with the importer
  cmake --build "$build" --target fuzz_gltf make_glb
  gltf=1
fi
each=$seconds
[ "$gltf" -eq 0 ] || each=$(( (seconds + 1) / 2 ))
mkdir -p "$build/corpus"
rm -rf "$build/seeds"
mkdir -p "$build/seeds"
cd "$build"
./tests/fuzz/make_seeds seeds
./tests/fuzz/fuzz_loader -max_total_time="$each" -max_len=65536 -rss_limit_mb=8192 \
  -dict="$root/tests/fuzz/m3g.dict" -print_final_stats=1 corpus seeds "$root/tests/data/m3g" \
  2>&1 | tee fuzz.log
grep -E '^#[0-9]+[[:space:]]+DONE' fuzz.log | tail -1 | sed -E 's/.*(cov: [0-9]+ ft: [0-9]+).*/fuzz: loader coverage \1 (edges, features)/'
[ "$gltf" -eq 1 ] || exit 0

# glTF: the test files as they are, and each packed into a GLB (with its one
# external buffer as the BIN chunk where it has one)
mkdir -p "$build/gltf/corpus"
rm -rf "$build/gltf/seeds"
mkdir -p "$build/gltf/seeds"
cd "$build/gltf"
n=0
while IFS= read -r f; do
  n=$((n + 1))
  cp "$f" "seeds/$n.gltf"
  "$build/tests/fuzz/make_glb" "$f" "seeds/$n.glb" 2>/dev/null || true
done < <(find "$root/tests/data/gltf" -name '*.gltf' | sort)
cube="$root/tests/data/gltf/khronos/AnimatedMorphCube/glTF"
"$build/tests/fuzz/make_glb" "$cube/AnimatedMorphCube.gltf" seeds/cube-bin.glb \
  "$cube/AnimatedMorphCube.bin"
"$build/tests/fuzz/fuzz_gltf" -max_total_time="$each" -max_len=65536 -rss_limit_mb=8192 \
  -dict="$root/tests/fuzz/gltf.dict" -print_final_stats=1 corpus seeds \
  2>&1 | tee fuzz.log
grep -E '^#[0-9]+[[:space:]]+DONE' fuzz.log | tail -1 | sed -E 's/.*(cov: [0-9]+ ft: [0-9]+).*/fuzz: glTF importer coverage \1 (edges, features)/'

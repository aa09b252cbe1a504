#!/bin/sh
# bench/run.sh - Release build in build-bench/ (or $M3G_BENCH_BUILD_DIR), then
# every benchmark: bench_animate, bench_sequence, bench_deform, bench_load, bench_gltf,
# bench_deep, bench_render and, when the jar is built, the Java AnimateBench. Arguments
# go to every benchmark (e.g. --quick, --cell-ms=100, --runs=7). Prints
# figures only; never fails on speed.
# About 1.5 minutes on a 2-core machine (build included; 3 x ~16 s of figures, ~30 s of
# bench_render).
set -eu

root=$(cd "$(dirname "$0")/.." && pwd)
build=${M3G_BENCH_BUILD_DIR:-$root/build-bench}
jobs=$(nproc 2>/dev/null || echo 2)
mkdir -p "$build"
log=$build/bench-run

# CMake's FindJNI may miss the JDK behind /usr/bin/javac; point it there.
if [ -z "${JAVA_HOME:-}" ] && command -v javac >/dev/null 2>&1; then
    JAVA_HOME=$(dirname "$(dirname "$(readlink -f "$(command -v javac)")")")
    export JAVA_HOME
fi

echo "== configure ($build, Release)"
if ! cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DM3G_BUILD_TESTS=OFF \
        -DM3G_BUILD_BENCH=ON -DM3G_BUILD_JNI=ON >"$log.configure.log" 2>&1; then
    # The JNI/jar part may not configure on this machine: benchmark the C core alone.
    echo "   configure failed (see $log.configure.log); retrying without JNI"
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DM3G_BUILD_TESTS=OFF \
        -DM3G_BUILD_BENCH=ON -DM3G_BUILD_JNI=OFF >"$log.configure.log" 2>&1 || {
        cat "$log.configure.log"; exit 1; }
fi

echo "== build"
cmake --build "$build" -j "$jobs" --target bench_animate bench_sequence bench_deform bench_load bench_render bench_deep >"$log.build.log" 2>&1 || {
    tail -40 "$log.build.log"; exit 1; }
# bench_gltf exists only when the glTF importer is built (M3G_WITH_GLTF).
cmake --build "$build" -j "$jobs" --target bench_gltf >>"$log.build.log" 2>&1 || true
java_ok=0
if cmake --build "$build" -j "$jobs" --target m3g_bench_java >>"$log.build.log" 2>&1; then
    java_ok=1
else
    echo "   (no Java benchmark: target m3g_bench_java missing or failed, see $log.build.log)"
fi

# A benchmark exits non-zero only on a core error, a wrong value or a leak;
# the others still run.
status=0
echo
"$build/bench/bench_animate" "$@" || status=1
echo
"$build/bench/bench_sequence" "$@" || status=1
echo
"$build/bench/bench_deform" "$@" || status=1
echo
"$build/bench/bench_load" "$@" || status=1
if [ -x "$build/bench/bench_gltf" ]; then
    echo
    "$build/bench/bench_gltf" "$@" || status=1
fi
echo
"$build/bench/bench_render" "$@" || status=1
echo
"$build/bench/bench_deep" "$@" || status=1

if [ "$java_ok" = 1 ] && [ -f "$build/bench/AnimateBench.jar" ] && [ -f "$build/m3g.jar" ]; then
    echo
    java -cp "$build/m3g.jar:$build/bench/AnimateBench.jar" AnimateBench "$@" || status=1
fi
exit $status

# Benchmarks: print figures, never fail on speed, not registered as tests.
# Run them all with bench/run.sh (Release build in build-bench/).

# The clip generator, usable on its own by an outside harness that links
# libm3g.a: public C API only.
add_library(m3g_bench_clip STATIC m3g_bench_clip.c)
target_include_directories(m3g_bench_clip PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(m3g_bench_clip PUBLIC m3g_static)

foreach(b bench_animate bench_sequence bench_deform)
  add_executable(${b} ${b}.c)
  target_link_libraries(${b} PRIVATE m3g_bench_clip)
endforeach()

# Load speed over the real files in tests/data/m3g.
add_executable(bench_load bench_load.c)
target_link_libraries(bench_load PRIVATE m3g_static)
target_compile_definitions(bench_load PRIVATE
  M3G_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/m3g")

# glTF import speed (parse vs mapping) and memory over tests/data/gltf and a
# synthetic GLB; C++ for its counting operator new (tinygltf's heap).
if(M3G_WITH_GLTF)
  add_executable(bench_gltf bench_gltf.cpp)
  target_link_libraries(bench_gltf PRIVATE m3g_static)
  target_compile_definitions(bench_gltf PRIVATE
    M3G_BENCH_GLTF_DIR="${PROJECT_SOURCE_DIR}/tests/data/gltf")
endif()

# Deep Group chains: build (top-down and bottom-up), animate, find,
# duplicate, destroy at 100,000 and 1,000,000 levels.
add_executable(bench_deep bench_deep.c)
target_link_libraries(bench_deep PRIVATE m3g_static)

# Graphics3D frame cost on each backend that starts (OSMesa, EGL), over the
# same real files, and the per-draw overhead on N unlit quads.
add_executable(bench_render bench_render.c)
target_link_libraries(bench_render PRIVATE m3g_static)
# the emitter's GL call counters (gl_counters.h, internal: in libm3g.a only)
target_include_directories(bench_render PRIVATE ${PROJECT_SOURCE_DIR}/native/render)
target_compile_definitions(bench_render PRIVATE
  M3G_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/m3g")

# Java: AnimateBench.jar next to the executables, against m3g.jar.
if(TARGET m3g_jar)
  find_package(Java 1.8 COMPONENTS Development)
  if(Java_FOUND)
    include(UseJava)
    get_target_property(M3G_BENCH_M3G_JAR m3g_jar JAR_FILE)
    if(NOT M3G_BENCH_M3G_JAR)
      set(M3G_BENCH_M3G_JAR ${PROJECT_BINARY_DIR}/m3g.jar)
    endif()
    set(CMAKE_JAVA_COMPILE_FLAGS --release 8 -Xlint:-options)
    add_jar(m3g_bench_java
      SOURCES java/AnimateBench.java
      INCLUDE_JARS ${M3G_BENCH_M3G_JAR}
      OUTPUT_NAME AnimateBench
      OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
    add_dependencies(m3g_bench_java m3g_jar)
  else()
    message(STATUS "bench: no Java compiler, AnimateBench not built")
  endif()
endif()

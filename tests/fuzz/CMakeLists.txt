# libFuzzer targets (clang only; configure with -DM3G_FUZZ=ON, best together
# with -DM3G_SANITIZE=ON -DM3G_BUILD_JNI=OFF -DM3G_BUILD_TESTS=OFF); the
# loader then takes wrong checksums and TotalFileSize (see CMakeLists.txt).
# scripts/fuzz.sh builds and runs it:
#   ./tests/fuzz/make_seeds seeds
#   ./tests/fuzz/fuzz_loader -dict=${PROJECT_SOURCE_DIR}/tests/fuzz/m3g.dict -max_len=65536 \
#     corpus seeds ${PROJECT_SOURCE_DIR}/tests/data/m3g
#   ./tests/fuzz/fuzz_gltf -dict=${PROJECT_SOURCE_DIR}/tests/fuzz/gltf.dict -max_len=65536 \
#     corpus-gltf seeds-gltf
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(STATUS "tests/fuzz: libFuzzer needs clang; fuzz targets skipped")
  return()
endif()
# The harness and its structure-aware mutator (m3g_mutator.c).
add_executable(fuzz_loader fuzz_loader.c m3g_mutator.c)
target_compile_options(fuzz_loader PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_loader PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_loader PRIVATE m3g_static ZLIB::ZLIB)
# The writer's output of every class, as corpus seeds.
add_executable(make_seeds make_seeds.c)
target_link_libraries(make_seeds PRIVATE m3g_static)

# The glTF importer's target, seeded with the .gltf test files and GLBs
# packed from them by make_glb (tests/tools/make_glb.c).
# (Coverage feedback from the importer as from every layer: native/CMakeLists.txt.)
if(M3G_WITH_GLTF)
  add_executable(fuzz_gltf fuzz_gltf.c)
  target_compile_options(fuzz_gltf PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_gltf PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_gltf PRIVATE m3g_static)
  set_target_properties(fuzz_gltf PROPERTIES LINKER_LANGUAGE CXX)
  add_executable(make_glb ${PROJECT_SOURCE_DIR}/tests/tools/make_glb.c)
endif()

# libFuzzer targets (clang only; configure with -DM3G_FUZZ=ON, best together
# with -DM3G_SANITIZE=ON -DM3G_BUILD_JNI=OFF). Run:
#   ./tests/fuzz/fuzz_loader -max_len=65536 <corpus dir> ${CMAKE_SOURCE_DIR}/tests/data/m3g
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(STATUS "tests/fuzz: libFuzzer needs clang; fuzz targets skipped")
  return()
endif()
add_executable(fuzz_loader fuzz_loader.c)
target_compile_options(fuzz_loader PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_loader PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_loader PRIVATE m3g_static)

# Cross build for aarch64-linux-gnu (aarch64) with Debian's cross compiler; tests run under
# qemu-user with the cross compiler's sysroot.
#   cmake -S . -B build-aarch64-linux-gnu -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/aarch64-linux-gnu.cmake -DM3G_BUILD_JNI=OFF
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_C_FLAGS_INIT "")
set(CMAKE_CXX_FLAGS_INIT "")
# The target's zlib and libpng, unpacked by scripts/bootstrap-cross.sh.
set(M3G_TARGET_DEPS ${CMAKE_CURRENT_LIST_DIR}/../../.deps/aarch64-linux-gnu)
set(M3G_TARGET_LIBS ${M3G_TARGET_DEPS}/lib/aarch64-linux-gnu:${M3G_TARGET_DEPS}/usr/lib/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu /usr/lib/aarch64-linux-gnu ${M3G_TARGET_DEPS})
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,-rpath-link,${M3G_TARGET_LIBS}")
set(CMAKE_SHARED_LINKER_FLAGS_INIT "-Wl,-rpath-link,${M3G_TARGET_LIBS}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64 -L /usr/aarch64-linux-gnu -E LD_LIBRARY_PATH=${M3G_TARGET_LIBS})

# Cross build for arm-linux-gnueabihf (armv7-a) with Debian's cross compiler; tests run under
# qemu-user with the cross compiler's sysroot.
#   cmake -S . -B build-arm-linux-gnueabihf -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-linux-gnueabihf.cmake -DM3G_BUILD_JNI=OFF
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR armv7-a)
set(CMAKE_C_COMPILER arm-linux-gnueabihf-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabihf-g++)
set(CMAKE_C_FLAGS_INIT "")
set(CMAKE_CXX_FLAGS_INIT "")
# The target's zlib and libpng, unpacked by scripts/bootstrap-cross.sh.
set(M3G_TARGET_DEPS ${CMAKE_CURRENT_LIST_DIR}/../../.deps/arm-linux-gnueabihf)
set(M3G_TARGET_LIBS ${M3G_TARGET_DEPS}/lib/arm-linux-gnueabihf:${M3G_TARGET_DEPS}/usr/lib/arm-linux-gnueabihf)
set(CMAKE_FIND_ROOT_PATH /usr/arm-linux-gnueabihf /usr/lib/arm-linux-gnueabihf ${M3G_TARGET_DEPS})
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,-rpath-link,${M3G_TARGET_LIBS}")
set(CMAKE_SHARED_LINKER_FLAGS_INIT "-Wl,-rpath-link,${M3G_TARGET_LIBS}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-arm -L /usr/arm-linux-gnueabihf -E LD_LIBRARY_PATH=${M3G_TARGET_LIBS})

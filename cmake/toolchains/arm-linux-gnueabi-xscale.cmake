# Cross build for arm-linux-gnueabi (armv5te) with Debian's cross compiler; tests run under
# qemu-user with the cross compiler's sysroot.
#   cmake -S . -B build-arm-linux-gnueabi -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-linux-gnueabi-xscale.cmake -DM3G_BUILD_JNI=OFF
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR armv5te)
set(CMAKE_C_COMPILER arm-linux-gnueabi-gcc)
set(CMAKE_CXX_COMPILER arm-linux-gnueabi-g++)
set(CMAKE_C_FLAGS_INIT "-march=armv5te -mtune=xscale -mfloat-abi=soft")
set(CMAKE_CXX_FLAGS_INIT "-march=armv5te -mtune=xscale -mfloat-abi=soft")
# The target's zlib and libpng, unpacked by scripts/bootstrap-cross.sh.
set(M3G_TARGET_DEPS ${CMAKE_CURRENT_LIST_DIR}/../../.deps/arm-linux-gnueabi)
set(M3G_TARGET_LIBS ${M3G_TARGET_DEPS}/lib/arm-linux-gnueabi:${M3G_TARGET_DEPS}/usr/lib/arm-linux-gnueabi)
set(CMAKE_FIND_ROOT_PATH /usr/arm-linux-gnueabi /usr/lib/arm-linux-gnueabi ${M3G_TARGET_DEPS})
set(CMAKE_EXE_LINKER_FLAGS_INIT "-Wl,-rpath-link,${M3G_TARGET_LIBS}")
set(CMAKE_SHARED_LINKER_FLAGS_INIT "-Wl,-rpath-link,${M3G_TARGET_LIBS}")
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-arm -L /usr/arm-linux-gnueabi -E LD_LIBRARY_PATH=${M3G_TARGET_LIBS})

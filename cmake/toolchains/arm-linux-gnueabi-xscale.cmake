# ARMv5TE, XScale tuning, soft float: Debian's arm-linux-gnueabi cross compiler; tests run under qemu-arm.
#   cmake -S . -B build-arm-linux-gnueabi -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-linux-gnueabi-xscale.cmake
set(M3G_CROSS_TRIPLE arm-linux-gnueabi)
set(M3G_CROSS_PROCESSOR armv5te)
set(M3G_CROSS_FLAGS "-march=armv5te -mtune=xscale -mfloat-abi=soft")
set(M3G_CROSS_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)

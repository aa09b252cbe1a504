# ARMv7, hard float: Debian's arm-linux-gnueabihf cross compiler; tests run under qemu-arm.
#   cmake -S . -B build-arm-linux-gnueabihf -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-linux-gnueabihf.cmake
set(M3G_CROSS_TRIPLE arm-linux-gnueabihf)
set(M3G_CROSS_PROCESSOR armv7-a)
set(M3G_CROSS_FLAGS "")
set(M3G_CROSS_QEMU qemu-arm)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)

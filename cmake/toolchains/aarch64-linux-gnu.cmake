# ARMv8, 64-bit: Debian's aarch64-linux-gnu cross compiler; tests run under qemu-aarch64.
#   cmake -S . -B build-aarch64-linux-gnu -DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/aarch64-linux-gnu.cmake
set(M3G_CROSS_TRIPLE aarch64-linux-gnu)
set(M3G_CROSS_PROCESSOR aarch64)
set(M3G_CROSS_FLAGS "")
set(M3G_CROSS_QEMU qemu-aarch64)
include(${CMAKE_CURRENT_LIST_DIR}/linux-cross.cmake)

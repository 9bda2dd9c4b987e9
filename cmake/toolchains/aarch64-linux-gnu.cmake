# Cross build for 64-bit ARM boards (arm64: Raspberry Pi 4/5, i.MX 8, RK3588) with Debian's
# cross compiler and multiarch libraries; tests run under qemu-aarch64-static:
#
#   scripts/deps.sh --cross arm64
#   cmake -S . -B build-arm64 --toolchain cmake/toolchains/aarch64-linux-gnu.cmake \
#         -DSTRIPVIEW_WITH_X11=OFF -DSTRIPVIEW_WITH_WAYLAND=OFF
set(STRIPVIEW_CROSS_TRIPLET aarch64-linux-gnu)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(STRIPVIEW_CROSS_QEMU qemu-aarch64-static)
# qemu-aarch64 7.2 without a reserved guest address space places the guest's mappings far
# apart (no binfmt, no -R: anywhere in 47 bits), and Mesa 22.3's llvmpipe (LLVM 15 MCJIT)
# reaches its shaders' constants from their code by ADRP, which spans only +-4 GiB: the
# ES 3 fragment shaders of the MSAA renders then loaded from an unmapped page and crashed
# (RenderImages.EveryBatchingVariantGivesTheSameImage.es3, CpuAndGpuDeformAgree.es3; softpipe
# or -R pass). 4 GiB of guest address space keeps every JIT mapping within ADRP's reach.
# An emulation matter only: on a board the kernel maps them next to each other.
set(STRIPVIEW_CROSS_QEMU_ARGS -R 0x100000000)
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)

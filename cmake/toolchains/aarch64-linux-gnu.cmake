# Cross build for 64-bit ARM boards (arm64: Raspberry Pi 4/5, i.MX 8, RK3588) with Debian's
# cross compiler and multiarch libraries; tests run under qemu-aarch64-static:
#
#   scripts/deps.sh --cross arm64
#   cmake -S . -B build-arm64 --toolchain cmake/toolchains/aarch64-linux-gnu.cmake \
#         -DSTRIPVIEW_WITH_X11=OFF -DSTRIPVIEW_WITH_WAYLAND=OFF
set(STRIPVIEW_CROSS_TRIPLET aarch64-linux-gnu)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(STRIPVIEW_CROSS_QEMU qemu-aarch64-static)
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)

# Cross build for 32-bit ARM boards (armhf, ARMv7 + VFPv3-D16: older Raspberry Pis, i.MX 6,
# boards with GLES2-only GPUs) with Debian's cross compiler and multiarch libraries; tests run
# under qemu-arm-static:
#
#   scripts/deps.sh --cross armhf
#   cmake -S . -B build-armhf --toolchain cmake/toolchains/arm-linux-gnueabihf.cmake \
#         -DSTRIPVIEW_WITH_X11=OFF -DSTRIPVIEW_WITH_WAYLAND=OFF
set(STRIPVIEW_CROSS_TRIPLET arm-linux-gnueabihf)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(STRIPVIEW_CROSS_QEMU qemu-arm-static)
include(${CMAKE_CURRENT_LIST_DIR}/debian-multiarch.cmake)

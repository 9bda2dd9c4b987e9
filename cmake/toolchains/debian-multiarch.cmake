# The part of the cross toolchain files that is the same for every Debian target: included by
# aarch64-linux-gnu.cmake and arm-linux-gnueabihf.cmake after they set STRIPVIEW_CROSS_TRIPLET,
# CMAKE_SYSTEM_PROCESSOR and STRIPVIEW_CROSS_QEMU.
#
# Debian cross builds use multiarch, not a sysroot: the target's libraries and pkg-config files
# live in /usr/lib/<triplet> beside the host's (installed as libegl-dev:arm64 and so on by
# scripts/deps.sh --cross ARCH), and the headers in /usr/include are shared, so the header-only
# dependencies (GLM, nlohmann-json, CLI11, stb, fmt, fast_float: Architecture all, or headers
# only) are the host's.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_C_COMPILER ${STRIPVIEW_CROSS_TRIPLET}-gcc)
set(CMAKE_CXX_COMPILER ${STRIPVIEW_CROSS_TRIPLET}-g++)
# find_library and find_package search /usr/lib/<triplet> (never the host's triplet).
set(CMAKE_LIBRARY_ARCHITECTURE ${STRIPVIEW_CROSS_TRIPLET})
# pkg-config (libdrm, gbm) reads the target's .pc files only. Debian 12 ships no
# <triplet>-pkg-config wrapper without the target's dpkg-dev, so the search path is set here.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/${STRIPVIEW_CROSS_TRIPLET}/pkgconfig:/usr/share/pkgconfig)
set(ENV{PKG_CONFIG_PATH} "")
# Programs the build runs are the host's (wayland-scanner, glslangValidator).
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
# ctest and gtest_discover_tests run the target's programs through qemu user emulation
# (Debian qemu-user-static); the tests start the stripview binary through it too
# (tests/CMakeLists.txt: STRIPVIEW_TEST_BIN), since no binfmt_misc handler is assumed.
find_program(STRIPVIEW_CROSS_EMULATOR ${STRIPVIEW_CROSS_QEMU})
if(STRIPVIEW_CROSS_EMULATOR)
  set(CMAKE_CROSSCOMPILING_EMULATOR ${STRIPVIEW_CROSS_EMULATOR} ${STRIPVIEW_CROSS_QEMU_ARGS})
endif()

#!/usr/bin/env bash
# The board builds: cross-builds stripview for arm64 or armhf with Debian's cross compilers
# (cmake/toolchains/), DRM/KMS + headless only (no X11, no Wayland, no video), and runs its tests under
# qemu user emulation with Mesa llvmpipe of the target architecture:
#   arm64: the CPU suite (-L cpu: CPU and CLI tests) and a GL subset: context creation, shader
#          compile and the 128-vector batching in a true ES 2.0 context, GPU/CPU parity, two
#          gallery goldens and `render` of the demo against the x86-64 picture (tests/golden/);
#   armhf: the CPU suite.
#   scripts/test-cross.sh arm64|armhf     (build in build-ARCH; ccache when installed)
# Each ctest run is bounded (CROSS_TIMEOUT seconds, default 900): a hang under emulation fails.
set -euo pipefail
cd "$(dirname "$0")/.."
ARCH=${1:?"usage: test-cross.sh arm64|armhf"}
case "$ARCH" in
  arm64) TOOLCHAIN=aarch64-linux-gnu ;;
  armhf) TOOLCHAIN=arm-linux-gnueabihf ;;
  *) echo "test-cross.sh: arm64 or armhf, not '$ARCH'" >&2; exit 2 ;;
esac
bash scripts/deps.sh --cross "$ARCH"
JOBS=$(nproc)
BUILD=build-$ARCH
LIMIT=${CROSS_TIMEOUT:-900}
launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

echo "== $ARCH: board build (DRM/KMS + headless, no video), cross-compiled"
# The GL test binary holds only the files of the subset below (test_renderer_guest.cpp also
# turns the per-draw GL error checks on for the whole binary).
gl_files="test_gl_plumbing.cpp;test_strip_shader.cpp;test_render_images.cpp;test_renderer_guest.cpp"
cmake -S . -B "$BUILD" --toolchain "cmake/toolchains/$TOOLCHAIN.cmake" -DCMAKE_BUILD_TYPE=Release \
  -DSTRIPVIEW_WITH_X11=OFF -DSTRIPVIEW_WITH_WAYLAND=OFF -DSTRIPVIEW_WITH_VIDEO=OFF -DSTRIPVIEW_WITH_CAIRO=OFF -DSTRIPVIEW_WITH_CURL=OFF -DSTRIPVIEW_BENCHMARKS=OFF -DSTRIPVIEW_UNITY_BUILD=ON \
  -DSTRIPVIEW_GL_TEST_FILES="$gl_files" "${launcher[@]}"
targets=(stripview stripview_cpu_tests stripview_cli_tests)
[ "$ARCH" = arm64 ] && targets+=(stripview_gl_tests)
cmake --build "$BUILD" -j"$JOBS" --target "${targets[@]}"

# The board binary needs no window system: none of X11's or Wayland's libraries.
needed=$(readelf -d "$BUILD/stripview" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | tr '\n' ' ')
echo "$ARCH stripview: $(stat -c %s "$BUILD/stripview") bytes, NEEDED: $needed"
if echo "$needed" | grep -Eq 'libX|libxcb|wayland|libav|libsw'; then
  echo "FAIL: the board build links a window system or FFmpeg: $needed" >&2
  exit 1
fi

echo "== $ARCH: CPU and CLI tests under qemu"
# Less the two tests that bound a run time, which emulation does not keep: CsvResults'
# 20 s for what takes well under a second natively (armhf took 62 s: the plate outline
# checks' floating point is emulated) and HardeningCli's 60 s for an export of 20 000 plate
# types (arm64 took 64 s under qemu at load 12). Both run natively.
timeout "$LIMIT" ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" --no-tests=error -L cpu \
  -E '^(CsvResults\.ManyPlateTypeLinesAreReadInLinearTime|HardeningCli\.UnusedPlateTypesCostNoMeshes)$'
if [ "$ARCH" = arm64 ]; then
  # In both contexts: the ES 3 ones need qemu's reserved guest address space
  # (cmake/toolchains/aarch64-linux-gnu.cmake: -R, llvmpipe's JIT under qemu).
  echo "== arm64: GL subset under qemu, Mesa llvmpipe (.es2: MESA_GLES_VERSION_OVERRIDE=2.0)"
  gl='Context\.CreatesAndDescribes|Egl\.ChoosesExactlyRgba8888WithDepth24|Gl\.CapsAreSane'
  gl+='|StripShader\.(SmallestBatchFitsTheGles2UniformMinimum|ProgramsAreBuiltOnceWithTheirUniformLocations|ParityWithTheCppCore)'
  gl+='|RenderImages\.(EveryBatchingVariantGivesTheSameImage|CpuAndGpuDeformAgree|DemoChainMatchesItsGoldenImage)'
  gl+='|GoldenImages/Gallery\.Matches/(fig9c_torsion|fig9f_all)( .*)?'  # the parameter, as ctest names it
  subset="^(($gl)\.es[23]|view\.drm)\$"
  # 11 tests in both contexts and view.drm: a renamed test must not leave the subset quietly.
  found=$(ctest --test-dir "$BUILD" -N -R "$subset" | sed -n 's/^Total Tests: //p')
  [ "$found" = 23 ] || { echo "FAIL: the GL subset matches $found tests, not 23" >&2; exit 1; }
  timeout "$LIMIT" ctest --test-dir "$BUILD" --output-on-failure -j"$JOBS" -R "$subset"
fi

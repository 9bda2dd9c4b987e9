find_package(GTest REQUIRED)
include(GoogleTest)

# The stripview binary as the tests start it (through the host's /bin/sh). In a cross build
# (cmake/toolchains/) the host cannot exec the target's binary (no binfmt_misc handler is
# assumed), so the tests start a wrapper that runs it under the emulator ctest uses.
# stripview_test_program(VAR TARGET): VAR is what starts TARGET's program.
function(stripview_test_program var target)
  if(CMAKE_CROSSCOMPILING AND CMAKE_CROSSCOMPILING_EMULATOR)
    list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " emulator)
    set(wrapper ${CMAKE_CURRENT_BINARY_DIR}/${target}-emulated)
    file(GENERATE OUTPUT ${wrapper} CONTENT "#!/bin/sh\nexec ${emulator} '$<TARGET_FILE:${target}>' \"$@\"\n"
         FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
    set(${var} ${wrapper} PARENT_SCOPE)
  else()
    set(${var} $<TARGET_FILE:${target}> PARENT_SCOPE)
  endif()
endfunction()
stripview_test_program(STRIPVIEW_TEST_BIN stripview)

# CPU tests (label cpu): no GL, run everywhere, also under the sanitizers.
file(GLOB cpu_tests CONFIGURE_DEPENDS cpu/*.cpp)
add_executable(stripview_cpu_tests ${cpu_tests})
target_include_directories(stripview_cpu_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stripview_cpu_tests PRIVATE stripview_io GTest::gtest_main)
if(TARGET stripview_chain)
  target_link_libraries(stripview_cpu_tests PRIVATE stripview_chain)
endif()
# The camera, culling and LOD of render and the viewer's settings and playback: no GL calls.
target_link_libraries(stripview_cpu_tests PRIVATE stripview_image stripview_render stripview_analysis stripview_viewer)
target_compile_definitions(stripview_cpu_tests PRIVATE
  STRIPVIEW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
stripview_font_test(stripview_cpu_tests)  # test_font.cpp rasterises with the font library too
stripview_unity(stripview_cpu_tests)
stripview_test_code(stripview_cpu_tests)
gtest_discover_tests(stripview_cpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cpu)

# The include direction of the layers (label cpu): tests/layers.sh names the levels once;
# its self-test shows each rule fails a tree that breaks it.
add_test(NAME layers.include_direction COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers.sh ${PROJECT_SOURCE_DIR})
add_test(NAME layers.self_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layers.sh --self-test)
set_tests_properties(layers.include_direction layers.self_test PROPERTIES LABELS cpu)

# The docs hold together (label cpu): every relative link and picture of README.md and docs/
# resolves, with its #anchor, and README.md stays a front page (tests/docs_links.sh).
add_test(NAME docs.links COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_links.sh ${PROJECT_SOURCE_DIR})
add_test(NAME docs.links_self_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_links.sh --self-test)
set_tests_properties(docs.links docs.links_self_test PROPERTIES LABELS cpu)
# Every picture of the docs has its line in scripts/docs-images.sh (tests/docs_images.sh reads
# the script's --list, drawing nothing): a picture added without one fails.
add_test(NAME docs.images COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_images.sh ${PROJECT_SOURCE_DIR})
add_test(NAME docs.images_self_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs_images.sh --self-test)
set_tests_properties(docs.images docs.images_self_test PROPERTIES LABELS cpu)

# CLI tests (label cpu): the real binary with stdin/stdout/stderr and exit status.
file(GLOB cli_tests CONFIGURE_DEPENDS cli/*.cpp)
add_executable(stripview_cli_tests ${cli_tests})
target_include_directories(stripview_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stripview_cli_tests PRIVATE stripview_io GTest::gtest_main)
if(TARGET stripview_chain)
  target_link_libraries(stripview_cli_tests PRIVATE stripview_chain)
endif()
target_link_libraries(stripview_cli_tests PRIVATE stripview_image)  # readPng
target_compile_definitions(stripview_cli_tests PRIVATE
  STRIPVIEW_BIN="${STRIPVIEW_TEST_BIN}"
  STRIPVIEW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  STRIPVIEW_WITH_VIDEO=$<BOOL:${STRIPVIEW_WITH_VIDEO}>  # test_no_video_cli.cpp
  STRIPVIEW_WITH_CAIRO=$<BOOL:${STRIPVIEW_WITH_CAIRO}>  # SVG and PDF plots
  STRIPVIEW_WITH_CURL=$<BOOL:${STRIPVIEW_WITH_CURL}>    # results at URLs (test_http_cli.cpp)
  STRIPVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")         # scripts/serve-web.sh
# support/run_process.hpp kNativeRelease: runs drawn with GL to the end and peak memory are
# judged in the native Release build only (ASan reports Mesa's allocations as leaks and has
# RSS of its own; the board builds' tests run under qemu, whose RSS is the emulator's).
if(STRIPVIEW_SANITIZE)
  target_compile_definitions(stripview_cli_tests PRIVATE STRIPVIEW_SANITIZED=1)
endif()
if(CMAKE_CROSSCOMPILING)
  target_compile_definitions(stripview_cli_tests PRIVATE STRIPVIEW_EMULATED=1)
endif()
add_dependencies(stripview_cli_tests stripview)
stripview_unity(stripview_cli_tests)
stripview_test_code(stripview_cli_tests)
gtest_discover_tests(stripview_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cpu)

# Exports read by real clients (label cpu): cli/export_vtk_check.py runs `stripview export`
# and reads the .pvd, its .vtm and their blocks with ParaView's pvpython (Debian's
# python3-paraview: its PVD reader and VTK's XML readers); without pvpython, with the VTK of
# /usr/bin/python3 (python3-vtk9) alone, skipped (77) where that has none. About 5 s.
if(NOT CMAKE_CROSSCOMPILING)
  find_program(PVPYTHON pvpython)
  if(PVPYTHON)
    set(_vtk_check ${PVPYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/cli/export_vtk_check.py ${STRIPVIEW_TEST_BIN})
  else()
    message(WARNING "pvpython not found (Debian python3-paraview): the export test reads with python3's VTK alone")
    set(_vtk_check /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/export_vtk_check.py ${STRIPVIEW_TEST_BIN} --vtk-only)
  endif()
  add_test(NAME export.vtk_readers COMMAND ${_vtk_check})
  set_tests_properties(export.vtk_readers PROPERTIES LABELS cpu TIMEOUT 120 SKIP_RETURN_CODE 77)
  # docs/solver-writer.md's facts (a sheave's origin and cone, the facing sheave, the pin pair,
  # the plate's axes, g per unit p) against `stripview demo`, `export` and `deform`: about 3 s.
  add_test(NAME docs.solver_frames
           COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/solver-drawings.py --bin ${STRIPVIEW_TEST_BIN} --check)
  set_tests_properties(docs.solver_frames PROPERTIES LABELS cpu TIMEOUT 60)
endif()

# GL tests (label gl): Mesa llvmpipe through headless EGL, run twice: in the default context
# (ES 3.2 on Mesa, instancing and MSAA available) and in a true ES 2.0 context
# (MESA_GLES_VERSION_OVERRIDE=2.0: no instancing, so the replicated batches are exercised).
# Their draws check for GL errors: gl/test_renderer_guest.cpp turns glChecks() on for the
# whole binary and for the stripview processes it starts.
file(GLOB gl_tests CONFIGURE_DEPENDS gl/*.cpp)
# STRIPVIEW_GL_TEST_FILES (a list of gl/ file names; empty: all) builds only those: the board
# builds of scripts/test-cross.sh compile the files of the GL subset they run under emulation.
set(STRIPVIEW_GL_TEST_FILES "" CACHE STRING "Build only these files of tests/gl (empty: all)")
if(STRIPVIEW_GL_TEST_FILES)
  list(JOIN STRIPVIEW_GL_TEST_FILES "|" _only)
  list(FILTER gl_tests INCLUDE REGEX "/(${_only})$")
endif()
if(NOT STRIPVIEW_WITH_VIDEO)  # cli/test_no_video_cli.cpp checks what `video` says instead
  list(FILTER gl_tests EXCLUDE REGEX "/test_video\\.cpp$")
endif()
if(gl_tests AND TARGET stripview_render AND TARGET stripview_platform)
  add_executable(stripview_gl_tests ${gl_tests})
  target_include_directories(stripview_gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(stripview_gl_tests PRIVATE stripview_app stripview_render stripview_platform stripview_io
                        GTest::gtest_main)
  target_compile_definitions(stripview_gl_tests PRIVATE
    STRIPVIEW_BIN="${STRIPVIEW_TEST_BIN}"
    STRIPVIEW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    STRIPVIEW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(stripview_gl_tests stripview)
  stripview_unity(stripview_gl_tests)
  stripview_test_code(stripview_gl_tests)
  gtest_discover_tests(stripview_gl_tests DISCOVERY_TIMEOUT 120 TEST_SUFFIX ".es3"
                       PROPERTIES LABELS gl)
  gtest_discover_tests(stripview_gl_tests DISCOVERY_TIMEOUT 120 TEST_SUFFIX ".es2"
                       PROPERTIES LABELS gl ENVIRONMENT "MESA_GLES_VERSION_OVERRIDE=2.0")
endif()

# Shader validation (label shaders): glslangValidator in strict GLSL ES 1.00 mode at the
# smallest batch the GLES2 minimum of 128 vertex uniform vectors allows (packing.hpp:
# (128 - 9 global rows) / 4 rows per strip = 29; test_packing.cpp checks the same number).
set(STRIPVIEW_MIN_BATCH 29)
find_program(GLSLANG_VALIDATOR glslangValidator)
if(GLSLANG_VALIDATOR)
  add_test(NAME shaders.strict_glsl_es_100
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shaders/validate_shaders.sh
                   ${PROJECT_SOURCE_DIR}/shaders ${STRIPVIEW_MIN_BATCH})
  set_tests_properties(shaders.strict_glsl_es_100 PROPERTIES LABELS shaders)
else()
  message(WARNING "glslangValidator not found (Debian glslang-tools): shader validation skipped")
endif()

# X11 viewer tests (label x11): a real window under Xvfb, keys from xdotool.
find_program(XVFB_RUN xvfb-run)
find_program(XDOTOOL xdotool)
if(TARGET stripview_render)
  add_executable(compare_png x11/compare_png.cpp)
  target_link_libraries(compare_png PRIVATE stripview_image)
  stripview_test_program(COMPARE_PNG_BIN compare_png)
  add_test(NAME view.headless_and_errors
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/x11/view_headless_test.sh ${STRIPVIEW_TEST_BIN} ${COMPARE_PNG_BIN})
  set_tests_properties(view.headless_and_errors PROPERTIES LABELS gl TIMEOUT 300 ENVIRONMENT STRIPVIEW_GL_CHECKS=1)
  # STRIPVIEW_GL_CHECKS=1: the viewer's draws check for GL errors (render/gl_caps.hpp: glChecks).
  if(STRIPVIEW_WITH_DRM)
    add_test(NAME view.drm COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/x11/view_drm_test.sh ${STRIPVIEW_TEST_BIN})
    set_tests_properties(view.drm PROPERTIES LABELS gl TIMEOUT 300 ENVIRONMENT STRIPVIEW_GL_CHECKS=1 SKIP_RETURN_CODE 77)
  endif()
  if(STRIPVIEW_WITH_WAYLAND)
    add_test(NAME view.wayland
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/x11/view_wayland_test.sh ${STRIPVIEW_TEST_BIN} ${COMPARE_PNG_BIN})
    set_tests_properties(view.wayland PROPERTIES LABELS gl TIMEOUT 300 ENVIRONMENT STRIPVIEW_GL_CHECKS=1
                         SKIP_RETURN_CODE 77)
  endif()
  if(XVFB_RUN AND XDOTOOL AND STRIPVIEW_WITH_X11)
    add_test(NAME x11.view_window_and_keys
             COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x800x24"
                     ${CMAKE_CURRENT_SOURCE_DIR}/x11/view_x11_test.sh ${STRIPVIEW_TEST_BIN} ${COMPARE_PNG_BIN})
    set_tests_properties(x11.view_window_and_keys PROPERTIES LABELS x11 TIMEOUT 300
                         ENVIRONMENT STRIPVIEW_GL_CHECKS=1)
  elseif(STRIPVIEW_WITH_X11)
    message(WARNING "xvfb-run or xdotool not found (Debian xvfb, xdotool): X11 viewer tests skipped")
  endif()
endif()

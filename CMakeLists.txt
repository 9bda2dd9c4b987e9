cmake_minimum_required(VERSION 3.20)
project(stripview VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Built as a subproject (add_subdirectory), stripview builds its libraries only by default.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_top ON)
else()
  set(_top OFF)
endif()
option(STRIPVIEW_APP "Build the stripview command line (needs CLI11)" ${_top})
option(STRIPVIEW_TESTS "Build the tests (needs STRIPVIEW_APP)" ${_top})
option(STRIPVIEW_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ${_top})
# The viewer's window backends (platform/*_window.cpp); a board without a window system
# needs only DRM: -DSTRIPVIEW_WITH_X11=OFF -DSTRIPVIEW_WITH_WAYLAND=OFF.
option(STRIPVIEW_WITH_X11 "The X11 window backend (Xlib + EGL)" ON)
option(STRIPVIEW_WITH_WAYLAND "The Wayland window backend (xdg-shell + wayland-egl)" ON)
option(STRIPVIEW_WITH_DRM "The DRM/KMS backend (GBM + EGL, evdev keys)" ON)
# The video layer (FFmpeg): `stripview video` and the viewer's record key. Off for a board
# build that has no FFmpeg for its architecture or no room for it; both then say so.
option(STRIPVIEW_WITH_VIDEO "The video layer: stripview video and the record key (FFmpeg)" ON)
# The plots' drawer (analysis/plot_cairo.cpp): Cairo draws them to PNG, SVG and PDF. Off (the
# browser build always; a board build without Cairo for its architecture): image/'s
# primitives draw PNG and JPEG plots, and .svg/.pdf are refused before any work.
option(STRIPVIEW_WITH_CAIRO "Plots drawn by Cairo: PNG, SVG and PDF (libcairo2-dev)" ON)
if(EMSCRIPTEN)
  set(STRIPVIEW_WITH_CAIRO OFF)
endif()
# Results at a URL (io/http_file.cpp): `stripview render https://host/run.svr` reads by HTTP
# range requests through libcurl (libcurl4-openssl-dev). Off (the browser build, which
# fetches itself; a board without libcurl): a URL is refused with one line.
option(STRIPVIEW_WITH_CURL "Results read from http(s) URLs by range requests (libcurl)" ON)
if(EMSCRIPTEN)
  set(STRIPVIEW_WITH_CURL OFF)
endif()
# The Python package (python/: pybind11 over the libraries, numpy arrays), built into
# build/python/stripview and tested by pytest under ctest. Needs pybind11-dev, python3-dev,
# python3-numpy; its libraries are then compiled position independent.
option(STRIPVIEW_PYTHON "The Python package (pybind11, numpy)" OFF)
if(STRIPVIEW_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
if(STRIPVIEW_TESTS AND NOT STRIPVIEW_APP AND NOT EMSCRIPTEN)
  message(FATAL_ERROR "STRIPVIEW_TESTS needs STRIPVIEW_APP (the tests run the stripview binary)")
endif()
include(GNUInstallDirs)
option(STRIPVIEW_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
# Unity builds of the command line and the test programs: their files each parse CLI11, JSON
# and GoogleTest, most of a clean build's time. Batches of 8 files make one translation unit
# each. For clean builds (scripts/test.sh, the board builds); a developer's incremental build
# is quicker without (one changed file recompiles its batch).
option(STRIPVIEW_UNITY_BUILD "Compile the libraries, the command line and the tests in batches of files" OFF)
# OFF: with STRIPVIEW_UNITY_BUILD, the test programs alone are batched and the libraries and the
# command line compiled file by file, as the plain build compiles them (the native build of
# scripts/test.sh: a file that compiles only beside its batch-mates fails there).
option(STRIPVIEW_UNITY_LIBRARIES "With STRIPVIEW_UNITY_BUILD, batch the libraries and the command line too" ON)
# stripview_unity(TARGET...): STRIPVIEW_UNITY_BUILD for these test targets;
# stripview_unity_code(TARGET...): for the libraries and the command line.
function(stripview_unity_code)
  if(STRIPVIEW_UNITY_LIBRARIES)
    stripview_unity(${ARGN})
  endif()
endfunction()
function(stripview_unity)
  if(STRIPVIEW_UNITY_BUILD)
    set_target_properties(${ARGN} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
    # A test fixture in a file's anonymous namespace is fine in its own file; GCC warns when
    # the file is #included into a batch, as if it were a header.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      foreach(t ${ARGN})
        target_compile_options(${t} PRIVATE -Wno-subobject-linkage)
      endforeach()
    endif()
  endif()
endfunction()
# stripview_test_code(TARGET...): a test program's own code at -O1 in the optimised build types.
# The tests check the libraries, which keep the build type's -O3; a batch of tests compiles in
# 60 % of the CPU time at -O1 (tests/cpu batch 4: 13.0 s against 21.9 s with g++ 12), and the
# test programs are compiled in five builds of scripts/test.sh.
function(stripview_test_code)
  foreach(t ${ARGN})
    target_compile_options(${t} PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
    if(EMSCRIPTEN)  # and no -O3 pass of Binaryen over the whole test program at its link
      target_link_options(${t} PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
    endif()
  endforeach()
endfunction()

if(STRIPVIEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # stb's JPEG writer shifts a negative int left (src/image/stb_implementation.cpp): that file
  # alone is exempt from the shift check; every other check holds there too.
  set_source_files_properties(src/image/stb_implementation.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=shift)
endif()
# stb's implementations stay out of the unity batches (their static helpers).
set_source_files_properties(src/image/stb_implementation.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wpedantic)
  # No fused multiply-add contraction: GCC fuses a*b+c by default where the target has FMA
  # (arm64, armhf), so the same double maths rounded differently there than on x86-64, and the
  # demo's plate outline failed its ligament check on arm64 (plate_mesh.cpp): every
  # architecture computes the same doubles (scripts/test-cross.sh checks arm64 and armhf).
  add_compile_options(-ffp-contract=off)
endif()

if(EMSCRIPTEN)  # emcmake: the browser viewer in web/ (cmake/Emscripten.cmake)
  include(cmake/Emscripten.cmake)
else()
  find_package(glm REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)  # Debian libstb-dev
  # {fmt} header-only (Debian libfmt-dev) and fast_float (libfast-float-dev): the headers are
  # the same for every architecture, so the cross builds use the host's; nothing is linked.
  find_path(FMT_INCLUDE_DIR fmt/format.h REQUIRED)
  find_path(FAST_FLOAT_INCLUDE_DIR fast_float/fast_float.h REQUIRED)
endif()

# Each layer is one folder and one library; its sources are the folder's .cpp files. Each has
# an ALIAS stripview::<layer> (what find_package(stripview) gives an embedding program too).
# Dependencies point one way: app -> viewer -> render -> image -> chain -> io -> core;
# analysis above image and chain (never render: no GL) and below viewer; platform beside
# render; video above image. tests/layers.sh checks the includes against this order.
# platform/emscripten_*.cpp are the browser's backends: built there alone, never natively.
set(STRIPVIEW_LAYERS "")
# stripview_layer(NAME DIR [EXCLUDE file.cpp...]): EXCLUDE leaves files of DIR out.
function(stripview_layer name dir)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "" "EXCLUDE")
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${dir}/*.cpp)
  if(EMSCRIPTEN AND dir STREQUAL "platform")
    list(FILTER sources INCLUDE REGEX "/emscripten_[^/]*\\.cpp$")
  else()
    list(FILTER sources EXCLUDE REGEX "/emscripten_[^/]*\\.cpp$")
  endif()
  foreach(f ${arg_EXCLUDE})
    list(FILTER sources EXCLUDE REGEX "/${f}$")
  endforeach()
  add_library(${name} STATIC ${sources})
  stripview_unity_code(${name})
  string(REPLACE "stripview_" "" short ${name})
  add_library(stripview::${short} ALIAS ${name})
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${short})
  # One include root: src/ (core/, chain/, ...) and the top (platform/) in the tree, and
  # <prefix>/include/stripview once installed.
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                            $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:include/stripview>)
  set(STRIPVIEW_LAYERS ${STRIPVIEW_LAYERS} ${name} PARENT_SCOPE)
endfunction()

# EGL and GLES 2 as imported targets (stripview::EGL, stripview::GLESv2), found the same way
# here and by an installed stripviewConfig.cmake.
include(cmake/StripviewGL.cmake)

# --- core: the strip kinematics, standard C++17 + GLM only (also built by em++) -------------
stripview_layer(stripview_core src/core)
target_link_libraries(stripview_core PUBLIC glm::glm)

# --- io: JSON inputs shared by the CLI, scenes and tests ---------------------------------
if(STRIPVIEW_WITH_CURL)
  stripview_layer(stripview_io src/io)
  find_package(CURL REQUIRED)
  target_link_libraries(stripview_io PRIVATE CURL::libcurl)
else()
  stripview_layer(stripview_io src/io EXCLUDE http_file.cpp)
endif()
target_link_libraries(stripview_io PUBLIC stripview_core nlohmann_json::nlohmann_json)
# io/number_format.cpp alone includes {fmt}; its header does not, so users need no fmt.
target_include_directories(stripview_io PRIVATE ${FMT_INCLUDE_DIR})
target_compile_definitions(stripview_io PRIVATE FMT_HEADER_ONLY)

# --- chain: plate meshes, the demo chain, results files ----------------------------------
stripview_layer(stripview_chain src/chain)
target_link_libraries(stripview_chain PUBLIC stripview_core stripview_io)
target_include_directories(stripview_chain PRIVATE ${FAST_FLOAT_INCLUDE_DIR})  # csv_results.cpp's numbers
target_compile_definitions(stripview_chain PRIVATE STRIPVIEW_WITH_CURL=$<BOOL:${STRIPVIEW_WITH_CURL}>)

# --- image: RGBA images and PNG files, colour maps, the legend's layout and raster (CPU only,
# no GL): what analysis's plots, video's frames and render's overlays share. Below render, so
# the layers that only need pixels link no GLES.
stripview_layer(stripview_image src/image)
target_link_libraries(stripview_image PUBLIC stripview_io glm::glm)  # io/output_file.hpp
target_include_directories(stripview_image PRIVATE ${STB_INCLUDE_DIR})  # image.cpp, font.cpp
include(cmake/EmbedFont.cmake)  # the text's font and rasteriser (image/font.hpp)
stripview_font(stripview_image)

# --- render + platform: GLES2 renderer, headless EGL, the window backends ------------------
include(cmake/EmbedShaders.cmake)
include(cmake/Platform.cmake)

stripview_layer(stripview_render src/render)
target_link_libraries(stripview_render PUBLIC stripview_core stripview_chain stripview_io stripview_image
                                              stripview_shaders stripview::GLESv2)

# --- analysis: envelopes, time histories, chain maps and their plots (CPU only; the PNGs
# through image's rasters, colour maps and legend text). Between image and viewer: the
# viewers' envelope colouring and plots panel use it, it never sees GL.
# Its plots are laid out once (analysis/plot.hpp) and drawn by one drawer per build: Cairo
# natively (PNG, SVG, PDF with the embedded font through cairo-ft: plot_cairo.cpp), image/'s
# rectangles and text where there is no Cairo (the browser; STRIPVIEW_WITH_CAIRO=OFF:
# plot_raster.cpp, built natively too for the test that holds the two drawers alike).
if(NOT STRIPVIEW_WITH_CAIRO)
  stripview_layer(stripview_analysis src/analysis EXCLUDE plot_cairo.cpp)
  target_compile_definitions(stripview_analysis PRIVATE STRIPVIEW_WITH_CAIRO=0)
else()
  stripview_layer(stripview_analysis src/analysis)
  target_compile_definitions(stripview_analysis PRIVATE STRIPVIEW_WITH_CAIRO=1)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-ft cairo-pdf cairo-svg freetype2)
  target_link_libraries(stripview_analysis PRIVATE PkgConfig::CAIRO)
endif()
target_link_libraries(stripview_analysis PUBLIC stripview_chain stripview_image stripview_io)

# --- viewer: the one controller every front end drives (also built by em++) ----------------
stripview_layer(stripview_viewer src/viewer EXCLUDE still.cpp)
target_link_libraries(stripview_viewer PUBLIC stripview_render stripview_analysis stripview_image stripview_chain
                                              stripview_io)
# A still picture in a headless context of its own (viewer/still.hpp): native front ends
# only (render, the Python package); the page draws into its canvas.
if(NOT EMSCRIPTEN)
  add_library(stripview_still STATIC src/viewer/still.cpp)
  target_link_libraries(stripview_still PUBLIC stripview_viewer stripview_platform)
endif()

# --- video: MP4 (H.264), WebM (VP9), GIF from RGBA frames through Debian's FFmpeg libraries.
# Native only (the browser records with WebCodecs), and not installed: an embedding program
# gets the viewer's frames and encodes them as it likes. STRIPVIEW_WITH_VIDEO=OFF builds
# no_video.cpp instead of video_encoder.cpp: the same interface, every call refused.
if(NOT EMSCRIPTEN)
  if(STRIPVIEW_WITH_VIDEO)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavfilter libswscale libavutil)
    add_library(stripview_video STATIC src/video/video_encoder.cpp)
    target_link_libraries(stripview_video PRIVATE PkgConfig::FFMPEG)
  else()
    add_library(stripview_video STATIC src/video/no_video.cpp)
  endif()
  target_include_directories(stripview_video PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(stripview_video PUBLIC stripview_image stripview_io)  # frames: image.hpp, no GL
endif()

# --- the command line (native only; STRIPVIEW_APP=OFF for the libraries alone) --------------
if(STRIPVIEW_APP AND NOT EMSCRIPTEN)
  find_package(CLI11 REQUIRED)
  include(cmake/EmbedScenes.cmake)
  file(GLOB app_sources CONFIGURE_DEPENDS src/app/*.cpp)
  list(FILTER app_sources EXCLUDE REGEX "/main\\.cpp$")
  # The app minus main() is a library, so the tests call the very code the CLI runs.
  add_library(stripview_app STATIC ${app_sources} ${PROJECT_BINARY_DIR}/generated/gallery_scenes.cpp)
  target_include_directories(stripview_app PUBLIC ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(stripview_app PUBLIC stripview_viewer stripview_still stripview_analysis stripview_platform stripview_video
                                           CLI11::CLI11)
  # {fmt} lays out the CLI's reports (info's columns); their numbers are io/number_format's.
  target_include_directories(stripview_app PRIVATE ${FMT_INCLUDE_DIR})
  target_compile_definitions(stripview_app PRIVATE FMT_HEADER_ONLY)
  stripview_unity_code(stripview_app)
  add_executable(stripview src/app/main.cpp)
  target_link_libraries(stripview PRIVATE stripview_app)
  install(TARGETS stripview RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
if(EMSCRIPTEN)
  add_subdirectory(web)  # the browser viewer: the viewer library, its renderer and shaders
endif()

# --- install: the libraries, their headers under include/stripview, find_package(stripview) -
if(NOT EMSCRIPTEN)
  include(CMakePackageConfigHelpers)
  install(TARGETS ${STRIPVIEW_LAYERS} stripview_shaders EXPORT stripviewTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  # The public headers, and only those, under one include root (include/stripview): the Viewer
  # facade and every header it includes (transitively), the sources an embedding program opens
  # or fills (the demo chain, a results file, its own frames) and the window backends'
  # surface. None includes GL or a renderer: the model, the drawer, the renderers, the
  # settings table's internals, the CLI's, packing and the embedded shaders are internal.
  # Checked both ways: cmake/PublicHeaders.cmake (ctest public_headers, label cpu) compiles
  # each alone from a copy of this set, and scripts/test-embed.sh against the installed prefix,
  # where each must also be reached from these entry points.
  set(STRIPVIEW_PUBLIC_HEADERS
      viewer/viewer.hpp viewer/viewer_types.hpp viewer/gestures.hpp viewer/settings.hpp
      render/render_types.hpp render/camera.hpp
      platform/surface.hpp
      image/colormap.hpp image/font.hpp image/image.hpp image/legend.hpp
      chain/chain.hpp chain/csv_results.hpp chain/demo_chain.hpp chain/memory_source.hpp chain/results_file.hpp
      io/interrupt.hpp io/output_file.hpp io/text.hpp io/ticks.hpp
      core/strip.hpp)
  foreach(header ${STRIPVIEW_PUBLIC_HEADERS})
    get_filename_component(dir ${header} DIRECTORY)
    if(dir STREQUAL "platform")
      set(from ${header})
    else()
      set(from src/${header})
    endif()
    install(FILES ${from} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/stripview/${dir})
  endforeach()
  set(_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/stripview)
  install(EXPORT stripviewTargets NAMESPACE stripview:: DESTINATION ${_cmake_dir})
  configure_package_config_file(cmake/stripviewConfig.cmake.in ${PROJECT_BINARY_DIR}/stripviewConfig.cmake
                                INSTALL_DESTINATION ${_cmake_dir})
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/stripviewConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/stripviewConfig.cmake ${PROJECT_BINARY_DIR}/stripviewConfigVersion.cmake
                cmake/StripviewGL.cmake DESTINATION ${_cmake_dir})
endif()

if(STRIPVIEW_TESTS)
  enable_testing()
  if(EMSCRIPTEN)
    add_subdirectory(tests/web)  # the CPU tests compiled to WebAssembly, run under Node
  else()
    add_subdirectory(tests)
    # The public headers compile alone, each from a copy of the public set only (no GL): in
    # the host's own build (the sanitizer and board builds would only compile them again).
    if(NOT CMAKE_CROSSCOMPILING AND NOT STRIPVIEW_SANITIZE)
      add_test(NAME public_headers
               COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DSOURCE=${PROJECT_SOURCE_DIR}
                       "-DHEADERS=${STRIPVIEW_PUBLIC_HEADERS}" -DOUT=${PROJECT_BINARY_DIR}/public_headers
                       -P ${PROJECT_SOURCE_DIR}/cmake/PublicHeaders.cmake)
      set_tests_properties(public_headers PROPERTIES LABELS cpu)
    endif()
  endif()
endif()
if(STRIPVIEW_PYTHON AND NOT EMSCRIPTEN)
  add_subdirectory(python)  # the Python package (pybind11); its pytest run is a test
endif()
if(STRIPVIEW_BENCHMARKS AND NOT EMSCRIPTEN)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: micro-benchmarks are not built")
  endif()
endif()

# The CPU layers link no GL (here, after every target_link_libraries): a plot, a PNG or a
# video encoder needs no GL driver.
include(cmake/LayerCheck.cmake)
stripview_check_no_gl(stripview_core stripview_io stripview_chain stripview_image stripview_analysis)
if(TARGET stripview_video)
  stripview_check_no_gl(stripview_video)
endif()

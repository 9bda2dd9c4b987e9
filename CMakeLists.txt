cmake_minimum_required(VERSION 3.20)
project(stripview VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STRIPVIEW_TESTS "Build the tests" ON)
option(STRIPVIEW_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(STRIPVIEW_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

if(STRIPVIEW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wpedantic)
endif()

if(EMSCRIPTEN)  # emcmake: the browser viewer in web/ (cmake/Emscripten.cmake)
  include(cmake/Emscripten.cmake)
else()
  find_package(glm REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CLI11 REQUIRED)
endif()

# Each layer is one folder and one library; its sources are the folder's .cpp files.
# Dependencies point one way: app -> render -> chain -> core; platform beside render.
# platform/emscripten_*.cpp are the browser's backends: built there alone, never natively.
function(stripview_layer name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(EMSCRIPTEN AND dir STREQUAL "platform")
    list(FILTER sources INCLUDE REGEX "/emscripten_[^/]*\\.cpp$")
  else()
    list(FILTER sources EXCLUDE REGEX "/emscripten_[^/]*\\.cpp$")
  endif()
  add_library(${name} STATIC ${sources})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

# --- core: the strip kinematics, standard C++17 + GLM only (also built by em++) -------------
stripview_layer(stripview_core src/core)
target_link_libraries(stripview_core PUBLIC glm::glm)

# --- io: JSON inputs shared by the CLI, scenes and tests ---------------------------------
stripview_layer(stripview_io src/io)
target_link_libraries(stripview_io PUBLIC stripview_core nlohmann_json::nlohmann_json)

# --- chain: plate meshes, the demo chain, results files ----------------------------------
file(GLOB chain_sources CONFIGURE_DEPENDS src/chain/*.cpp)
if(chain_sources)
  stripview_layer(stripview_chain src/chain)
  target_link_libraries(stripview_chain PUBLIC stripview_core stripview_io)
endif()

# --- render + platform: GLES2 renderer, headless EGL ------------------------------------
include(cmake/EmbedShaders.cmake OPTIONAL)
file(GLOB render_sources CONFIGURE_DEPENDS src/render/*.cpp)
file(GLOB platform_sources CONFIGURE_DEPENDS platform/*.cpp)
if(EMSCRIPTEN)  # WebGL comes with the Emscripten runtime: no EGL, no libGLESv2
  set(EGL_LIBRARY "")
  set(GLESv2_LIBRARY "")
elseif(platform_sources OR render_sources)
  find_library(EGL_LIBRARY EGL REQUIRED)
  find_library(GLESv2_LIBRARY GLESv2 REQUIRED)
endif()
if(platform_sources)
  stripview_layer(stripview_platform platform)
  target_link_libraries(stripview_platform PUBLIC ${EGL_LIBRARY} ${GLESv2_LIBRARY})
  if(NOT EMSCRIPTEN)  # the viewer's window backends (platform/*_window.cpp)
    find_package(X11 REQUIRED)
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(DRM REQUIRED IMPORTED_TARGET libdrm gbm)  # platform/drm_window.cpp
    pkg_check_modules(WAYLAND REQUIRED IMPORTED_TARGET wayland-client wayland-egl)
    pkg_get_variable(WAYLAND_PROTOCOLS_DIR wayland-protocols pkgdatadir)
    find_program(WAYLAND_SCANNER wayland-scanner REQUIRED)
    # xdg-shell's client code, generated from the protocol XML (platform/wayland_window.cpp).
    set(xdg_xml ${WAYLAND_PROTOCOLS_DIR}/stable/xdg-shell/xdg-shell.xml)
    set(xdg_out ${CMAKE_BINARY_DIR}/generated/wayland)
    file(MAKE_DIRECTORY ${xdg_out})
    add_custom_command(OUTPUT ${xdg_out}/xdg-shell-client-protocol.h ${xdg_out}/xdg-shell-protocol.c
      COMMAND ${WAYLAND_SCANNER} client-header ${xdg_xml} ${xdg_out}/xdg-shell-client-protocol.h
      COMMAND ${WAYLAND_SCANNER} private-code ${xdg_xml} ${xdg_out}/xdg-shell-protocol.c
      DEPENDS ${xdg_xml} VERBATIM)
    target_sources(stripview_platform PRIVATE ${xdg_out}/xdg-shell-protocol.c ${xdg_out}/xdg-shell-client-protocol.h)
    target_include_directories(stripview_platform PRIVATE ${X11_INCLUDE_DIR} ${xdg_out})
    target_link_libraries(stripview_platform PUBLIC ${X11_LIBRARIES} PkgConfig::DRM PkgConfig::WAYLAND)
  endif()
endif()
if(render_sources)
  stripview_layer(stripview_render src/render)
  target_include_directories(stripview_render PUBLIC /usr/include/stb)
  target_link_libraries(stripview_render PUBLIC stripview_core stripview_io ${GLESv2_LIBRARY})
  if(TARGET stripview_chain)
    target_link_libraries(stripview_render PUBLIC stripview_chain)
  endif()
  if(TARGET stripview_shaders)
    target_link_libraries(stripview_render PUBLIC stripview_shaders)
  endif()
endif()

# --- the command line -------------------------------------------------------------------
include(cmake/EmbedScenes.cmake)
file(GLOB app_sources CONFIGURE_DEPENDS src/app/*.cpp)
list(FILTER app_sources EXCLUDE REGEX "/main\\.cpp$")
# The app minus main() is a library, so the tests call the very code the CLI runs.
add_library(stripview_app STATIC ${app_sources} ${CMAKE_BINARY_DIR}/generated/gallery_scenes.cpp)
target_include_directories(stripview_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(stripview_app PUBLIC stripview_io CLI11::CLI11)
foreach(layer stripview_chain stripview_render stripview_platform)
  if(TARGET ${layer})
    target_link_libraries(stripview_app PUBLIC ${layer})
  endif()
endforeach()
if(EMSCRIPTEN)
  add_subdirectory(web)  # the browser viewer: the same app library, shaders and renderer
else()
  add_executable(stripview src/app/main.cpp)
  target_link_libraries(stripview PRIVATE stripview_app)
endif()

if(STRIPVIEW_TESTS)
  enable_testing()
  if(EMSCRIPTEN)
    add_subdirectory(tests/web)  # the CPU tests compiled to WebAssembly, run under Node
  else()
    add_subdirectory(tests)
  endif()
endif()
if(STRIPVIEW_BENCHMARKS AND NOT EMSCRIPTEN)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: micro-benchmarks are not built")
  endif()
endif()

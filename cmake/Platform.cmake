# stripview_platform (platform/): headless EGL, and the viewer's window backends that the
# STRIPVIEW_WITH_* options keep (one file each); under Emscripten the WebGL backend alone.
# STRIPVIEW_WITH_<NAME> is 1 or 0 in platform/ (absent_backends.cpp: a backend left out says
# so when asked for, and names those the build has).
set(_backend_files "")
if(NOT EMSCRIPTEN)
  if(NOT STRIPVIEW_WITH_X11)
    list(APPEND _backend_files x11_window.cpp)
  endif()
  if(NOT STRIPVIEW_WITH_WAYLAND)
    list(APPEND _backend_files wayland_window.cpp)
  endif()
  if(NOT STRIPVIEW_WITH_DRM)
    list(APPEND _backend_files drm_window.cpp)
  endif()
endif()
stripview_layer(stripview_platform platform EXCLUDE ${_backend_files})
target_link_libraries(stripview_platform PUBLIC stripview::EGL stripview::GLESv2)
if(EMSCRIPTEN)
  return()
endif()
foreach(b X11 WAYLAND DRM)
  target_compile_definitions(stripview_platform PRIVATE STRIPVIEW_WITH_${b}=$<BOOL:${STRIPVIEW_WITH_${b}}>)
endforeach()
# io/text.hpp: a DISPLAY or WAYLAND_DISPLAY in a message is escaped like any input's text.
target_link_libraries(stripview_platform PRIVATE stripview_io)

if(STRIPVIEW_WITH_X11)
  find_package(X11 REQUIRED)
  target_link_libraries(stripview_platform PRIVATE X11::X11)
endif()
if(STRIPVIEW_WITH_DRM)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(DRM REQUIRED IMPORTED_TARGET libdrm gbm)  # platform/drm_window.cpp
  target_link_libraries(stripview_platform PRIVATE PkgConfig::DRM)
endif()
if(STRIPVIEW_WITH_WAYLAND)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(WAYLAND REQUIRED IMPORTED_TARGET wayland-client wayland-egl)
  pkg_get_variable(WAYLAND_PROTOCOLS_DIR wayland-protocols pkgdatadir)
  find_program(WAYLAND_SCANNER wayland-scanner REQUIRED)
  # xdg-shell's client code, generated from the protocol XML (platform/wayland_window.cpp).
  set(xdg_xml ${WAYLAND_PROTOCOLS_DIR}/stable/xdg-shell/xdg-shell.xml)
  set(xdg_out ${PROJECT_BINARY_DIR}/generated/wayland)
  file(MAKE_DIRECTORY ${xdg_out})
  add_custom_command(OUTPUT ${xdg_out}/xdg-shell-client-protocol.h ${xdg_out}/xdg-shell-protocol.c
    COMMAND ${WAYLAND_SCANNER} client-header ${xdg_xml} ${xdg_out}/xdg-shell-client-protocol.h
    COMMAND ${WAYLAND_SCANNER} private-code ${xdg_xml} ${xdg_out}/xdg-shell-protocol.c
    DEPENDS ${xdg_xml} VERBATIM)
  target_sources(stripview_platform PRIVATE ${xdg_out}/xdg-shell-protocol.c ${xdg_out}/xdg-shell-client-protocol.h)
  target_include_directories(stripview_platform PRIVATE ${xdg_out})
  target_link_libraries(stripview_platform PRIVATE PkgConfig::WAYLAND)
endif()

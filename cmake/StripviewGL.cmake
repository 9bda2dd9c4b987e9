# stripview::EGL and stripview::GLESv2: the EGL and GLES 2 libraries as imported targets,
# found by name (Mesa's libEGL / libGLESv2, a board vendor's, or nothing under Emscripten,
# where WebGL comes with the runtime). Included by the build and by an installed
# stripviewConfig.cmake, so an embedding program links the libraries of its own machine.
if(TARGET stripview::GLESv2)
  return()
endif()
add_library(stripview::EGL INTERFACE IMPORTED GLOBAL)
add_library(stripview::GLESv2 INTERFACE IMPORTED GLOBAL)
if(NOT EMSCRIPTEN)
  find_library(STRIPVIEW_EGL_LIBRARY EGL REQUIRED)
  find_library(STRIPVIEW_GLESV2_LIBRARY GLESv2 REQUIRED)
  find_path(STRIPVIEW_GL_INCLUDE_DIR GLES2/gl2.h REQUIRED)
  set_target_properties(stripview::EGL PROPERTIES INTERFACE_LINK_LIBRARIES "${STRIPVIEW_EGL_LIBRARY}"
                                                  INTERFACE_INCLUDE_DIRECTORIES "${STRIPVIEW_GL_INCLUDE_DIR}")
  set_target_properties(stripview::GLESv2 PROPERTIES INTERFACE_LINK_LIBRARIES "${STRIPVIEW_GLESV2_LIBRARY}"
                                                     INTERFACE_INCLUDE_DIRECTORIES "${STRIPVIEW_GL_INCLUDE_DIR}")
endif()

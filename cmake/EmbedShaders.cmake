# Embeds every shaders/*.vert and shaders/*.frag into the static library stripview_shaders:
#
#   #include "shaders/embedded_shaders.hpp"
#   const char* vs = stripview::shaders::strip_vert;        // file name, "." -> "_"
#   const char* fs = stripview::shaders::shaderSource("strip.frag");   // nullptr if unknown
#
# Generated at build time by cmake/EmbedShadersScript.cmake (pure CMake, so it runs the same
# under emcmake) into ${PROJECT_BINARY_DIR}/generated/shaders/embedded_shaders.{hpp,cpp}. The
# outputs are rewritten only when their content changes, so editing one shader recompiles
# only embedded_shaders.cpp, and nothing that includes the header unless a file is added or
# removed. The glob is CONFIGURE_DEPENDS: a new shader file is picked up by the next build.

file(GLOB STRIPVIEW_SHADER_FILES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/shaders/*.vert
     ${PROJECT_SOURCE_DIR}/shaders/*.frag)
list(SORT STRIPVIEW_SHADER_FILES)

set(_shaders_out ${PROJECT_BINARY_DIR}/generated/shaders)
set(_shaders_list ${_shaders_out}/shader_files.cmake)
set(_shaders_script ${CMAKE_CURRENT_LIST_DIR}/EmbedShadersScript.cmake)

# The file list reaches the build step through a file (a ;-list on a command line is split by
# the shell under some generators); file(CONFIGURE) leaves it untouched when unchanged.
file(CONFIGURE OUTPUT ${_shaders_list}
     CONTENT "set(SHADER_FILES \"@STRIPVIEW_SHADER_FILES@\")\n" @ONLY)

# The stamp is the rule's real output, always touched; the sources are byproducts that the
# script rewrites only when their content changed (so their timestamps only move then). The
# stamp sits beside them: removing generated/shaders/ (or the stamp) regenerates everything.
add_custom_command(
  OUTPUT ${_shaders_out}/embedded_shaders.stamp
  BYPRODUCTS ${_shaders_out}/embedded_shaders.hpp ${_shaders_out}/embedded_shaders.cpp
  COMMAND ${CMAKE_COMMAND} -DLIST_FILE=${_shaders_list} -DOUT_DIR=${_shaders_out}
          -P ${_shaders_script}
  COMMAND ${CMAKE_COMMAND} -E touch ${_shaders_out}/embedded_shaders.stamp
  DEPENDS ${STRIPVIEW_SHADER_FILES} ${_shaders_list} ${_shaders_script}
  COMMENT "Embedding shaders/*.vert, *.frag"
  VERBATIM)

add_library(stripview_shaders STATIC
  ${_shaders_out}/embedded_shaders.cpp ${_shaders_out}/embedded_shaders.hpp
  ${_shaders_out}/embedded_shaders.stamp)
set_target_properties(stripview_shaders PROPERTIES EXPORT_NAME shaders)
target_include_directories(stripview_shaders PUBLIC $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/generated>
                                                    $<INSTALL_INTERFACE:include/stripview>)

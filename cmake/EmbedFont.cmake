# The text font (image/font.hpp): DejaVu Sans (Debian fonts-dejavu-core), found at configure
# time and embedded into stripview_image at build time, so no binary (native, board, wasm)
# looks for a font file at run time. -DSTRIPVIEW_FONT=/path/to/font.ttf takes another.
# The text backend: stb_truetype (libstb-dev, a header) by default everywhere, so that the
# browser (no Emscripten port can be downloaded here), the boards and the native binaries
# draw the same text pixels: with FreeType natively, the page's picture of a state with the
# legend and the chain map differed from native render's in 0.68 % of its pixels (986 of
# 480x300 over 24, the text's edges; the goal is 0.5 %), with stb on both in none of the
# test's count. -DSTRIPVIEW_FONT_BACKEND=freetype (Debian libfreetype-dev) draws the same
# API, outlines and metrics through FreeType; scripts/test.sh's sanitizer build uses it, so
# both are tested.
find_file(STRIPVIEW_FONT DejaVuSans.ttf
          PATHS /usr/share/fonts/truetype/dejavu /usr/share/fonts/TTF /usr/share/fonts/dejavu
          NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH DOC "The TrueType font of the pictures' text")
if(NOT STRIPVIEW_FONT OR NOT EXISTS "${STRIPVIEW_FONT}")
  message(FATAL_ERROR "DejaVuSans.ttf not found: install fonts-dejavu-core or set STRIPVIEW_FONT")
endif()
set(STRIPVIEW_FONT_BACKEND stb CACHE STRING "Text rasteriser: freetype or stb (stb_truetype)")
set_property(CACHE STRIPVIEW_FONT_BACKEND PROPERTY STRINGS freetype stb)
if(STRIPVIEW_FONT_BACKEND STREQUAL "freetype")
  find_package(Freetype REQUIRED)
elseif(NOT STRIPVIEW_FONT_BACKEND STREQUAL "stb")
  message(FATAL_ERROR "stripview: STRIPVIEW_FONT_BACKEND is freetype or stb, not '${STRIPVIEW_FONT_BACKEND}'")
endif()

set(STRIPVIEW_FONT_CPP ${PROJECT_BINARY_DIR}/generated/font_data.cpp)
add_custom_command(
  OUTPUT ${STRIPVIEW_FONT_CPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${STRIPVIEW_FONT} -DOUT=${STRIPVIEW_FONT_CPP} -P ${CMAKE_CURRENT_LIST_DIR}/EmbedFontScript.cmake
  DEPENDS ${STRIPVIEW_FONT} ${CMAKE_CURRENT_LIST_DIR}/EmbedFontScript.cmake
  COMMENT "Embedding the font ${STRIPVIEW_FONT}"
  VERBATIM)

# stripview_font_backend(TARGET): the backend's library and its define (STRIPVIEW_FONT_FREETYPE).
function(stripview_font_backend target)
  if(STRIPVIEW_FONT_BACKEND STREQUAL "freetype")
    target_link_libraries(${target} PRIVATE Freetype::Freetype)
    target_compile_definitions(${target} PRIVATE STRIPVIEW_FONT_FREETYPE=1)
  else()
    target_compile_definitions(${target} PRIVATE STRIPVIEW_FONT_FREETYPE=0)
  endif()
endfunction()
# stripview_font(TARGET): the font's bytes and the backend into the image layer.
function(stripview_font target)
  target_sources(${target} PRIVATE ${STRIPVIEW_FONT_CPP})
  stripview_font_backend(${target})
endfunction()
# stripview_font_test(TARGET): a test that rasterises with the backend's library directly.
function(stripview_font_test target)
  target_include_directories(${target} PRIVATE ${STB_INCLUDE_DIR})
  stripview_font_backend(${target})
endfunction()

# The browser viewer (emcmake only): build-web/site/ is a static folder any server can host:
# index.html, viewer.js, viewer.css (this folder, copied) + stripview.js, stripview.wasm.
set(STRIPVIEW_WEB_DIR ${PROJECT_BINARY_DIR}/site)

add_executable(stripview_web main.cpp analysis.cpp format.cpp)
target_include_directories(stripview_web PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(stripview_web PRIVATE stripview_viewer stripview_platform)
set_target_properties(stripview_web PROPERTIES
  OUTPUT_NAME stripview
  RUNTIME_OUTPUT_DIRECTORY ${STRIPVIEW_WEB_DIR})
# MODULARIZE: one factory (createStripview) and no globals beside it, so the page's own
# script names cannot clash with the runtime's (platform notes: a page variable `out` broke
# a non-modular build). WebGL 1 is the baseline; WebGL 2 is linked in for ?webgl=2.
target_link_options(stripview_web PRIVATE
  -sMODULARIZE=1
  -sEXPORT_NAME=createStripview
  -sENVIRONMENT=web
  -sALLOW_MEMORY_GROWTH=1
  -sMIN_WEBGL_VERSION=1
  -sMAX_WEBGL_VERSION=2
  "-sEXPORTED_FUNCTIONS=_malloc,_free"
  "-sEXPORTED_RUNTIME_METHODS=ccall,cwrap,UTF8ToString,HEAPU8")

# The page: copied on every build when changed (configure_file would need a re-configure).
set(_web_assets index.html viewer.js files.js controls.js video.js viewer.css plots.js chain-map.js plots.css compare.js)
set(_web_copies "")
foreach(asset ${_web_assets})
  add_custom_command(
    OUTPUT ${STRIPVIEW_WEB_DIR}/${asset}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${asset} ${STRIPVIEW_WEB_DIR}/${asset}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${asset}
    VERBATIM)
  list(APPEND _web_copies ${STRIPVIEW_WEB_DIR}/${asset})
endforeach()
# Record video's muxers, bundled from web/node_modules (`npm ci --prefix web`, pinned in
# web/package-lock.json): their single-file UMD builds are loaded by the page as plain
# scripts, so nothing is fetched at run time and nothing is vendored in git.
foreach(muxer mp4-muxer webm-muxer)
  set(_built ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/${muxer}/build/${muxer}.js)
  if(NOT EXISTS ${_built})
    message(FATAL_ERROR "${_built} is missing: run `npm ci --prefix web` (the web viewer bundles ${muxer})")
  endif()
  add_custom_command(
    OUTPUT ${STRIPVIEW_WEB_DIR}/${muxer}.js
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_built} ${STRIPVIEW_WEB_DIR}/${muxer}.js
    DEPENDS ${_built}
    VERBATIM)
  list(APPEND _web_copies ${STRIPVIEW_WEB_DIR}/${muxer}.js)
endforeach()
# The plots panel's uPlot (web/package.json), its minified build and style sheet.
foreach(built uPlot.iife.min.js uPlot.min.css)
  set(_built ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/uplot/dist/${built})
  if(NOT EXISTS ${_built})
    message(FATAL_ERROR "${_built} is missing: run `npm ci --prefix web` (the web viewer bundles uPlot)")
  endif()
  add_custom_command(
    OUTPUT ${STRIPVIEW_WEB_DIR}/${built}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_built} ${STRIPVIEW_WEB_DIR}/${built}
    DEPENDS ${_built}
    VERBATIM)
  list(APPEND _web_copies ${STRIPVIEW_WEB_DIR}/${built})
endforeach()
add_custom_target(stripview_web_page ALL DEPENDS ${_web_copies})
add_dependencies(stripview_web stripview_web_page)

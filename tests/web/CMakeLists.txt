# Emscripten build only (emcmake): the CPU test suite, tests/cpu, compiled to WebAssembly and
# run under Node, so the core, chain and image code are shown to give the same numbers in the
# browser build as natively. GoogleTest has no Debian wasm build: it is compiled here from
# Debian's own sources (libgtest-dev ships them in /usr/src/googletest).
#
# The browser tests of the viewer (node --test in this folder) are run by scripts/test-web.sh.
set(_gtest_src /usr/src/googletest)
if(NOT EXISTS ${_gtest_src}/CMakeLists.txt)
  message(FATAL_ERROR "${_gtest_src} missing: run scripts/deps.sh (Debian libgtest-dev)")
endif()
set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
set(gtest_disable_pthreads ON CACHE BOOL "" FORCE)  # no threads in this wasm build
add_subdirectory(${_gtest_src} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)

file(GLOB cpu_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/cpu/*.cpp)
add_executable(stripview_cpu_tests_wasm ${cpu_tests})
target_include_directories(stripview_cpu_tests_wasm PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(stripview_cpu_tests_wasm PRIVATE stripview_io stripview_chain stripview_render stripview_viewer gtest_main)
stripview_unity(stripview_cpu_tests_wasm)
stripview_test_code(stripview_cpu_tests_wasm)
stripview_font_test(stripview_cpu_tests_wasm)  # test_font.cpp: stb_truetype directly
target_compile_definitions(stripview_cpu_tests_wasm PRIVATE
  STRIPVIEW_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
# NODERAWFS: the tests read tests/data and write temporary files on the real file system.
target_link_options(stripview_cpu_tests_wasm PRIVATE
  -sNODERAWFS=1
  -sENVIRONMENT=node
  -sALLOW_MEMORY_GROWTH=1
  -sEXIT_RUNTIME=1
  -sTOTAL_STACK=16777216
  -sINITIAL_MEMORY=67108864)
# Node 18+ has a global fetch that Emscripten 3.1.6's loader mistakes for a browser's.
add_test(NAME cpu_tests.wasm
         COMMAND node --no-experimental-fetch $<TARGET_FILE:stripview_cpu_tests_wasm>
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(cpu_tests.wasm PROPERTIES LABELS wasm TIMEOUT 900)

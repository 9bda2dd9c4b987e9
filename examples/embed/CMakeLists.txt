# A program of its own that embeds the stripview viewer: it makes its own headless EGL
# context and framebuffer and has the viewer draw the demo chain into them. Built against an
# installed stripview:
#   cmake --install build --prefix /opt/stripview
#   cmake -S examples/embed -B build-embed -DCMAKE_PREFIX_PATH=/opt/stripview
#   cmake --build build-embed && build-embed/embed_chain chain.png 0.5 200
cmake_minimum_required(VERSION 3.20)
project(stripview_embed_example LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

# Or stripview's source tree built with this program: -DSTRIPVIEW_SOURCE_DIR=/path/to/stripview
# (its libraries only: the CLI, tests and benchmarks are off in a subproject).
if(STRIPVIEW_SOURCE_DIR)
  add_subdirectory(${STRIPVIEW_SOURCE_DIR} stripview EXCLUDE_FROM_ALL)
else()
  find_package(stripview 0.1 REQUIRED)
endif()
add_executable(embed_chain main.cpp)
target_link_libraries(embed_chain PRIVATE stripview::viewer stripview::EGL)

# The browser build (emcmake cmake -S . -B build-web), included by the top-level CMakeLists
# in place of the find_package calls of the native build.
#
# - glm, nlohmann-json, stb, fmt and fast_float are header-only Debian packages in
#   /usr/include (fmt used as FMT_HEADER_ONLY). Emscripten's toolchain finds packages only in its own
#   sysroot, and -I/usr/include would put glibc's headers before Emscripten's libc, so each
#   library's own folder is linked into generated/host-headers/ and that alone is the include
#   path (the same headers as native).
# - C++ exceptions: the code reports bad input by throwing (FormatError, InputError, GlError);
#   Emscripten's default aborts on throw, -fexceptions catches (its prebuilt libc++-except).
# - Debian's emcc runs its JS optimizer (-O1 and above) with node, which finds Debian's
#   node-acorn only through NODE_PATH=/usr/share/nodejs; links get it here, so a plain
#   `cmake --build` works without it in the environment.
# - Its libc++ 13 has no floating-point std::to_chars: numbers are written through {fmt}
#   (io/number_format.hpp), header-only as natively.

set(_host_headers ${PROJECT_BINARY_DIR}/generated/host-headers)
file(MAKE_DIRECTORY ${_host_headers})
foreach(dir glm nlohmann stb fmt fast_float)
  if(NOT EXISTS /usr/include/${dir})
    message(FATAL_ERROR "/usr/include/${dir} missing: run scripts/deps.sh (Debian libglm-dev, "
                        "nlohmann-json3-dev, libstb-dev, libfmt-dev, libfast-float-dev)")
  endif()
  if(NOT EXISTS ${_host_headers}/${dir})
    file(CREATE_LINK /usr/include/${dir} ${_host_headers}/${dir} SYMBOLIC)
  endif()
endforeach()

set(STB_INCLUDE_DIR ${_host_headers}/stb)
set(FMT_INCLUDE_DIR ${_host_headers})
set(FAST_FLOAT_INCLUDE_DIR ${_host_headers})
foreach(lib glm::glm nlohmann_json::nlohmann_json)
  add_library(${lib} INTERFACE IMPORTED)
  set_target_properties(${lib} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${_host_headers})
endforeach()

add_compile_options(-fexceptions)
add_link_options(-fexceptions)

if(EXISTS /usr/share/nodejs/acorn)
  set_property(GLOBAL PROPERTY RULE_LAUNCH_LINK "${CMAKE_COMMAND} -E env NODE_PATH=/usr/share/nodejs")
endif()

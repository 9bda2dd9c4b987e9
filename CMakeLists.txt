cmake_minimum_required(VERSION 3.20)
project(stripview VERSION 0.1.0 LANGUAGES CXX)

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

find_package(glm REQUIRED)

# --- core: the strip kinematics, standard C++17 + GLM only (also built by em++) -------------
add_library(stripview_core STATIC src/core/strip.cpp)
target_include_directories(stripview_core PUBLIC src)
target_link_libraries(stripview_core PUBLIC glm::glm)

# --- io: JSON inputs shared by the CLI, scenes and tests ---------------------------------
find_package(nlohmann_json 3 REQUIRED)
add_library(stripview_io STATIC src/io/json_input.cpp)
target_link_libraries(stripview_io PUBLIC stripview_core nlohmann_json::nlohmann_json)

# --- the command line -------------------------------------------------------------------
find_package(CLI11 REQUIRED)
add_executable(stripview src/app/main.cpp src/app/deform_command.cpp)
target_link_libraries(stripview PRIVATE stripview_io CLI11::CLI11)

if(STRIPVIEW_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(STRIPVIEW_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: micro-benchmarks are not built")
  endif()
endif()

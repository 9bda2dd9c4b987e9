find_package(GTest REQUIRED)
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
include(GoogleTest)

# CPU tests: no GL, run everywhere (also under the sanitizers).
add_executable(stripview_cpu_tests
  cpu/test_vectors.cpp
  cpu/test_kinematics.cpp
  cpu/test_json_input.cpp)
target_link_libraries(stripview_cpu_tests PRIVATE stripview_io GTest::gtest_main)
target_compile_definitions(stripview_cpu_tests PRIVATE
  STRIPVIEW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(stripview_cpu_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cpu)

# CLI tests: run the real binary with stdin/stdout/stderr and exit status.
add_executable(stripview_cli_tests cli/test_deform_cli.cpp)
target_link_libraries(stripview_cli_tests PRIVATE stripview_io GTest::gtest_main)
target_compile_definitions(stripview_cli_tests PRIVATE
  STRIPVIEW_BIN="$<TARGET_FILE:stripview>"
  STRIPVIEW_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_dependencies(stripview_cli_tests stripview)
gtest_discover_tests(stripview_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cpu)

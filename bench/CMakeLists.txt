add_executable(stripview_bench_core bench_core.cpp)
target_link_libraries(stripview_bench_core PRIVATE stripview_core benchmark::benchmark)

# The CPU side of a frame at 1000 plates: interpolation, zoom + packing, the CPU deform path.
if(TARGET stripview_render AND TARGET stripview_chain)
  add_executable(stripview_bench_frame bench_frame.cpp)
  target_link_libraries(stripview_bench_frame PRIVATE stripview_render stripview_chain benchmark::benchmark)
endif()

# The analysis passes over a large results file: a one-plate history vs a full envelope pass.
if(TARGET stripview_analysis)
  add_executable(stripview_bench_analysis bench_analysis.cpp)
  target_link_libraries(stripview_bench_analysis PRIVATE stripview_analysis)
endif()

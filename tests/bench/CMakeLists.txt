# One Google Benchmark executable per layer; run them from the build folder, e.g.
#   build/tests/bench/landsite_bench_io --benchmark_counters_tabular=true
add_executable(landsite_bench_io DataSetBench.cpp)
target_link_libraries(landsite_bench_io PRIVATE landsite_io lzf benchmark::benchmark benchmark::benchmark_main)

# The analysis of chapter IV against the thesis's Tables 2 and 3 (docs/analysis.md).
add_executable(landsite_bench_analysis AnalysisBench.cpp)
target_link_libraries(landsite_bench_analysis PRIVATE landsite_analysis benchmark::benchmark benchmark::benchmark_main)

# Capture + stereo + analysis frames per second at 640x480, BM and SGBM (docs/performance.md,
# "Stereo and capture").
if(TARGET landsite_capture AND TARGET landsite_analysis)
  add_executable(landsite_bench_stereo StereoBench.cpp)
  target_link_libraries(landsite_bench_stereo PRIVATE landsite_capture landsite_stereo landsite_analysis
    benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(landsite_bench_stereo PRIVATE LANDSITE_SOURCE_DIR="${LANDSITE_SOURCE_DIR}")
endif()

# One Google Benchmark executable per layer; run them from the build folder, e.g.
#   build/tests/bench/landsite_bench_io --benchmark_counters_tabular=true
add_executable(landsite_bench_io DataSetBench.cpp)
target_link_libraries(landsite_bench_io PRIVATE landsite_io benchmark::benchmark benchmark::benchmark_main)

# The analysis of chapter IV against the thesis's Tables 2 and 3 (docs/analysis.md).
add_executable(landsite_bench_analysis AnalysisBench.cpp)
target_link_libraries(landsite_bench_analysis PRIVATE landsite_analysis benchmark::benchmark benchmark::benchmark_main)

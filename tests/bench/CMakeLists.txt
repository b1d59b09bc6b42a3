# One Google Benchmark executable per layer; run them from the build folder, e.g.
#   build/tests/bench/landsite_bench_io --benchmark_counters_tabular=true
add_executable(landsite_bench_io DataSetBench.cpp)
target_link_libraries(landsite_bench_io PRIVATE landsite_io lzf benchmark::benchmark benchmark::benchmark_main)

# The analysis of chapter IV against the thesis's Tables 2 and 3 (docs/analysis.md).
add_executable(landsite_bench_analysis AnalysisBench.cpp)
target_link_libraries(landsite_bench_analysis PRIVATE landsite_analysis landsite_synth benchmark::benchmark benchmark::benchmark_main)

# Capture + stereo + analysis frames per second at 640x480, BM and SGBM (docs/performance.md,
# "Stereo and capture").
if(TARGET landsite_capture AND TARGET landsite_analysis)
  add_executable(landsite_bench_stereo StereoBench.cpp)
  target_link_libraries(landsite_bench_stereo PRIVATE landsite_capture landsite_stereo landsite_analysis
    benchmark::benchmark benchmark::benchmark_main)
  target_compile_definitions(landsite_bench_stereo PRIVATE LANDSITE_SOURCE_DIR="${LANDSITE_SOURCE_DIR}")
endif()

# The USB capture path's cost per frame against the emulated UVC camera (docs/performance.md,
# "USB capture"). umockdev redirects /sys and /dev only under its wrapper, so run it as
#   umockdev-wrapper build/tests/bench/landsite_usb_bench --benchmark_counters_tabular=true
# (without the wrapper it says so and exits with 1). Not built without umockdev.
pkg_check_modules(UMOCKDEV IMPORTED_TARGET umockdev-1.0)
if(TARGET landsite_capture AND UMOCKDEV_FOUND)
  add_executable(landsite_usb_bench UsbBench.cpp ${LANDSITE_SOURCE_DIR}/tests/capture/EmulatedUvcCamera.cpp)
  target_include_directories(landsite_usb_bench PRIVATE ${LANDSITE_SOURCE_DIR}/tests/capture)
  target_link_libraries(landsite_usb_bench PRIVATE landsite_capture PkgConfig::UMOCKDEV opencv_core opencv_imgproc
    benchmark::benchmark)
endif()

# Pixel tests through an EGL surfaceless context (Mesa llvmpipe here); they skip, saying why, on a
# machine with no EGL at all.
landsite_add_test(landsite_headless_tests
  SOURCES
    OffscreenContext_test.cpp
    OffscreenRender_test.cpp
  LIBS landsite_headless landsite_render landsite_analysis)

# Frame times of the renderer on clouds made in memory (docs/performance.md, "Rendering").
add_executable(landsite_render_bench RenderBench.cpp)
target_link_libraries(landsite_render_bench PRIVATE landsite_headless landsite_render)

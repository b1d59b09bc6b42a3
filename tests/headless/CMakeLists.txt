# Pixel tests through an EGL surfaceless context (Mesa llvmpipe here); they skip, saying why, on a
# machine with no EGL at all. The *Pass_test and PickTarget_test files draw with one of the
# renderer's passes at a time (private headers in src/render); OffscreenRender_test draws whole views.
landsite_add_test(landsite_headless_tests
  SOURCES
    CellQuadPass_test.cpp
    ColorBarPass_test.cpp
    MarkPass_test.cpp
    MultisampledFramebuffer_test.cpp
    OffscreenContext_test.cpp
    OffscreenRender_test.cpp
    PickTarget_test.cpp
    PointPass_test.cpp
    RankLabelPass_test.cpp
    RingPass_test.cpp
    VertexStream_test.cpp
    WindowTexturePass_test.cpp
  LIBS landsite_headless landsite_render landsite_analysis)
target_include_directories(landsite_headless_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/render)

# Frame times of the renderer on clouds made in memory (docs/performance.md, "Rendering").
add_executable(landsite_render_bench RenderBench.cpp)
target_link_libraries(landsite_render_bench PRIVATE landsite_headless landsite_render)

# The renderer's GL-free half: view model, colours, legend, font, camera, the built-in shaders'
# text, and the vertices and picking arithmetic of the GL passes (their private headers are in
# src/render). No GPU, no EGL.
landsite_add_test(landsite_render_tests
  SOURCES
    BitmapFont_test.cpp
    Camera_test.cpp
    CellPicking_test.cpp
    ColorBarImage_test.cpp
    ColorMap_test.cpp
    ImageView_test.cpp
    PlanePatch_test.cpp
    QuadGeometry_test.cpp
    RankLabel_test.cpp
    MarkGeometry_test.cpp
    RingGeometry_test.cpp
    Shaders_test.cpp
    ViewModel_test.cpp
    ViewTransforms_test.cpp
    WindowGeometry_test.cpp
  LIBS landsite_render)
target_include_directories(landsite_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/render)

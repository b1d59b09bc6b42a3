# The renderer's GL-free half: view model, colours, legend, font, camera, the built-in shaders'
# text. No GPU, no EGL.
landsite_add_test(landsite_render_tests
  SOURCES
    BitmapFont_test.cpp
    Camera_test.cpp
    ColorBarImage_test.cpp
    ColorMap_test.cpp
    RankLabel_test.cpp
    Shaders_test.cpp
    ViewModel_test.cpp
  LIBS landsite_render)

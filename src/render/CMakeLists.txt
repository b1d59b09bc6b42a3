# The renderer: a GL-free view model (which cells, colours, legend) and the OpenGL 3.3 core back
# end that draws it. libepoxy resolves the GL entry points for whatever context is current (GLFW's
# or EGL's), so this library links no window system.
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(glm CONFIG QUIET)
add_library(landsite_render STATIC
  BitmapFont.cpp
  Camera.cpp
  ColorBarImage.cpp
  ColorMap.cpp
  RankLabel.cpp
  Renderer.cpp
  SceneBuffers.cpp
  ShaderProgram.cpp
  ViewModel.cpp
  ViewState.cpp)
target_include_directories(landsite_render PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(landsite_render PUBLIC landsite_core PkgConfig::EPOXY)
if(TARGET glm::glm)
  target_link_libraries(landsite_render PUBLIC glm::glm)
endif()
if(TARGET landsite_analysis)
  target_link_libraries(landsite_render PUBLIC landsite_analysis)
endif()

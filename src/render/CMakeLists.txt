# The renderer: a GL-free view model (which cells, colours, legend) and the OpenGL 3.3 core back
# end that draws it. libepoxy resolves the GL entry points for whatever context is current (GLFW's
# or EGL's), so this library links no window system.
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
find_package(glm CONFIG QUIET)

# The GLSL files, compiled in as a generated table (include/landsite/render/Shaders.h) so that an
# installed landsite reads no file at run time. The glob is checked at every build, so a new
# shader joins the table; an edited one regenerates it.
file(GLOB LANDSITE_SHADER_FILES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
set(LANDSITE_SHADER_TABLE ${CMAKE_CURRENT_BINARY_DIR}/ShaderTable.cpp)
add_custom_command(
  OUTPUT ${LANDSITE_SHADER_TABLE}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${LANDSITE_SHADER_TABLE} "-DSHADERS=${LANDSITE_SHADER_FILES}"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${LANDSITE_SHADER_FILES} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Compiling shaders/ into the renderer"
  VERBATIM)

# Renderer.cpp orchestrates the GL passes, one file per thing drawn (CellQuadPass, PointPass,
# RingPass, MarkPass, RankLabelPass, ColorBarPass, WindowTexturePass) and picking's PickTarget; the
# vertices they draw come from GL-free files (QuadGeometry, RingGeometry, MarkGeometry, WindowGeometry,
# ViewTransforms, CellPicking) that tests/render checks without a GPU; VertexStream holds the
# vertices a pass streams to the GL each frame.
add_library(landsite_render STATIC
  BitmapFont.cpp
  Camera.cpp
  MultisampledFramebuffer.cpp
  CellPicking.cpp
  CellQuadPass.cpp
  ColorBarImage.cpp
  ColorBarPass.cpp
  ColorMap.cpp
  ImageView.cpp
  MarkGeometry.cpp
  MarkPass.cpp
  PickTarget.cpp
  PlanePatch.cpp
  PointPass.cpp
  QuadGeometry.cpp
  RankLabel.cpp
  RankLabelPass.cpp
  Renderer.cpp
  RingGeometry.cpp
  RingPass.cpp
  SceneBuffers.cpp
  ShaderProgram.cpp
  Shaders.cpp
  ${LANDSITE_SHADER_TABLE}
  ViewModel.cpp
  ViewState.cpp
  VertexStream.cpp
  ViewTransforms.cpp
  WindowGeometry.cpp
  WindowTexturePass.cpp)
target_include_directories(landsite_render PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(landsite_render PUBLIC landsite_core PkgConfig::EPOXY)
if(TARGET glm::glm)
  target_link_libraries(landsite_render PUBLIC glm::glm)
endif()
if(TARGET landsite_analysis)
  target_link_libraries(landsite_render PUBLIC landsite_analysis)
endif()

# The viewer application: Table 1's input mapping and the view-state logic (pure, tested without a
# window), the session that loads and analyses off the render thread, and the GLFW window with its
# Dear ImGui panel. Debian's libimgui-dev is a static library with the GLFW and OpenGL 3 back ends.
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
add_library(landsite_app STATIC
  CellSummary.cpp
  FolderListing.cpp
  InputMap.cpp
  OffscreenTarget.cpp
  PanelAnalysisSection.cpp
  PanelFileSection.cpp
  PanelKeyTable.cpp
  PanelLayer.cpp
  PanelMessages.cpp
  PanelSelectionSection.cpp
  PanelStyle.cpp
  PanelTimingSection.cpp
  PanelViewSection.cpp
  PanelWidgets.cpp
  Screenshot.cpp
  Selection.cpp
  Viewer.cpp
  ViewerInput.cpp
  ViewerOptions.cpp
  ViewerPanel.cpp
  ViewerSession.cpp
  ViewerWindow.cpp
  ViewStateJson.cpp)
target_include_directories(landsite_app PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(landsite_app
  PUBLIC landsite_render landsite_capture landsite_report landsite_analysis landsite_io landsite_core nlohmann_json::nlohmann_json
         Threads::Threads PkgConfig::GLFW3
  PRIVATE PkgConfig::IMGUI PkgConfig::EPOXY opencv_core opencv_imgproc ${CMAKE_DL_LIBS})

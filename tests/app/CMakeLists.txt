landsite_add_test(landsite_app_tests
  SOURCES
    CellSummary_test.cpp
    FolderListing_test.cpp
    InputMap_test.cpp
    LatestJobRunner_test.cpp
    PanelAnalysisSection_test.cpp
    PanelFileSection_test.cpp
    PanelKeyTable_test.cpp
    PanelLayer_test.cpp
    PanelMessages_test.cpp
    PanelSelectionSection_test.cpp
    PanelStyle_test.cpp
    PanelTimingSection_test.cpp
    PanelViewSection_test.cpp
    PanelWidgets_test.cpp
    Screenshot_test.cpp
    Selection_test.cpp
    ViewStateJson_test.cpp
    Viewer_test.cpp
    ViewerInput_test.cpp
    ViewerOptions_test.cpp
    ViewerPanel_test.cpp
    ViewerSession_test.cpp
  LIBS landsite_app landsite_headless landsite_io opencv_core opencv_imgcodecs)
# The panel's files are private to app (src/app); their tests draw them in a headless ImGui
# context (HeadlessImGui.h), so they see app's own headers and ImGui's.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
target_include_directories(landsite_app_tests PRIVATE ${LANDSITE_SOURCE_DIR}/src/app)
target_link_libraries(landsite_app_tests PRIVATE PkgConfig::IMGUI)

# The real window under Xvfb: runs the landsite executable, so it is built first. Made by hand
# rather than with landsite_add_test for two more properties: one Xvfb test at a time (xvfb-run -a
# can hand two servers started together the same display) and a time limit.
add_executable(landsite_app_window_tests ViewerWindow_test.cpp)
target_link_libraries(landsite_app_window_tests PRIVATE landsite_io landsite_render nlohmann_json::nlohmann_json
  opencv_core opencv_imgproc opencv_imgcodecs GTest::gtest GTest::gtest_main)
target_include_directories(landsite_app_window_tests PRIVATE ${LANDSITE_SOURCE_DIR}/tests)
target_compile_definitions(landsite_app_window_tests PRIVATE
  LANDSITE_SOURCE_DIR="${LANDSITE_SOURCE_DIR}" LANDSITE_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(landsite_app_window_tests landsite)
# Drops files on the window through XDND, which xdotool cannot do (the drop test skips without it).
find_package(X11)
if(TARGET X11::X11)
  add_executable(landsite_xdnd_drop XdndDrop.cpp)
  target_link_libraries(landsite_xdnd_drop PRIVATE X11::X11)
  add_dependencies(landsite_app_window_tests landsite_xdnd_drop)
  target_compile_definitions(landsite_app_window_tests PRIVATE LANDSITE_XDND_DROP="$<TARGET_FILE:landsite_xdnd_drop>")
endif()
gtest_discover_tests(landsite_app_window_tests DISCOVERY_TIMEOUT 60
  PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 240 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

landsite_add_test(landsite_app_tests
  SOURCES
    CellSummary_test.cpp
    FolderListing_test.cpp
    InputMap_test.cpp
    LatestJobRunner_test.cpp
    Screenshot_test.cpp
    Selection_test.cpp
    ViewStateJson_test.cpp
    Viewer_test.cpp
    ViewerOptions_test.cpp
    ViewerSession_test.cpp
  LIBS landsite_app landsite_io opencv_core opencv_imgcodecs)

# The real window under Xvfb: runs the landsite executable, so it is built first.
landsite_add_test(landsite_app_window_tests
  SOURCES ViewerWindow_test.cpp
  LIBS landsite_io landsite_render nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs)
add_dependencies(landsite_app_window_tests landsite)

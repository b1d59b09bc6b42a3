landsite_add_test(landsite_report_tests
  SOURCES Report_test.cpp Overlay_test.cpp
  LIBS landsite_report opencv_core opencv_imgcodecs)

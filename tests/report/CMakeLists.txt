landsite_add_test(landsite_report_tests
  SOURCES Report_test.cpp Overlay_test.cpp
  LIBS landsite_report opencv_core opencv_imgcodecs)
landsite_add_test(landsite_sequence_report_tests
  SOURCES SequenceReport_test.cpp
  LIBS landsite_report)

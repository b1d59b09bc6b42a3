add_library(landsite_report STATIC Report.cpp Overlay.cpp SequenceReport.cpp)
target_include_directories(landsite_report PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(landsite_report PUBLIC landsite_analysis landsite_io nlohmann_json::nlohmann_json
  PRIVATE opencv_core opencv_imgproc)

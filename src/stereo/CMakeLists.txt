# The stereo layer: calibration files, rectification, matching and reprojection to a Scene (OpenCV).
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
add_library(landsite_stereo STATIC
  ChessboardCalibration.cpp
  DisparityMatcher.cpp
  DisparityScores.cpp
  ImageFile.cpp
  Pfm.cpp
  Reprojection.cpp
  StereoCalibration.cpp
  StereoPipeline.cpp
  StereoRectifier.cpp)
target_include_directories(landsite_stereo PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(landsite_stereo
  PUBLIC landsite_core opencv_core
  PRIVATE landsite_io opencv_imgproc opencv_calib3d Threads::Threads)

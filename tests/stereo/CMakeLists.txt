landsite_add_test(landsite_stereo_tests
  SOURCES
    ChessboardCalibration_test.cpp
    DisparityMatcher_test.cpp
    DisparityScores_test.cpp
    ImageFile_test.cpp
    Pfm_test.cpp
    Reprojection_test.cpp
    StereoCalibration_test.cpp
    StereoPipeline_test.cpp
    StereoRectifier_test.cpp
    TexturelessWall_test.cpp
  LIBS landsite_stereo landsite_io opencv_core opencv_imgproc opencv_imgcodecs opencv_calib3d)

landsite_add_test(landsite_io_tests
  SOURCES DataSet_test.cpp AtomicFile_test.cpp OutputSet_test.cpp PointCloudFile_test.cpp DepthScene_test.cpp PosesFile_test.cpp
    ImageCodec_test.cpp VerticalFile_test.cpp
  LIBS landsite_io opencv_core opencv_imgcodecs lzf)

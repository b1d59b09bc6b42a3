landsite_add_test(landsite_capture_tests
  SOURCES
    FrameLayout_test.cpp
    FrameSources_test.cpp
    FrameToScene_test.cpp
    RawFrame_test.cpp
    ReplayFrameSource_test.cpp
    SimRigFrameSource_test.cpp
    SimRigRenderer_test.cpp
    UsbDevices_test.cpp
    UvcFrameSource_test.cpp
    V4l2FrameSource_test.cpp
  LIBS landsite_capture landsite_stereo landsite_io landsite_synth opencv_core opencv_imgproc opencv_imgcodecs)

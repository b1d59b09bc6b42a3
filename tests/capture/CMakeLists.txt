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

# The USB listing against buses emulated by umockdev (tests/capture/EmulatedUsb.h), and a UVC stereo
# camera that answers its URBs (EmulatedUvcCamera.h): run under umockdev-wrapper, which ctest puts
# before the test binary. Without umockdev the tests are not built.
pkg_check_modules(UMOCKDEV IMPORTED_TARGET umockdev-1.0)
find_program(UMOCKDEV_WRAPPER umockdev-wrapper)
if(UMOCKDEV_FOUND AND UMOCKDEV_WRAPPER)
  landsite_add_test(landsite_capture_usb_tests
    SOURCES UsbDevicesEmulated_test.cpp UvcCameraEmulated_test.cpp UvcCameraViewer_test.cpp EmulatedUvcCamera.cpp
    LIBS landsite_capture landsite_io PkgConfig::UMOCKDEV nlohmann_json::nlohmann_json opencv_core opencv_imgproc
         opencv_imgcodecs
    RUN_UNDER ${UMOCKDEV_WRAPPER}
    # UvcCameraViewer_test runs the viewer under xvfb-run -a, which can hand two servers started
    # together the same display: one Xvfb test at a time, as the window tests (tests/app).
    PROPERTIES RESOURCE_LOCK xvfb TIMEOUT 240)
  add_dependencies(landsite_capture_usb_tests landsite)
else()
  message(STATUS "umockdev not found: the emulated USB tests are not built (apt-get install umockdev libumockdev-dev)")
endif()

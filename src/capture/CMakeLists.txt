# The capture layer: frame sources (the simulated rig, libuvc cameras, V4L2 devices, replayed folders)
# and the pure frame-layout code they share. No OpenGL.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
pkg_check_modules(LIBUVC REQUIRED IMPORTED_TARGET libuvc)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
add_library(landsite_capture STATIC
  FrameLayout.cpp
  FrameSources.cpp
  FrameToScene.cpp
  RawFrame.cpp
  ReplayFrameSource.cpp
  SimRigFrameSource.cpp
  SimRigRenderer.cpp
  UsbDevices.cpp
  UvcFrameSource.cpp
  V4l2FrameSource.cpp)
target_include_directories(landsite_capture PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(landsite_capture
  PUBLIC landsite_stereo landsite_synth landsite_core opencv_core
  PRIVATE landsite_io opencv_imgproc opencv_imgcodecs opencv_videoio PkgConfig::LIBUVC PkgConfig::LIBUSB)

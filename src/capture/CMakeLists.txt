# The capture layer: frame sources (the simulated rig, libuvc cameras, V4L2 devices, replayed folders)
# and the pure frame-layout code they share. No OpenGL.
find_package(OpenCV REQUIRED COMPONENTS core imgproc videoio)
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
  PRIVATE landsite_io opencv_imgproc PkgConfig::LIBUVC PkgConfig::LIBUSB ${CMAKE_DL_LIBS})

# OpenCV's videoio, on which the V4L2 camera is read, loads about 240 shared libraries: it lives in a
# module, opened only when a V4L2 camera is (V4l2Camera.h): beside the landsite executable in the
# build, in LANDSITE_INSTALL_MODULEDIR once installed.
add_library(landsite_v4l2 MODULE V4l2CameraModule.cpp)
target_include_directories(landsite_v4l2 PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(landsite_v4l2 PRIVATE opencv_core opencv_videoio)
set_target_properties(landsite_v4l2 PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} PREFIX "lib")
install(TARGETS landsite_v4l2 LIBRARY DESTINATION ${LANDSITE_INSTALL_MODULEDIR})
add_dependencies(landsite_capture landsite_v4l2)

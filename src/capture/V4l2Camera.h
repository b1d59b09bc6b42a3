#pragma once
// What V4l2FrameSource needs of a V4L2 camera. The implementation, on OpenCV's videoio, is a module
// (liblandsite_v4l2.so, V4l2CameraModule.cpp) loaded when a V4L2 camera is first opened: videoio
// brings about 240 shared libraries (GStreamer, FFmpeg) whose loading cost every landsite command
// 0.16 s at start, though only `capture --source v4l2` and the viewer's live V4L2 source use them.
#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace landsite {

class V4l2Camera {
public:
    virtual ~V4l2Camera() = default;
    virtual bool open(const std::string& device) = 0;
    virtual void setFrameSize(int width, int height) = 0;
    virtual void setFps(double fps) = 0;
    virtual void keepCameraBytes() = 0;  // no conversion to colour: interleaved and Bayer frames
    // false with `error` set when the camera gave nothing
    virtual bool read(cv::Mat& frame, std::string& error) = 0;
    virtual int frameWidth() const = 0;
    virtual int frameHeight() const = 0;
};

// The module's one entry point.
extern "C" {
using MakeV4l2CameraFn = V4l2Camera* (*)();
}
inline constexpr const char* kV4l2CameraEntry = "landsite_make_v4l2_camera";
inline constexpr const char* kV4l2ModuleName = "liblandsite_v4l2.so";

// A camera from the module, found in $LANDSITE_MODULE_DIR, beside the running executable (the
// build tree's landsite), in ../lib/landsite from it (an installed landsite: the relative path
// is GNUInstallDirs' LIBDIR/landsite seen from BINDIR), or, for a program inside the build tree
// (a test), in the build tree. Throws DeviceError saying what is missing.
std::unique_ptr<V4l2Camera> loadV4l2Camera();

}  // namespace landsite

// The V4L2 camera on OpenCV's videoio, built as liblandsite_v4l2.so and loaded on demand
// (V4l2Camera.h).
#include <opencv2/videoio.hpp>

#include "V4l2Camera.h"

namespace landsite {
namespace {

class OpenCvV4l2Camera : public V4l2Camera {
public:
    bool open(const std::string& device) override {
        try {
            return capture_.open(device, cv::CAP_V4L2);
        } catch (const cv::Exception&) {
            return false;
        }
    }
    void setFrameSize(int width, int height) override {
        capture_.set(cv::CAP_PROP_FRAME_WIDTH, width);
        capture_.set(cv::CAP_PROP_FRAME_HEIGHT, height);
    }
    void setFps(double fps) override { capture_.set(cv::CAP_PROP_FPS, fps); }
    void keepCameraBytes() override { capture_.set(cv::CAP_PROP_CONVERT_RGB, 0); }
    bool read(cv::Mat& frame, std::string& error) override {
        try {
            return capture_.read(frame) && !frame.empty();
        } catch (const cv::Exception& e) {
            error = e.err;
            return false;
        }
    }
    int frameWidth() const override { return static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_WIDTH)); }
    int frameHeight() const override { return static_cast<int>(capture_.get(cv::CAP_PROP_FRAME_HEIGHT)); }

private:
    mutable cv::VideoCapture capture_;
};

}  // namespace
}  // namespace landsite

extern "C" __attribute__((visibility("default"))) landsite::V4l2Camera* landsite_make_v4l2_camera() {
    return new landsite::OpenCvV4l2Camera();
}

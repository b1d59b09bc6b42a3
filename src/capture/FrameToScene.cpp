#include "landsite/capture/FrameToScene.h"

#include <utility>

#include "landsite/core/Error.h"

namespace landsite {

FrameToScene::FrameToScene(StereoOptions options, std::filesystem::path calibration_file)
    : options_(std::move(options)), calibration_file_(std::move(calibration_file)) {}

const StereoPipeline& FrameToScene::pipelineFor(const StereoFrame& frame, const FrameSource& source) {
    const std::string key = !calibration_file_.empty()      ? calibration_file_.string()
                            : !frame.calibration_file.empty() ? frame.calibration_file
                                                              : "(source)";
    if (pipeline_ && key == pipeline_key_) return *pipeline_;
    StereoCalibration calibration;
    if (!calibration_file_.empty()) {
        calibration = readStereoCalibration(calibration_file_);
    } else if (!frame.calibration_file.empty()) {
        calibration = readStereoCalibration(frame.calibration_file);
    } else if (auto c = source.calibration()) {
        calibration = *c;
    } else {
        throw OptionsError("--calib FILE is needed: " + source.describe() + " has no calibration of its own");
    }
    pipeline_ = std::make_unique<StereoPipeline>(calibration, options_);
    pipeline_key_ = key;
    return *pipeline_;
}

FrameToScene::Result FrameToScene::convert(const StereoFrame& frame, const FrameSource& source) {
    Result result;
    if (frame.scene) {
        result.scene = *frame.scene;
        return result;
    }
    StereoResult r = pipelineFor(frame, source).process(frame.left, frame.right, frame.timestamp);
    result.scene = std::move(r.scene);
    result.times = r.times;
    return result;
}

}  // namespace landsite

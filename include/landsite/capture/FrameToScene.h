#pragma once
// A frame as a scene, as `landsite capture` and the viewer both make it: a replayed data set as it
// is, a stereo pair through the stereo pipeline with the calibration from --calib, else the
// frame's own file, else the source's. The pipeline (its rectification maps) is kept between
// frames that share a calibration, since making it costs more than a frame.
#include <filesystem>
#include <memory>
#include <string>

#include "landsite/capture/FrameSource.h"
#include "landsite/core/Scene.h"
#include "landsite/stereo/StereoPipeline.h"

namespace landsite {

class FrameToScene {
public:
    // `calibration_file`: the --calib override; empty: the frame's or the source's.
    FrameToScene(StereoOptions options, std::filesystem::path calibration_file = {});

    struct Result {
        Scene scene;
        StereoTimes times;  // zero for a replayed data set (no stereo stage)
    };
    // Throws OptionsError when no calibration is known (names --calib), InputError for a bad
    // calibration file or a pair the pipeline cannot take.
    Result convert(const StereoFrame& frame, const FrameSource& source);

private:
    const StereoPipeline& pipelineFor(const StereoFrame& frame, const FrameSource& source);

    StereoOptions options_;
    std::filesystem::path calibration_file_;
    std::unique_ptr<StereoPipeline> pipeline_;
    std::string pipeline_key_;  // which calibration pipeline_ was made from
};

}  // namespace landsite

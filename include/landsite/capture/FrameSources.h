#pragma once
// The --source spellings of `landsite capture` (and the viewer): sim, usb[:VID:PID],
// v4l2:/dev/videoN, replay:DIR.
#include <memory>
#include <string>

#include "landsite/capture/FrameSource.h"
#include "landsite/capture/ReplayFrameSource.h"
#include "landsite/capture/SimRigFrameSource.h"
#include "landsite/capture/UvcFrameSource.h"
#include "landsite/capture/V4l2FrameSource.h"

namespace landsite {

enum class SourceKind { Sim, Usb, V4l2, Replay };

struct SourceSpec {
    SourceKind kind = SourceKind::Sim;
    std::string argument;  // VID:PID, the device path or the folder; may be empty for sim and usb
};

// Throws OptionsError for an unknown kind or a missing argument.
SourceSpec parseSourceSpec(const std::string& text);

// Every source's settings; open uses the one the spec names (the spec's argument wins over them).
struct FrameSourceOptions {
    SimRigOptions sim;
    UvcOptions usb;
    V4l2Options v4l2;
    FrameFormat format;  // the frame layout of usb and v4l2 cameras
    bool loop = false;   // replay: start again after the last item
};

// Opens the source. Throws DeviceError (cameras) or InputError (replay folders) with what to do.
std::unique_ptr<FrameSource> openFrameSource(const SourceSpec& spec, FrameSourceOptions options);

}  // namespace landsite

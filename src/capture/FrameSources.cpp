#include "landsite/capture/FrameSources.h"

#include "landsite/capture/UsbDevices.h"
#include "landsite/core/Error.h"

namespace landsite {

SourceSpec parseSourceSpec(const std::string& text) {
    const auto colon = text.find(':');
    const std::string kind = text.substr(0, colon);
    const std::string argument = colon == std::string::npos ? std::string() : text.substr(colon + 1);
    SourceSpec spec;
    spec.argument = argument;
    if (kind == "sim") {
        spec.kind = SourceKind::Sim;
        if (!argument.empty()) throw OptionsError("--source sim takes no argument (use the --sim-* flags)");
    } else if (kind == "usb") {
        spec.kind = SourceKind::Usb;
        if (!argument.empty()) (void)parseUsbId(argument);  // checks the spelling now
    } else if (kind == "v4l2") {
        spec.kind = SourceKind::V4l2;
        if (argument.empty()) spec.argument = "/dev/video0";
    } else if (kind == "replay") {
        spec.kind = SourceKind::Replay;
        if (argument.empty()) throw OptionsError("--source replay needs a folder: replay:DIR");
    } else {
        throw OptionsError("--source must be sim, usb[:VID:PID], v4l2:/dev/videoN or replay:DIR, not '" + text + "'");
    }
    return spec;
}

std::unique_ptr<FrameSource> openFrameSource(const SourceSpec& spec, FrameSourceOptions o) {
    switch (spec.kind) {
        case SourceKind::Sim: return std::make_unique<SimRigFrameSource>(o.sim);
        case SourceKind::Usb:
            if (!spec.argument.empty()) std::tie(o.usb.vendor, o.usb.product) = parseUsbId(spec.argument);
            o.usb.format = o.format;
            return std::make_unique<UvcFrameSource>(o.usb);
        case SourceKind::V4l2:
            o.v4l2.device = spec.argument;
            o.v4l2.format = o.format;
            return std::make_unique<V4l2FrameSource>(o.v4l2);
        case SourceKind::Replay: return std::make_unique<ReplayFrameSource>(spec.argument, o.loop);
    }
    throw OptionsError("unknown source");
}

}  // namespace landsite

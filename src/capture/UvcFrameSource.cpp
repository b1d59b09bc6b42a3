#include "landsite/capture/UvcFrameSource.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <thread>
#include <vector>

#include <libusb.h>
#include <libuvc/libuvc.h>

#include "landsite/capture/DeviceError.h"
#include "landsite/capture/RawFrame.h"
#include "landsite/capture/UsbDevices.h"

namespace landsite {
namespace {

// GET_STATUS of an endpoint: device to host, standard, to an endpoint.
constexpr std::uint8_t kEndpointStatusRequest = 0x82;

std::string uvcError(uvc_error_t e) { return std::string(uvc_strerror(e)); }

std::optional<PixelCoding> codingOf(uvc_frame_format f) {
    switch (f) {
        case UVC_FRAME_FORMAT_YUYV: return PixelCoding::Yuyv;
        case UVC_FRAME_FORMAT_UYVY: return PixelCoding::Uyvy;
        case UVC_FRAME_FORMAT_MJPEG: return PixelCoding::Mjpeg;
        case UVC_FRAME_FORMAT_GRAY8: return PixelCoding::Grey8;
        case UVC_FRAME_FORMAT_GRAY16: return PixelCoding::Grey16;
        case UVC_FRAME_FORMAT_BY8:
        case UVC_FRAME_FORMAT_BA81:
        case UVC_FRAME_FORMAT_SGRBG8:
        case UVC_FRAME_FORMAT_SGBRG8:
        case UVC_FRAME_FORMAT_SRGGB8:
        case UVC_FRAME_FORMAT_SBGGR8: return PixelCoding::Bayer8;
        case UVC_FRAME_FORMAT_RGB: return PixelCoding::Rgb24;
        case UVC_FRAME_FORMAT_BGR: return PixelCoding::Bgr24;
        default: return std::nullopt;
    }
}

// The Bayer pattern a format names, when it names one.
BayerPattern patternOf(uvc_frame_format f) {
    switch (f) {
        case UVC_FRAME_FORMAT_SRGGB8: return BayerPattern::Rggb;
        case UVC_FRAME_FORMAT_SBGGR8: return BayerPattern::Bggr;
        case UVC_FRAME_FORMAT_SGRBG8: return BayerPattern::Grbg;
        case UVC_FRAME_FORMAT_SGBRG8: return BayerPattern::Gbrg;
        default: return BayerPattern::None;
    }
}

// Formats to ask for, best first: lossless ones for matching, the 2-byte ones for interleaved.
std::vector<uvc_frame_format> preferredFormats(const FrameFormat& f) {
    if (f.layout == FrameLayout::Interleaved16) return {UVC_FRAME_FORMAT_YUYV, UVC_FRAME_FORMAT_GRAY16, UVC_FRAME_FORMAT_UYVY};
    if (f.bayer != BayerPattern::None)
        return {UVC_FRAME_FORMAT_BY8,    UVC_FRAME_FORMAT_SRGGB8, UVC_FRAME_FORMAT_SBGGR8,
                UVC_FRAME_FORMAT_SGRBG8, UVC_FRAME_FORMAT_SGBRG8, UVC_FRAME_FORMAT_GRAY8};
    return {UVC_FRAME_FORMAT_YUYV, UVC_FRAME_FORMAT_MJPEG, UVC_FRAME_FORMAT_GRAY8, UVC_FRAME_FORMAT_UYVY,
            UVC_FRAME_FORMAT_RGB,  UVC_FRAME_FORMAT_BGR,   UVC_FRAME_FORMAT_ANY};
}

// The stream's control for the first preferred format the camera offers at the asked size (or its
// default size for that format), checked where libuvc 0.0.6 does not check (DeviceError naming
// `camera`, its VID:PID, when none suits).
void negotiateStream(uvc_device_handle_t* handle, uvc_stream_ctrl_t& control, const std::string& camera,
                     const UvcOptions& options) {
    std::vector<std::pair<int, int>> sizes;
    if (options.width > 0) {
        sizes.emplace_back(options.width, options.height);
    } else {
        for (const uvc_format_desc_t* f = uvc_get_format_descs(handle); f; f = f->next)
            for (const uvc_frame_desc_t* fr = f->frame_descs; fr; fr = fr->next) {
                const std::pair<int, int> size(fr->wWidth, fr->wHeight);
                // Each format's default size first, the others after.
                if (fr->bFrameIndex == f->bDefaultFrameIndex) sizes.insert(sizes.begin(), size);
                else sizes.push_back(size);
            }
    }
    // The frame size the probe's answer names: libuvc 0.0.6 commits what the camera answers
    // without comparing it with what was set, and a camera may answer a mode of its own.
    auto probedSize = [&]() -> std::pair<int, int> {
        for (const uvc_format_desc_t* f = uvc_get_format_descs(handle); f; f = f->next)
            for (const uvc_frame_desc_t* fr = f->frame_descs; fr; fr = fr->next)
                if (f->bFormatIndex == control.bFormatIndex && fr->bFrameIndex == control.bFrameIndex)
                    return {fr->wWidth, fr->wHeight};
        return {0, 0};
    };
    std::string answered_other;  // "1280x480 with 640x240", when the camera answered another size
    uvc_error_t negotiated = UVC_ERROR_INVALID_MODE;
    for (uvc_frame_format format : preferredFormats(options.format)) {
        for (const auto& [w, h] : sizes) {
            negotiated = uvc_get_stream_ctrl_format_size(handle, &control, format, w, h, options.fps);
            if (negotiated == UVC_SUCCESS && options.width > 0 && probedSize() != std::pair(w, h)) {
                const auto [pw, ph] = probedSize();
                answered_other = std::to_string(w) + "x" + std::to_string(h) + " with " +
                                 (pw ? std::to_string(pw) + "x" + std::to_string(ph) : std::string("a mode it does not list"));
                negotiated = UVC_ERROR_INVALID_MODE;
            }
            if (negotiated == UVC_SUCCESS) break;
        }
        if (negotiated == UVC_SUCCESS) break;
    }
    if (negotiated != UVC_SUCCESS && !answered_other.empty())
        throw DeviceError("the camera " + camera + " answered " + answered_other +
                          " when asked for a frame size (its probe names a mode of its own): ask for that size");
    if (negotiated != UVC_SUCCESS)
        throw DeviceError("the camera " + camera + " offers no " +
                          (options.width ? std::to_string(options.width) + "x" + std::to_string(options.height) + " "
                                         : std::string()) +
                          "format for the " + toString(options.format.layout) + " layout (libuvc: " +
                          uvcError(negotiated) + ")");
    // libuvc 0.0.6 ignores the probe's errors: a camera that STALLs every probe request leaves
    // the control with no payload size, and libuvc would stream in transfers of 0 bytes.
    if (control.dwMaxPayloadTransferSize == 0)
        throw DeviceError("the camera " + camera +
                          " does not answer the probe of its format (no payload size), so it cannot stream");
}

}  // namespace

struct UvcFrameSource::Device {
    uvc_context_t* context = nullptr;
    uvc_device_t* device = nullptr;
    uvc_device_handle_t* handle = nullptr;
    uvc_stream_handle_t* stream = nullptr;
    uvc_stream_ctrl_t control{};
    std::uint16_t vendor = 0, product = 0;

    ~Device() {
        // libuvc 0.0.6 waits in uvc_stream_stop (and in uvc_close, which stops the streams) until
        // each transfer has come back; on a gone device one whose resubmission failed never does,
        // and one it could not cancel it frees while libusb still holds it. So an unplugged
        // camera's libuvc objects are left to the end of the process: capture hung there instead.
        if (stream && unplugged()) return;
        if (stream) {
            uvc_stream_stop(stream);
            uvc_stream_close(stream);
        }
        if (handle) uvc_close(handle);
        if (device) uvc_unref_device(device);
        if (context) uvc_exit(context);
    }

    // The streaming interface's IN endpoint, when libusb shows it halted (a STALL that libuvc
    // retries for ever without clearing): 0 when not, or when it cannot tell.
    std::uint8_t haltedEndpoint() const {
        libusb_device_handle* usb = handle ? uvc_get_libusb_handle(handle) : nullptr;
        libusb_config_descriptor* config = nullptr;
        if (!usb || libusb_get_active_config_descriptor(libusb_get_device(usb), &config) != 0) return 0;
        std::uint8_t endpoint = 0;
        for (int i = 0; i < config->bNumInterfaces && !endpoint; ++i)
            for (int a = 0; a < config->interface[i].num_altsetting && !endpoint; ++a) {
                const libusb_interface_descriptor& alt = config->interface[i].altsetting[a];
                if (alt.bInterfaceNumber != control.bInterfaceNumber) continue;
                for (int e = 0; e < alt.bNumEndpoints; ++e)
                    if (alt.endpoint[e].bEndpointAddress & LIBUSB_ENDPOINT_IN) endpoint = alt.endpoint[e].bEndpointAddress;
            }
        libusb_free_config_descriptor(config);
        unsigned char status[2] = {};
        if (!endpoint ||
            libusb_control_transfer(usb, kEndpointStatusRequest, LIBUSB_REQUEST_GET_STATUS, 0, endpoint, status,
                                    sizeof status, 200) != 2)
            return 0;
        return (status[0] & 1) ? endpoint : 0;
    }

    bool unplugged() const {
        libusb_device_handle* usb = handle ? uvc_get_libusb_handle(handle) : nullptr;
        int configuration = 0;
        return usb && libusb_get_configuration(usb, &configuration) == LIBUSB_ERROR_NO_DEVICE;
    }
};

void UvcOptions::check() const {
    if (width < 0 || height < 0 || (width > 0) != (height > 0))
        throw OptionsError("camera frame size must be WIDTHxHEIGHT, both positive");
    if (fps < 0) throw OptionsError("frame rate must not be negative");
    if (timeout_ms < 100) throw OptionsError("camera timeout must be at least 100 ms");
}

UvcFrameSource::UvcFrameSource(const UvcOptions& options) : device_(std::make_unique<Device>()), options_(options) {
    options_.check();
    Device& d = *device_;
    const std::string wanted = options_.vendor || options_.product
                                   ? "USB camera " + formatUsbId(options_.vendor, options_.product)
                                   : std::string("USB video camera");
    uvc_error_t e = uvc_init(&d.context, nullptr);
    if (e != UVC_SUCCESS) {
        d.context = nullptr;
        throw DeviceError("USB is not available on this machine (libuvc: " + uvcError(e) + "), so no " + wanted +
                          " can be opened");
    }
    e = uvc_find_device(d.context, &d.device, options_.vendor, options_.product,
                        options_.serial.empty() ? nullptr : options_.serial.c_str());
    if (e != UVC_SUCCESS) {
        d.device = nullptr;
        // `landsite devices` may list it all the same: then say what it says of it.
        std::string listed;
        try {
            listed = whyListedCameraIsUnusable(listUsbDevices(), options_.vendor, options_.product);
        } catch (const DeviceError&) {
        }
        if (!listed.empty()) throw DeviceError(listed);
        throw DeviceError("no " + wanted + " found (libuvc: " + uvcError(e) +
                          "); `landsite devices` lists what is connected");
    }
    uvc_device_descriptor_t* descriptor = nullptr;
    if (uvc_get_device_descriptor(d.device, &descriptor) == UVC_SUCCESS) {
        d.vendor = descriptor->idVendor;
        d.product = descriptor->idProduct;
        description_ = std::string(descriptor->manufacturer ? descriptor->manufacturer : "") +
                       (descriptor->product ? std::string(" ") + descriptor->product : std::string());
        uvc_free_device_descriptor(descriptor);
    }
    e = uvc_open(d.device, &d.handle);
    if (e != UVC_SUCCESS) {
        d.handle = nullptr;
        if (e == UVC_ERROR_ACCESS)
            throw DeviceError("no permission to open " + formatUsbId(d.vendor, d.product) + ": " +
                              udevRuleAdvice(d.vendor, d.product));
        if (e == UVC_ERROR_BUSY)
            throw DeviceError("the camera " + formatUsbId(d.vendor, d.product) +
                              " is busy: another program (or the uvcvideo driver through /dev/video*) holds it");
        throw DeviceError("cannot open the camera " + formatUsbId(d.vendor, d.product) + " (libuvc: " + uvcError(e) + ")");
    }

    negotiateStream(d.handle, d.control, formatUsbId(d.vendor, d.product), options_);
    e = uvc_stream_open_ctrl(d.handle, &d.stream, &d.control);
    if (e == UVC_SUCCESS) e = uvc_stream_start(d.stream, nullptr, nullptr, 0);  // polled with get_frame
    if (e != UVC_SUCCESS) {
        if (d.stream) uvc_stream_close(d.stream);
        d.stream = nullptr;
        throw DeviceError("the camera " + formatUsbId(d.vendor, d.product) + " does not start streaming (libuvc: " +
                          uvcError(e) + ")");
    }
}

UvcFrameSource::~UvcFrameSource() = default;

std::optional<StereoFrame> UvcFrameSource::next() {
    Device& d = *device_;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(options_.timeout_ms);
    // Whether the camera is gone is asked of libusb each 100 ms without a frame, not each poll.
    auto next_unplug_check = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
    std::string torn;  // why the last frame that came could not be used
    const std::string id = formatUsbId(d.vendor, d.product);
    auto onlyTorn = [&] {
        return DeviceError("no whole frame from the camera " + id + " in " + std::to_string(options_.timeout_ms) +
                           " ms, only torn ones: " + torn);
    };
    for (;;) {
        uvc_frame_t* frame = nullptr;
        // Polled (-1: no wait), never a timed wait: libuvc 0.0.6, Debian 12's, returns from a wait
        // that times out with the stream's mutex still locked, and the next call deadlocks (fixed
        // upstream after 0.0.6). A camera slower than the wait hung capture for ever.
        const uvc_error_t e = uvc_stream_get_frame(d.stream, &frame, -1);
        if (e != UVC_SUCCESS)
            throw DeviceError("the camera " + formatUsbId(d.vendor, d.product) + " stopped streaming (libuvc: " +
                              uvcError(e) + ")");
        if (!frame) {
            const auto now = std::chrono::steady_clock::now();
            if (now >= next_unplug_check) {
                if (d.unplugged())
                    throw DeviceError("the camera " + formatUsbId(d.vendor, d.product) +
                                      " was unplugged while streaming");
                next_unplug_check = now + std::chrono::milliseconds(100);
            }
            if (now > deadline) {
                if (!torn.empty()) throw onlyTorn();
                const std::string none =
                    "no frame from the camera " + id + " in " + std::to_string(options_.timeout_ms) + " ms";
                if (const std::uint8_t endpoint = d.haltedEndpoint()) {
                    char hex[8];
                    std::snprintf(hex, sizeof hex, "0x%02x", endpoint);
                    throw DeviceError(none + ": its video endpoint " + hex +
                                      " is halted (it answers STALL); unplug the camera and plug it in again");
                }
                throw DeviceError(none + " (unplugged, or the USB link is saturated)");
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
            continue;
        }
        const auto coding = codingOf(frame->frame_format);
        if (!coding)
            throw DeviceError("the camera sends a pixel format landsite cannot read (" +
                              std::to_string(static_cast<int>(frame->frame_format)) + ")");
        // More bytes than the mode's frame: two frames' payloads run together, or a payload header
        // libuvc took for pixels (a bHeaderLength of 0 or 1); the pixels are shifted, so torn too.
        const std::size_t whole = static_cast<std::size_t>(frame->width) * frame->height * bytesPerPixel(*coding);
        if (whole > 0 && frame->data_bytes > whole) {
            torn = std::string(toString(*coding)) + " frame " + std::to_string(frame->width) + "x" +
                   std::to_string(frame->height) + " is long: " + std::to_string(frame->data_bytes) + " of " +
                   std::to_string(whole) + " bytes";
            if (std::chrono::steady_clock::now() > deadline) throw onlyTorn();
            continue;
        }
        FrameFormat format = options_.format;
        if (format.bayer == BayerPattern::None && *coding == PixelCoding::Bayer8) format.bayer = patternOf(frame->frame_format);
        try {
            StereoFrame out;
            std::tie(out.left, out.right) =
                decodeStereoFrame(static_cast<const std::uint8_t*>(frame->data), frame->data_bytes,
                                  static_cast<int>(frame->width), static_cast<int>(frame->height), *coding, format);
            out.timestamp = frame->capture_time.tv_sec > 0 ? frame->capture_time.tv_sec
                                                           : static_cast<std::int64_t>(std::time(nullptr));
            out.name = "frame " + std::to_string(++frames_);
            return out;
        } catch (const InputError& e) {
            // A torn or short frame: wait for the next one, within the same deadline.
            torn = e.what();
            if (std::chrono::steady_clock::now() > deadline) throw onlyTorn();
        }
    }
}

std::string UvcFrameSource::describe() const {
    const Device& d = *device_;
    return "usb " + formatUsbId(d.vendor, d.product) + (description_.empty() ? "" : " (" + description_ + ")") + ", " +
           toString(options_.format.layout) + " layout" +
           (options_.format.bayer != BayerPattern::None ? std::string(", Bayer ") + toString(options_.format.bayer) : "");
}

}  // namespace landsite

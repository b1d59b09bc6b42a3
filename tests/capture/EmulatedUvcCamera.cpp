#include "EmulatedUvcCamera.h"

#include <linux/usbdevice_fs.h>
#include <sys/ioctl.h>

#include <algorithm>
#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace landsite::test {
namespace {

constexpr std::uint8_t kStreamingEndpoint = 0x81;
constexpr int kControlInterface = 0, kStreamingInterface = 1;
constexpr int kProbeControl = 1, kCommitControl = 2;                 // VS control selectors
constexpr std::uint8_t kSetCur = 0x01, kGetCur = 0x81, kGetMin = 0x82, kGetMax = 0x83, kGetLen = 0x85,
                       kGetInfo = 0x86, kGetDef = 0x87;
constexpr int kProbeLength = 26;  // UVC 1.0's video probe and commit control
constexpr int kHeaderLength = 12;  // payload header with PTS and SCR, as cameras send it
// The bytes per pixel of YUYV, and its GUID in the format descriptor.
constexpr int kYuyvBytes = 2;
constexpr std::uint8_t kYuyvGuid[16] = {0x59, 0x55, 0x59, 0x32, 0x00, 0x00, 0x10, 0x00,
                                        0x80, 0x00, 0x00, 0xaa, 0x00, 0x38, 0x9b, 0x71};

void put16(std::vector<std::uint8_t>& out, unsigned v) {
    out.push_back(static_cast<std::uint8_t>(v & 0xff));
    out.push_back(static_cast<std::uint8_t>((v >> 8) & 0xff));
}
void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    put16(out, v & 0xffff);
    put16(out, v >> 16);
}
void set32(std::uint8_t* at, std::uint32_t v) {
    for (int k = 0; k < 4; ++k) at[k] = static_cast<std::uint8_t>(v >> (8 * k));
}
std::uint16_t get16(const std::uint8_t* at) { return static_cast<std::uint16_t>(at[0] | (at[1] << 8)); }
std::uint32_t get32(const std::uint8_t* at) {
    return static_cast<std::uint32_t>(at[0]) | (static_cast<std::uint32_t>(at[1]) << 8) |
           (static_cast<std::uint32_t>(at[2]) << 16) | (static_cast<std::uint32_t>(at[3]) << 24);
}

std::vector<std::uint8_t> stringDescriptor(const std::string& text) {
    std::vector<std::uint8_t> out{static_cast<std::uint8_t>(2 + 2 * text.size()), 3};
    for (char c : text) put16(out, static_cast<unsigned char>(c));
    return out;
}

std::string hex(const std::vector<std::uint8_t>& bytes) {
    std::string out;
    char two[3];
    for (std::uint8_t b : bytes) {
        std::snprintf(two, sizeof two, "%02x", b);
        out += two;
    }
    return out;
}

// The most a frame takes: YUYV's size, which bounds an MJPEG frame's too (as cameras declare it).
std::uint32_t frameBytes(const UvcCameraMode& m) {
    return static_cast<std::uint32_t>(m.width) * static_cast<std::uint32_t>(m.height) * kYuyvBytes;
}

// What a UMockdevIoctlData resolve hands back, released at the end of the scope.
struct Resolved {
    UMockdevIoctlData* data = nullptr;
    Resolved(UMockdevIoctlData* parent, std::size_t offset, std::size_t length)
        : data(umockdev_ioctl_data_resolve(parent, offset, length, nullptr)) {}
    ~Resolved() {
        if (data) g_object_unref(data);
    }
    Resolved(const Resolved&) = delete;
    Resolved& operator=(const Resolved&) = delete;
};

}  // namespace

EmulatedUvcCamera::EmulatedUvcCamera(UMockdevTestbed* testbed, UvcCameraSpec spec, FrameMaker frames)
    : testbed_(testbed), handler_(umockdev_ioctl_base_new()), spec_(std::move(spec)), frames_(std::move(frames)) {
    if (spec_.modes.empty()) throw std::invalid_argument("an emulated UVC camera needs at least one mode");
    for (const UvcCameraMode& m : spec_.modes)
        if (m.width <= 0 || m.height <= 0 || m.width % 2 != 0 || m.intervals.empty())
            throw std::invalid_argument("an emulated UVC mode needs an even width, a height and a frame interval");
    if (spec_.payload_bytes <= kHeaderLength) throw std::invalid_argument("payloads must be larger than their header");
    probe_ = {1, 1, spec_.modes[0].intervals[0]};

    char node[64];
    std::snprintf(node, sizeof node, "/dev/bus/usb/%03d/%03d", spec_.bus, spec_.address);
    node_ = node;
    g_signal_connect(handler_, "handle-ioctl", G_CALLBACK(onIoctl), this);
    g_signal_connect(handler_, "client-vanished", G_CALLBACK(onClientVanished), this);
    umockdev_testbed_attach_ioctl(testbed_, node_.c_str(), handler_, nullptr);

    // add_from_string, unlike add_device, makes the device node that libusb opens.
    char vid[8], pid[8];
    std::snprintf(vid, sizeof vid, "%04x", spec_.vendor);
    std::snprintf(pid, sizeof pid, "%04x", spec_.product);
    const std::string bus = std::to_string(spec_.bus), address = std::to_string(spec_.address);
    syspath_ = "/sys/devices/" + bus + "-" + address;
    const std::string record = "P: " + syspath_.substr(4) + "\n" + "N: " + node_.substr(5) + "\n" +
                               "E: SUBSYSTEM=usb\nE: DEVTYPE=usb_device\nE: DEVNAME=" + node_ + "\n" +
                               "E: BUSNUM=" + bus + "\nE: DEVNUM=" + address + "\n" + "A: busnum=" + bus +
                               "\\n\nA: devnum=" + address + "\\n\nA: idVendor=" + vid + "\\n\nA: idProduct=" + pid +
                               "\\n\nA: speed=480\\n\nA: bConfigurationValue=1\\n\nH: descriptors=" +
                               hex(descriptors()) + "\n";
    GError* error = nullptr;
    if (!umockdev_testbed_add_from_string(testbed_, record.c_str(), &error)) {
        const std::string why = error ? error->message : "unknown";
        g_clear_error(&error);
        throw std::runtime_error("umockdev refused the emulated camera: " + why);
    }
}

EmulatedUvcCamera::~EmulatedUvcCamera() {
    umockdev_testbed_detach_ioctl(testbed_, node_.c_str(), nullptr);
    g_signal_handlers_disconnect_by_data(handler_, this);
    std::lock_guard lock(mutex_);
    for (auto* queue : {&done_, &streaming_, &waiting_})
        for (Urb& u : *queue) g_object_unref(u.data);
    g_object_unref(handler_);
}

void EmulatedUvcCamera::setPaced(bool paced) {
    std::lock_guard lock(mutex_);
    paced_ = paced;
}

void EmulatedUvcCamera::unplug() {
    std::lock_guard lock(mutex_);
    if (unplugged_) return;
    unplugged_ = true;
    for (auto* queue : {&streaming_, &waiting_}) {
        for (Urb& u : *queue) {
            u.status = -ENODEV;
            reinterpret_cast<usbdevfs_urb*>(u.data->data)->actual_length = 0;
            done_.push_back(u);
        }
        queue->clear();
    }
    umockdev_testbed_remove_device(testbed_, syspath_.c_str());
}

void EmulatedUvcCamera::stallStreaming(int transfers) {
    std::lock_guard lock(mutex_);
    stall_remaining_ = transfers;
}

int EmulatedUvcCamera::stalledTransfers() const {
    std::lock_guard lock(mutex_);
    return stalled_;
}

int EmulatedUvcCamera::haltsCleared() const {
    std::lock_guard lock(mutex_);
    return halts_cleared_;
}

void EmulatedUvcCamera::setPayloadEditor(PayloadEditor editor) {
    std::lock_guard lock(mutex_);
    editor_ = std::move(editor);
}

int EmulatedUvcCamera::framesSent() const {
    std::lock_guard lock(mutex_);
    return frames_sent_;
}

UvcNegotiation EmulatedUvcCamera::probe() const {
    std::lock_guard lock(mutex_);
    return probe_;
}

UvcNegotiation EmulatedUvcCamera::commit() const {
    std::lock_guard lock(mutex_);
    return commit_;
}

std::vector<std::string> EmulatedUvcCamera::refusedRequests() const {
    std::lock_guard lock(mutex_);
    return refused_;
}

std::vector<std::uint8_t> EmulatedUvcCamera::descriptors() const {
    std::vector<std::uint8_t> out{18, 1};
    put16(out, 0x0200);                   // USB 2.0
    out.insert(out.end(), {0xef, 0x02, 0x01, 64});  // miscellaneous class with interface associations
    put16(out, spec_.vendor);
    put16(out, spec_.product);
    put16(out, 0x0100);
    out.insert(out.end(), {1, 2, 3, 1});  // manufacturer, product, serial strings; one configuration
    const std::vector<std::uint8_t> config = configuration();
    out.insert(out.end(), config.begin(), config.end());
    return out;
}

std::vector<std::uint8_t> EmulatedUvcCamera::configuration() const {
    // VideoControl: header, a camera input terminal, a streaming output terminal.
    std::vector<std::uint8_t> vc{13, 0x24, 0x01};
    put16(vc, 0x0100);  // UVC 1.0
    put16(vc, 13 + 18 + 9);
    put32(vc, 48000000);  // dwClockFrequency
    vc.insert(vc.end(), {1, kStreamingInterface});
    vc.insert(vc.end(), {18, 0x24, 0x02, 1});
    put16(vc, 0x0201);  // ITT_CAMERA
    vc.insert(vc.end(), {0, 0, 0, 0, 0, 0, 0, 0, 3, 0, 0, 0});
    vc.insert(vc.end(), {9, 0x24, 0x03, 2});
    put16(vc, 0x0101);  // TT_STREAMING
    vc.insert(vc.end(), {0, 1, 0});

    // VideoStreaming: the frame descriptors of the one format.
    const bool mjpeg = spec_.format == UvcPayloadFormat::Mjpeg;
    std::vector<std::uint8_t> frames;
    for (std::size_t k = 0; k < spec_.modes.size(); ++k) {
        const UvcCameraMode& m = spec_.modes[k];
        const std::uint32_t bytes = frameBytes(m);
        const std::uint32_t slowest = *std::max_element(m.intervals.begin(), m.intervals.end());
        const std::uint32_t fastest = *std::min_element(m.intervals.begin(), m.intervals.end());
        frames.insert(frames.end(), {static_cast<std::uint8_t>(26 + 4 * m.intervals.size()), 0x24,
                                     static_cast<std::uint8_t>(mjpeg ? 0x07 : 0x05),
                                     static_cast<std::uint8_t>(k + 1), 0});
        put16(frames, static_cast<unsigned>(m.width));
        put16(frames, static_cast<unsigned>(m.height));
        put32(frames, static_cast<std::uint32_t>(8ull * bytes * 10000000ull / slowest));
        put32(frames, static_cast<std::uint32_t>(8ull * bytes * 10000000ull / fastest));
        put32(frames, bytes);
        put32(frames, m.intervals[0]);
        frames.push_back(static_cast<std::uint8_t>(m.intervals.size()));
        for (std::uint32_t i : m.intervals) put32(frames, i);
    }
    const auto count = static_cast<std::uint8_t>(spec_.modes.size());
    std::vector<std::uint8_t> format;
    if (mjpeg) {
        format = {11, 0x24, 0x06, 1, count, 0x01, 1, 0, 0, 0, 0};  // fixed-size samples, frame 1 the default
    } else {
        format = {27, 0x24, 0x04, 1, count};
        format.insert(format.end(), std::begin(kYuyvGuid), std::end(kYuyvGuid));
        format.insert(format.end(), {16, 1, 0, 0, 0, 0});
    }
    std::vector<std::uint8_t> vs{14, 0x24, 0x01, 1};
    put16(vs, static_cast<unsigned>(14 + format.size() + frames.size()));
    vs.insert(vs.end(), {kStreamingEndpoint, 0, 2, 0, 0, 0, 1, 0});
    vs.insert(vs.end(), format.begin(), format.end());
    vs.insert(vs.end(), frames.begin(), frames.end());

    std::vector<std::uint8_t> body;
    body.insert(body.end(), {8, 0x0b, kControlInterface, 2, 0x0e, 0x03, 0, 0});  // interface association
    body.insert(body.end(), {9, 4, kControlInterface, 0, 0, 0x0e, 0x01, 0, 0});
    body.insert(body.end(), vc.begin(), vc.end());
    body.insert(body.end(), {9, 4, kStreamingInterface, 0, 1, 0x0e, 0x02, 0, 0});
    body.insert(body.end(), vs.begin(), vs.end());
    body.insert(body.end(), {7, 5, kStreamingEndpoint, 0x02});  // bulk
    put16(body, 512);
    body.push_back(0);

    std::vector<std::uint8_t> out{9, 2};
    put16(out, static_cast<unsigned>(9 + body.size()));
    out.insert(out.end(), {2, 1, 0, 0x80, 250});
    out.insert(out.end(), body.begin(), body.end());
    return out;
}

std::vector<std::uint8_t> EmulatedUvcCamera::probeBlock(int frame, std::uint32_t interval, int format) const {
    std::vector<std::uint8_t> out(kProbeLength, 0);
    out[0] = 1;  // bmHint: the frame interval is fixed
    out[2] = static_cast<std::uint8_t>(format);
    out[3] = static_cast<std::uint8_t>(frame);
    set32(&out[4], interval);
    set32(&out[18], frameBytes(spec_.modes[static_cast<std::size_t>(frame - 1)]));
    set32(&out[22], spec_.payload_bytes);
    return out;
}

bool EmulatedUvcCamera::streamingControl(std::uint8_t request, int selector, std::uint8_t* data, int& length) {
    if (selector != kProbeControl && selector != kCommitControl) return false;
    const auto& stalled = spec_.stalled_controls;
    if (std::find(stalled.begin(), stalled.end(), std::pair<int, std::uint8_t>(selector, request)) != stalled.end())
        return false;
    const UvcCameraMode& first = spec_.modes.front();
    auto answer = [&](const std::vector<std::uint8_t>& block) {
        length = std::min<int>(length, static_cast<int>(block.size()));
        std::memcpy(data, block.data(), static_cast<std::size_t>(length));
        return true;
    };
    switch (request) {
        case kGetInfo: return answer({0x03});  // GET and SET supported
        case kGetLen: return answer({kProbeLength, 0});
        case kGetDef: return answer(probeBlock(1, first.intervals[0]));
        case kGetMin:
        case kGetMax: {
            const UvcCameraMode& m = spec_.modes[static_cast<std::size_t>(probe_.frame - 1)];
            const auto [lo, hi] = std::minmax_element(m.intervals.begin(), m.intervals.end());
            return answer(probeBlock(probe_.frame, request == kGetMin ? *lo : *hi));
        }
        case kGetCur: {
            if (selector == kProbeControl && (spec_.probe_answer_frame > 0 || spec_.probe_answer_format > 0)) {
                const int frame = spec_.probe_answer_frame > 0 ? spec_.probe_answer_frame : probe_.frame;
                return answer(probeBlock(frame, spec_.modes[static_cast<std::size_t>(frame - 1)].intervals[0],
                                         spec_.probe_answer_format > 0 ? spec_.probe_answer_format : 1));
            }
            const UvcNegotiation& n = selector == kProbeControl || commit_.frame == 0 ? probe_ : commit_;
            return answer(probeBlock(n.frame, n.interval));
        }
        case kSetCur: {
            if (length < 8) return false;
            UvcNegotiation asked{data[2], data[3], get32(data + 4)};
            const bool valid_frame = asked.format == 1 && asked.frame >= 1 &&
                                     asked.frame <= static_cast<int>(spec_.modes.size());
            if (selector == kProbeControl) {
                // As a camera does: what it cannot do is replaced by what it can, for GET_CUR to show.
                if (!valid_frame) asked = {1, 1, first.intervals[0]};
                const auto& offered = spec_.modes[static_cast<std::size_t>(asked.frame - 1)].intervals;
                if (std::find(offered.begin(), offered.end(), asked.interval) == offered.end())
                    asked.interval = offered[0];
                probe_ = asked;
                return true;
            }
            if (!valid_frame) return false;
            const auto& offered = spec_.modes[static_cast<std::size_t>(asked.frame - 1)].intervals;
            if (std::find(offered.begin(), offered.end(), asked.interval) == offered.end()) return false;
            commit_ = asked;
            // A new stream: its first frame starts afresh, and it is paced from its first transfer.
            stream_started_ = false;
            stream_frames_ = 0;
            frame_.clear();
            frame_offset_ = 0;
            stopped_ = false;
            return true;
        }
        default: return false;
    }
}

bool EmulatedUvcCamera::control(const std::uint8_t* setup, std::uint8_t* data, int& length) {
    const std::uint8_t type = setup[0], request = setup[1];
    const std::uint16_t value = get16(setup + 2), index = get16(setup + 4);
    auto answer = [&](const std::vector<std::uint8_t>& bytes) {
        length = std::min<int>(length, static_cast<int>(bytes.size()));
        std::memcpy(data, bytes.data(), static_cast<std::size_t>(length));
        return true;
    };
    if (type == 0x80 && request == 0x06) {  // GET_DESCRIPTOR
        const int kind = value >> 8, which = value & 0xff;
        const std::vector<std::uint8_t> all = descriptors();
        if (kind == 1) return answer({all.begin(), all.begin() + 18});
        if (kind == 2 && which == 0) return answer({all.begin() + 18, all.end()});
        if (kind == 3) {
            switch (which) {
                case 0: return answer({4, 3, 0x09, 0x04});  // US English only
                case 1: return answer(stringDescriptor(spec_.manufacturer));
                case 2: return answer(stringDescriptor(spec_.product_name));
                case 3: return answer(stringDescriptor(spec_.serial));
                default: return false;
            }
        }
        return false;
    }
    if (type == 0x80 && request == 0x08) return answer({1});  // GET_CONFIGURATION
    if (type == 0x82 && request == 0x00 && (index & 0xff) == kStreamingEndpoint)  // GET_STATUS: halted?
        return answer({static_cast<std::uint8_t>(stall_remaining_ == kUntilCleared ? 1 : 0), 0});
    if (type == 0x00 && request == 0x09) {                    // SET_CONFIGURATION
        length = 0;
        return value == 1;
    }
    if ((type == 0x21 || type == 0xa1) && (index & 0xff) == kStreamingInterface)
        return streamingControl(request, value >> 8, data, length);
    return false;
}

gboolean EmulatedUvcCamera::onIoctl(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer self) {
    return static_cast<EmulatedUvcCamera*>(self)->handle(client);
}

void EmulatedUvcCamera::onClientVanished(UMockdevIoctlBase*, UMockdevIoctlClient* client, gpointer self) {
    auto* camera = static_cast<EmulatedUvcCamera*>(self);
    std::lock_guard lock(camera->mutex_);
    for (auto* queue : {&camera->done_, &camera->streaming_, &camera->waiting_})
        queue->erase(std::remove_if(queue->begin(), queue->end(),
                                    [&](Urb& u) {
                                        if (u.client != client) return false;
                                        g_object_unref(u.data);
                                        return true;
                                    }),
                     queue->end());
}

bool EmulatedUvcCamera::handle(UMockdevIoctlClient* client) {
    UMockdevIoctlData* arg = umockdev_ioctl_client_get_arg(client);
    const gulong request = umockdev_ioctl_client_get_request(client);
    // Transfers decide under the lock (an unplug may come between two ioctls, or within one);
    // the rest has no state that an unplug changes.
    const bool transfer = request == USBDEVFS_SUBMITURB || request == USBDEVFS_REAPURB ||
                          request == USBDEVFS_REAPURBNDELAY || request == USBDEVFS_DISCARDURB;
    if (!transfer && [&] {
            std::lock_guard lock(mutex_);
            return unplugged_;
        }()) {
        umockdev_ioctl_client_complete(client, -1, ENODEV);
        return true;
    }
    switch (request) {
        case USBDEVFS_GET_CAPABILITIES: {
            Resolved caps(arg, 0, sizeof(std::uint32_t));
            if (!caps.data) return false;
            // Scatter-gather, as a current kernel on xHCI: libusb sends a bulk transfer as one URB.
            // (Bulk continuation without it makes libusb cut transfers into 16 KiB URBs, each of
            // which the camera would give a payload header of its own, inside one UVC payload.)
            const std::uint32_t value = USBDEVFS_CAP_BULK_SCATTER_GATHER | USBDEVFS_CAP_NO_PACKET_SIZE_LIM |
                                        USBDEVFS_CAP_REAP_AFTER_DISCONNECT | USBDEVFS_CAP_ZERO_PACKET;
            std::memcpy(caps.data->data, &value, sizeof value);
            umockdev_ioctl_client_complete(client, 0, 0);
            return true;
        }
        case USBDEVFS_GETDRIVER:
        case USBDEVFS_IOCTL:
            // No kernel driver holds the interfaces (as with uvcvideo not loaded).
            umockdev_ioctl_client_complete(client, -1, ENODATA);
            return true;
        case USBDEVFS_CLEAR_HALT: {
            Resolved endpoint(arg, 0, sizeof(unsigned int));
            if (endpoint.data && *reinterpret_cast<unsigned int*>(endpoint.data->data) == kStreamingEndpoint) {
                std::lock_guard lock(mutex_);
                if (stall_remaining_ == kUntilCleared) stall_remaining_ = 0;
                ++halts_cleared_;
            }
            umockdev_ioctl_client_complete(client, 0, 0);
            return true;
        }
        case USBDEVFS_CLAIMINTERFACE:
        case USBDEVFS_RELEASEINTERFACE:
        case USBDEVFS_SETINTERFACE:
        case USBDEVFS_RESETEP:
        case USBDEVFS_RESET: umockdev_ioctl_client_complete(client, 0, 0); return true;
        case USBDEVFS_SUBMITURB: submit(client, arg); return true;
        case USBDEVFS_REAPURB:
        case USBDEVFS_REAPURBNDELAY: reap(client, arg); return true;
        case USBDEVFS_DISCARDURB: discard(client, arg); return true;
        default: return false;
    }
}

void EmulatedUvcCamera::submit(UMockdevIoctlClient* client, UMockdevIoctlData* arg) {
    UMockdevIoctlData* urb_data = umockdev_ioctl_data_resolve(arg, 0, sizeof(usbdevfs_urb), nullptr);
    if (!urb_data) {
        umockdev_ioctl_client_complete(client, -1, EFAULT);
        return;
    }
    auto* urb = reinterpret_cast<usbdevfs_urb*>(urb_data->data);
    std::lock_guard lock(mutex_);
    if (unplugged_) {
        g_object_unref(urb_data);
        umockdev_ioctl_client_complete(client, -1, ENODEV);
        return;
    }
    if (urb->type == USBDEVFS_URB_TYPE_CONTROL) {
        Resolved buffer(urb_data, offsetof(usbdevfs_urb, buffer), static_cast<std::size_t>(urb->buffer_length));
        if (!buffer.data || urb->buffer_length < 8) {
            g_object_unref(urb_data);
            umockdev_ioctl_client_complete(client, -1, EINVAL);
            return;
        }
        std::uint8_t* setup = buffer.data->data;
        int length = std::min<int>(get16(setup + 6), urb->buffer_length - 8);
        const bool ok = control(setup, setup + 8, length);
        if (!ok) {
            char what[32];
            std::snprintf(what, sizeof what, "%02x %02x %04x %04x", setup[0], setup[1], get16(setup + 2),
                          get16(setup + 4));
            refused_.push_back(what);
        }
        urb->actual_length = ok ? length : 0;
        done_.push_back({client, urb_data, ok ? 0 : -EPIPE});
    } else if (urb->type == USBDEVFS_URB_TYPE_BULK && urb->endpoint == kStreamingEndpoint) {
        streaming_.push_back({client, urb_data, 0});
    } else if (urb->endpoint & 0x80) {
        waiting_.push_back({client, urb_data, 0});
    } else {
        urb->actual_length = urb->buffer_length;  // OUT: taken whole
        done_.push_back({client, urb_data, 0});
    }
    umockdev_ioctl_client_complete(client, 0, 0);
}

bool EmulatedUvcCamera::nextPayload(Urb& urb) {
    if (stopped_ || commit_.frame == 0) return false;
    const UvcCameraMode& mode = spec_.modes[static_cast<std::size_t>(commit_.frame - 1)];
    const auto now = std::chrono::steady_clock::now();
    if (frame_offset_ == 0 && frame_.empty()) {
        const auto due = stream_start_ + std::chrono::nanoseconds(100ll * commit_.interval * stream_frames_);
        if (paced_ && stream_started_ && now < due) return false;
        frame_ = frames_(next_frame_, mode);
        if (frame_.empty()) {
            stopped_ = true;
            return false;
        }
        if (!stream_started_) stream_start_ = now;
        stream_started_ = true;
        ++stream_frames_;
        payload_in_frame_ = 0;
    }
    auto* header = reinterpret_cast<usbdevfs_urb*>(urb.data->data);
    const auto length = static_cast<std::size_t>(header->buffer_length);
    const std::size_t capacity = std::min<std::size_t>(length, spec_.payload_bytes);
    Resolved buffer(urb.data, offsetof(usbdevfs_urb, buffer), length);
    if (!buffer.data || capacity <= kHeaderLength) return false;
    const std::size_t chunk = std::min(capacity - kHeaderLength, frame_.size() - frame_offset_);
    const bool last = frame_offset_ + chunk == frame_.size();
    std::uint8_t* out = buffer.data->data;
    out[0] = kHeaderLength;
    out[1] = static_cast<std::uint8_t>(0x80 | 0x08 | 0x04 | fid_ | (last ? 0x02 : 0));  // EOH, SCR, PTS
    const auto clock = static_cast<std::uint32_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                                      now.time_since_epoch()).count() * 48);
    set32(out + 2, clock);  // PTS, in dwClockFrequency's 48 MHz
    set32(out + 6, clock);  // SCR: the source clock, then a 1 kHz SOF count
    out[10] = out[11] = 0;
    std::memcpy(out + kHeaderLength, frame_.data() + frame_offset_, chunk);
    header->actual_length = static_cast<int>(kHeaderLength + chunk);
    if (editor_) {
        int edited = header->actual_length;
        editor_(next_frame_, payload_in_frame_, out, edited);
        header->actual_length = std::clamp(edited, 0, header->actual_length);
    }
    ++payload_in_frame_;
    frame_offset_ += chunk;
    if (last) {
        fid_ ^= 1;
        ++frames_sent_;
        ++next_frame_;
        frame_.clear();
        frame_offset_ = 0;
    }
    return true;
}

void EmulatedUvcCamera::reap(UMockdevIoctlClient* client, UMockdevIoctlData* arg) {
    std::unique_lock lock(mutex_);
    auto mine = [&](const Urb& u) { return u.client == client; };
    auto it = std::find_if(done_.begin(), done_.end(), mine);
    if (it == done_.end()) {
        auto s = std::find_if(streaming_.begin(), streaming_.end(), mine);
        if (s != streaming_.end() && stall_remaining_ != 0 && commit_.frame != 0) {
            // A halted endpoint answers each transfer with a STALL handshake and no data.
            s->status = -EPIPE;
            reinterpret_cast<usbdevfs_urb*>(s->data->data)->actual_length = 0;
            if (stall_remaining_ > 0) --stall_remaining_;
            ++stalled_;
            done_.push_back(*s);
            streaming_.erase(s);
            it = std::prev(done_.end());
        } else if (s != streaming_.end() && nextPayload(*s)) {
            done_.push_back(*s);
            streaming_.erase(s);
            it = std::prev(done_.end());
        }
    }
    if (it == done_.end() && unplugged_) {
        lock.unlock();
        umockdev_ioctl_client_complete(client, -1, ENODEV);  // all given back: the device is gone
        return;
    }
    if (it == done_.end()) {
        lock.unlock();
        // The usbfs node is a plain file here, always ready to poll: without a pause libusb would
        // ask again at once, for ever, and take a core.
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
        umockdev_ioctl_client_complete(client, -1, EAGAIN);
        return;
    }
    Urb urb = *it;
    done_.erase(it);
    reinterpret_cast<usbdevfs_urb*>(urb.data->data)->status = urb.status;
    Resolved pointer(arg, 0, sizeof(void*));
    if (pointer.data) umockdev_ioctl_data_set_ptr(pointer.data, 0, urb.data);
    lock.unlock();
    umockdev_ioctl_client_complete(client, 0, 0);
    g_object_unref(urb.data);
}

void EmulatedUvcCamera::discard(UMockdevIoctlClient* client, UMockdevIoctlData* arg) {
    const gulong address = *reinterpret_cast<gulong*>(arg->data);
    std::lock_guard lock(mutex_);
    if (unplugged_) {
        umockdev_ioctl_client_complete(client, -1, ENODEV);
        return;
    }
    for (auto* queue : {&streaming_, &waiting_}) {
        auto it = std::find_if(queue->begin(), queue->end(),
                               [&](const Urb& u) { return u.client == client && u.data->client_addr == address; });
        if (it == queue->end()) continue;
        Urb urb = *it;
        queue->erase(it);
        urb.status = -ENOENT;
        reinterpret_cast<usbdevfs_urb*>(urb.data->data)->actual_length = 0;
        done_.push_back(urb);
        umockdev_ioctl_client_complete(client, 0, 0);
        return;
    }
    umockdev_ioctl_client_complete(client, -1, EINVAL);
}

std::vector<std::uint8_t> texturedStereoYuyv(int k, const UvcCameraMode& mode, int disparity) {
    const int w = mode.width / 2, h = mode.height;
    cv::Mat texture(h, w + disparity, CV_8U);
    cv::RNG rng(0x5eed + static_cast<std::uint64_t>(k));
    rng.fill(texture, cv::RNG::UNIFORM, 16, 236);
    cv::GaussianBlur(texture, texture, cv::Size(3, 3), 0.8);
    std::vector<std::uint8_t> yuyv(static_cast<std::size_t>(mode.width) * h * 2);
    for (int r = 0; r < h; ++r)
        for (int c = 0; c < mode.width; ++c) {
            const int x = c < w ? c : c - w + disparity;
            const std::size_t at = (static_cast<std::size_t>(r) * mode.width + c) * 2;
            yuyv[at] = texture.at<std::uint8_t>(r, x);
            yuyv[at + 1] = 128;
        }
    return yuyv;
}

}  // namespace landsite::test

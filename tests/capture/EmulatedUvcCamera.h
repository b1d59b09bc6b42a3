#pragma once
// A UVC stereo camera emulated at the kernel's interface: its device node answers the usbfs
// ioctls libusb sends (through umockdev's ioctl socket), so that libuvc, libusb and landsite run
// unchanged against it, in the test process or in a `landsite` it starts. It has real descriptors
// (device, configuration, interface association, VideoControl and VideoStreaming with one YUYV
// or MJPEG format and a frame descriptor per mode), answers probe and commit with GET_MIN, MAX, DEF, CUR
// and SET_CUR, and streams the test's frames on a bulk endpoint as UVC payloads (a 12-byte header,
// FID toggling per frame, EOF on each frame's last payload), one frame each frame interval that
// was committed. What a frame's bytes hold (two views side by side, or a Bumblebee's two views
// interleaved byte by byte) is the test's.
//
// umockdev answers the ioctls on its testbed's own thread: the camera's state is guarded by a
// mutex, and the test talks to it from any thread.
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <umockdev.h>

namespace landsite::test {

// Frame intervals as UVC counts them, 100 ns units.
inline constexpr std::uint32_t k30Fps = 333333, k10Fps = 1000000;

struct UvcCameraMode {
    int width = 0, height = 0;        // of the whole frame as sent (both views)
    std::vector<std::uint32_t> intervals;  // frame intervals offered, 100 ns units, first the default
};

enum class UvcPayloadFormat { Yuyv, Mjpeg };

struct UvcCameraSpec {
    std::uint16_t vendor = 0x1d6b, product = 0x0102;  // the Linux Foundation's id, as USB gadgets have
    int bus = 1, address = 5;
    std::string manufacturer = "landsite", product_name = "Emulated stereo camera", serial = "0001";
    UvcPayloadFormat format = UvcPayloadFormat::Yuyv;
    std::vector<UvcCameraMode> modes;   // frame descriptors 1, 2, ... in this order; the first is the default
    std::uint32_t payload_bytes = 65536;  // dwMaxPayloadTransferSize: one bulk transfer, header included
    // Faults in the negotiation, as cameras with odd firmware have them: requests to the probe (1)
    // or commit (2) control that STALL, as {selector, bRequest} (0x01 SET_CUR, 0x81 GET_CUR, ...),
    // and a frame descriptor the probe's GET_CUR names whatever was set (0: the one set), as a
    // camera that picks a mode of its own.
    std::vector<std::pair<int, std::uint8_t>> stalled_controls;
    int probe_answer_frame = 0;
    int probe_answer_format = 0;  // the bFormatIndex it names, likewise (0: 1, its only format)
};

// What the host last set with SET_CUR, in the fields landsite's negotiation decides.
struct UvcNegotiation {
    int format = 0, frame = 0;      // bFormatIndex, bFrameIndex (1-based), 0: never set
    std::uint32_t interval = 0;     // dwFrameInterval
};

class EmulatedUvcCamera {
public:
    // Frame k's bytes at the committed mode: YUYV (width * 2 bytes a row) or one JPEG, as the
    // spec's format says; an empty answer: the camera stops sending (it stays connected, its
    // transfers pending), as a stalled camera does.
    using FrameMaker = std::function<std::vector<std::uint8_t>(int k, const UvcCameraMode& mode)>;

    // Adds the camera to the testbed (its sysfs entry and its device node) with its ioctl handler
    // attached first, so that no client can open the node unanswered.
    EmulatedUvcCamera(UMockdevTestbed* testbed, UvcCameraSpec spec, FrameMaker frames);
    ~EmulatedUvcCamera();
    EmulatedUvcCamera(const EmulatedUvcCamera&) = delete;
    EmulatedUvcCamera& operator=(const EmulatedUvcCamera&) = delete;

    // Off: every frame as soon as the host has a transfer for it (to measure the path's own cost).
    void setPaced(bool paced);
    // The next `transfers` streaming transfers come back STALLed (-EPIPE, no bytes); kUntilCleared:
    // every one until the host clears the endpoint's halt (USBDEVFS_CLEAR_HALT), as a halted
    // endpoint stays. GET_STATUS on the endpoint says whether it is halted.
    static constexpr int kUntilCleared = -1;
    void stallStreaming(int transfers);
    int stalledTransfers() const;  // streaming transfers given back STALLed
    int haltsCleared() const;
    // Changes each payload once it is made, for corrupt headers and short payloads: frame k's
    // payload p (both from 0), its bytes (the header first) and its length, which it may lower.
    using PayloadEditor = std::function<void(int k, int payload, std::uint8_t* bytes, int& length)>;
    void setPayloadEditor(PayloadEditor editor);

    // The cable pulled: the sysfs entry goes, the transfers in flight come back failed with ENODEV,
    // and every ioctl after them fails with ENODEV, as usbfs does.
    void unplug();

    int framesSent() const;       // whole frames, EOF sent
    UvcNegotiation probe() const;
    UvcNegotiation commit() const;
    // Control requests the camera refused (STALL), as "bmRequestType bRequest wValue wIndex" in hex.
    std::vector<std::string> refusedRequests() const;

    // The bytes libusb reads as the descriptors (device, then configuration), for the sysfs entry.
    std::vector<std::uint8_t> descriptors() const;

private:
    struct Urb;
    static gboolean onIoctl(UMockdevIoctlBase* handler, UMockdevIoctlClient* client, gpointer self);
    static void onClientVanished(UMockdevIoctlBase* handler, UMockdevIoctlClient* client, gpointer self);
    bool handle(UMockdevIoctlClient* client);
    void submit(UMockdevIoctlClient* client, UMockdevIoctlData* arg);
    void reap(UMockdevIoctlClient* client, UMockdevIoctlData* arg);
    void discard(UMockdevIoctlClient* client, UMockdevIoctlData* arg);
    // The setup packet's answer (IN) or effect (OUT); false: STALL.
    bool control(const std::uint8_t* setup, std::uint8_t* data, int& length);
    bool streamingControl(std::uint8_t request, int selector, std::uint8_t* data, int& length);
    std::vector<std::uint8_t> probeBlock(int frame, std::uint32_t interval, int format = 1) const;
    std::vector<std::uint8_t> configuration() const;
    // Fills the oldest pending streaming transfer with the next payload when one is due.
    bool nextPayload(Urb& urb);

    UMockdevTestbed* testbed_;
    UMockdevIoctlBase* handler_;
    UvcCameraSpec spec_;
    FrameMaker frames_;
    std::string node_, syspath_;

    mutable std::mutex mutex_;
    struct Urb {
        UMockdevIoctlClient* client;
        UMockdevIoctlData* data;  // the urb, one reference held
        int status = 0;
    };
    std::deque<Urb> done_;       // completed or discarded, to be reaped in this order
    std::deque<Urb> streaming_;  // bulk IN transfers waiting for a payload
    std::deque<Urb> waiting_;    // other IN transfers (none the camera answers), until discarded
    UvcNegotiation probe_, commit_;
    std::vector<std::string> refused_;
    bool paced_ = true;
    bool unplugged_ = false;
    int stall_remaining_ = 0;        // kUntilCleared, or how many more transfers STALL
    int stalled_ = 0, halts_cleared_ = 0;
    PayloadEditor editor_;
    int payload_in_frame_ = 0;
    // The stream: started at commit, frame by frame.
    std::chrono::steady_clock::time_point stream_start_;
    bool stream_started_ = false;
    int stream_frames_ = 0;          // frames begun since the commit (for pacing)
    int next_frame_ = 0;             // the k of the next frame, across commits
    std::vector<std::uint8_t> frame_;  // the frame being sent
    std::size_t frame_offset_ = 0;
    bool stopped_ = false;           // the maker gave no frame
    std::uint8_t fid_ = 0;
    int frames_sent_ = 0;
};

// Frame k of a side-by-side YUYV camera (neutral chroma): a grey texture that both views see, the
// right one `disparity` pixels further along (a point at left column x is at right column
// x - disparity), so that the stereo pipeline finds one surface at f B / disparity.
std::vector<std::uint8_t> texturedStereoYuyv(int k, const UvcCameraMode& mode, int disparity);

}  // namespace landsite::test

#pragma once
// A folder played back in order: stereo pairs on disk (im0/im1, left*/right*, I1_/I2_, cam0/cam1,
// *_left/*_right, directly or one folder down as Middlebury keeps them) and saved data sets.
#include <filesystem>
#include <string>
#include <vector>

#include "landsite/capture/FrameSource.h"

namespace landsite {

struct ReplayItem {
    std::string key;                       // what the items are ordered by
    std::filesystem::path left, right;     // a stereo pair ...
    std::filesystem::path dataset;         // ... or a data set (a .ppm with points)
    std::filesystem::path calibration;     // a calibration file beside the pair, if there is one
};

// "frame2" before "frame10": digit runs compare as numbers, the rest as text.
bool naturalLess(const std::string& a, const std::string& b);

// What a folder holds, in play order. Throws InputError for a missing folder or one with nothing
// to play. Images marked as one view whose other view is missing are not played; `unpaired` (when
// given) gets them, sorted.
std::vector<ReplayItem> listReplayItems(const std::filesystem::path& folder,
                                        std::vector<std::filesystem::path>* unpaired = nullptr);

class ReplayFrameSource : public FrameSource {
public:
    explicit ReplayFrameSource(const std::filesystem::path& folder, bool loop = false);

    // The next item; a pair's images are read now (InputError names an unreadable file). When a
    // looping replay has failed on every item in a row (a folder emptied under it) it is a
    // DeviceError: the source has nothing left to give.
    std::optional<StereoFrame> next() override;
    std::string describe() const override;
    // The folder's calibration file, when the whole folder shares one.
    std::optional<StereoCalibration> calibration() const override;
    // "2 images without their other view are left out: left07.png, right09.png"
    std::vector<std::string> warnings() const override;

    const std::vector<ReplayItem>& items() const { return items_; }

private:
    std::filesystem::path folder_;
    std::vector<std::filesystem::path> unpaired_;
    std::vector<ReplayItem> items_;
    std::size_t position_ = 0;
    std::size_t unreadable_in_a_row_ = 0;
    bool loop_ = false;

    std::optional<StereoFrame> read(const ReplayItem& item) const;
};

}  // namespace landsite

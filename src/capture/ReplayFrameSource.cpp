#include "landsite/capture/ReplayFrameSource.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <fstream>
#include <map>

#include "landsite/capture/DeviceError.h"
#include "landsite/core/Error.h"
#include "landsite/io/DataSet.h"
#include "landsite/io/InputFile.h"
#include "landsite/stereo/ImageFile.h"

namespace landsite {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

bool isImage(const fs::path& p) {
    static const char* extensions[] = {".png", ".jpg", ".jpeg", ".ppm", ".pgm", ".pnm", ".bmp", ".tif", ".tiff"};
    const std::string e = lower(p.extension().string());
    return std::any_of(std::begin(extensions), std::end(extensions), [&](const char* x) { return e == x; });
}

// A .ppm whose comments carry a point cloud (the thesis's "#time=", Cloud::Open's "# time = ").
bool isDataSet(const fs::path& p) {
    if (lower(p.extension().string()) != ".ppm") return false;
    std::ifstream in(p, std::ios::binary);
    char head[64] = {};
    in.read(head, sizeof head - 1);
    const std::string text(head, static_cast<std::size_t>(in.gcount()));
    return text.rfind("P6", 0) == 0 && (text.find("#time") != std::string::npos || text.find("# time") != std::string::npos ||
                                        text.find("#pointcount") != std::string::npos);
}

// Which view a file name marks, and the rest of the name that pairs it with the other view.
struct Marked {
    int view = -1;     // 0 left, 1 right
    std::string rest;  // the name without the marker
    int scheme = -1;
};

Marked markOf(const std::string& name) {
    const std::string l = lower(name);
    // Prefixes: left/right, im0/im1 (Middlebury), I1_/I2_ (KIT), cam0/cam1.
    static const std::pair<const char*, const char*> prefixes[] = {
        {"left", "right"}, {"im0", "im1"}, {"i1_", "i2_"}, {"cam0", "cam1"}};
    for (int k = 0; k < 4; ++k)
        for (int v = 0; v < 2; ++v) {
            const std::string p = v == 0 ? prefixes[k].first : prefixes[k].second;
            if (l.rfind(p, 0) == 0) return {v, name.substr(p.size()), k};
        }
    // Suffixes before the extension: *_left / *_right, *-left / *-right.
    const auto dot = l.rfind('.');
    const std::string stem = l.substr(0, dot);
    static const std::pair<const char*, const char*> suffixes[] = {{"_left", "_right"}, {"-left", "-right"}};
    for (int k = 0; k < 2; ++k)
        for (int v = 0; v < 2; ++v) {
            const std::string s = v == 0 ? suffixes[k].first : suffixes[k].second;
            if (stem.size() > s.size() && stem.compare(stem.size() - s.size(), s.size(), s) == 0)
                return {v, name.substr(0, stem.size() - s.size()) + name.substr(stem.size()), 4 + k};
        }
    return {};
}

fs::path calibrationIn(const fs::path& folder) {
    for (const char* name : {"calib.txt", "calib.yml", "calib.yaml", "calib.xml", "calibration.yml", "stereo.yml"}) {
        std::error_code ec;
        if (fs::is_regular_file(folder / name, ec)) return folder / name;
    }
    return {};
}

void collect(const fs::path& folder, const std::string& key_prefix, std::vector<ReplayItem>& items,
             std::vector<fs::path>& unpaired) {
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(folder))
        if (entry.is_regular_file()) files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    const fs::path calibration = calibrationIn(folder);

    // Pairs: same scheme, same rest of the name (extensions may differ: keep the first of each).
    std::map<std::pair<int, std::string>, ReplayItem> pairs;
    std::vector<fs::path> loose;
    for (const fs::path& f : files) {
        if (!isImage(f)) continue;
        if (isDataSet(f)) {
            ReplayItem item;
            item.key = key_prefix + f.stem().string();
            item.dataset = f;
            items.push_back(item);
            continue;
        }
        const Marked m = markOf(f.filename().string());
        if (m.view < 0) continue;
        // The pair's key: the rest without its extension, so left01.png and right01.jpg pair.
        const std::string rest = fs::path(m.rest).replace_extension().string();
        ReplayItem& item = pairs[{m.scheme, rest}];
        item.key = key_prefix + rest;
        (m.view == 0 ? item.left : item.right) = f;
        item.calibration = calibration;
    }
    for (auto& [id, item] : pairs) {
        if (!item.left.empty() && !item.right.empty()) items.push_back(item);
        else unpaired.push_back(item.left.empty() ? item.right : item.left);
    }
}

std::int64_t modificationTime(const fs::path& p) {
    std::error_code ec;
    const auto t = fs::last_write_time(p, ec);
    if (ec) return 0;
    const auto system = std::chrono::time_point_cast<std::chrono::seconds>(
        t - fs::file_time_type::clock::now() + std::chrono::system_clock::now());
    return system.time_since_epoch().count();
}

}  // namespace

bool naturalLess(const std::string& a, const std::string& b) {
    std::size_t i = 0, j = 0;
    while (i < a.size() && j < b.size()) {
        const bool da = std::isdigit(static_cast<unsigned char>(a[i])), db = std::isdigit(static_cast<unsigned char>(b[j]));
        if (da && db) {
            std::size_t ie = i, je = j;
            while (ie < a.size() && std::isdigit(static_cast<unsigned char>(a[ie]))) ++ie;
            while (je < b.size() && std::isdigit(static_cast<unsigned char>(b[je]))) ++je;
            // Compare the digit runs as numbers: strip leading zeros, then length, then digits.
            std::size_t ia = i, jb = j;
            while (ia + 1 < ie && a[ia] == '0') ++ia;
            while (jb + 1 < je && b[jb] == '0') ++jb;
            if (ie - ia != je - jb) return ie - ia < je - jb;
            const int c = a.compare(ia, ie - ia, b, jb, je - jb);
            if (c != 0) return c < 0;
            if (ie - i != je - j) return ie - i < je - j;  // "01" before "1" is arbitrary but fixed
            i = ie;
            j = je;
        } else {
            if (a[i] != b[j]) return a[i] < b[j];
            ++i;
            ++j;
        }
    }
    return a.size() - i < b.size() - j;
}

std::vector<ReplayItem> listReplayItems(const fs::path& folder, std::vector<fs::path>* unpaired) {
    std::vector<fs::path> alone;
    std::error_code ec;
    requireFolder(folder);
    std::vector<ReplayItem> items;
    try {
        collect(folder, "", items, alone);
        if (items.empty()) {
            // Middlebury keeps one pair per scene folder.
            std::vector<fs::path> folders;
            for (const auto& entry : fs::directory_iterator(folder))
                if (entry.is_directory()) folders.push_back(entry.path());
            for (const fs::path& f : folders) collect(f, f.filename().string() + "/", items, alone);
        }
    } catch (const fs::filesystem_error& e) {
        throw InputError(folder.string() + ": cannot be read (" + e.code().message() + ")");
    }
    if (items.empty())
        throw InputError(folder.string() +
                         ": no stereo pairs (im0/im1, left*/right*, I1_*/I2_*, cam0/cam1, *_left/*_right) and no data sets");
    std::stable_sort(items.begin(), items.end(), [](const ReplayItem& a, const ReplayItem& b) { return naturalLess(a.key, b.key); });
    if (unpaired) {
        std::sort(alone.begin(), alone.end());
        *unpaired = std::move(alone);
    }
    return items;
}

ReplayFrameSource::ReplayFrameSource(const fs::path& folder, bool loop)
    : folder_(folder), items_(listReplayItems(folder, &unpaired_)), loop_(loop) {}

std::vector<std::string> ReplayFrameSource::warnings() const {
    if (unpaired_.empty()) return {};
    constexpr std::size_t kNamed = 5;
    std::string text = unpaired_.size() == 1 ? "1 image without its other view is left out: "
                                             : std::to_string(unpaired_.size()) +
                                                   " images without their other view are left out: ";
    for (std::size_t k = 0; k < unpaired_.size() && k < kNamed; ++k) {
        std::error_code ec;
        const fs::path relative = fs::relative(unpaired_[k], folder_, ec);
        text += (k ? ", " : "") + (ec || relative.empty() ? unpaired_[k].filename().string() : relative.string());
    }
    if (unpaired_.size() > kNamed) text += ", ...";
    return {text};
}

std::optional<StereoFrame> ReplayFrameSource::next() {
    if (position_ >= items_.size()) {
        if (!loop_) return std::nullopt;
        position_ = 0;
    }
    const ReplayItem& item = items_[position_++];
    try {
        std::optional<StereoFrame> frame = read(item);
        unreadable_in_a_row_ = 0;
        return frame;
    } catch (const InputError& e) {
        // Frames deleted under a looping replay would otherwise be skipped for ever, a line each.
        if (loop_ && ++unreadable_in_a_row_ >= items_.size())
            throw DeviceError(folder_.string() + ": none of its " + std::to_string(items_.size()) +
                              " items can be read any more (the last: " + e.what() + ")");
        throw;
    }
}

std::optional<StereoFrame> ReplayFrameSource::read(const ReplayItem& item) const {
    StereoFrame frame;
    frame.name = item.key;
    if (!item.dataset.empty()) {
        auto scene = std::make_shared<Scene>(readDataSet(item.dataset));
        frame.timestamp = scene->timestamp;
        frame.scene = std::move(scene);
        frame.name = item.dataset.filename().string();
        return frame;
    }
    // Named by the left image as the folder holds it: "left07.jpg", "Piano/im0.png".
    std::error_code ec;
    const fs::path relative = fs::relative(item.left, folder_, ec);
    frame.name = ec || relative.empty() ? item.left.filename().string() : relative.string();
    frame.left = readImageFile(item.left);
    frame.right = readImageFile(item.right);
    frame.timestamp = modificationTime(item.left);
    frame.calibration_file = item.calibration.string();
    return frame;
}

std::string ReplayFrameSource::describe() const {
    std::size_t pairs = 0;
    for (const ReplayItem& i : items_) pairs += i.dataset.empty();
    return "replay " + folder_.string() + ": " + std::to_string(pairs) + " stereo pairs, " +
           std::to_string(items_.size() - pairs) + " data sets" + (loop_ ? ", looped" : "");
}

std::optional<StereoCalibration> ReplayFrameSource::calibration() const {
    const fs::path file = calibrationIn(folder_);
    if (file.empty()) return std::nullopt;
    return readStereoCalibration(file);
}

}  // namespace landsite

// The module liblandsite_open3d.so: Open3D's readers behind the one entry point of Open3dCloud.h.
#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <mutex>
#include <regex>

#include <open3d/io/PointCloudIO.h>
#include <open3d/utility/Logging.h>

#include "Open3dCloud.h"

namespace {

// Open3D's messages come coloured and prefixed ("\x1b[1;33m[Open3D WARNING] Read PCD failed:
// unable to read data.\x1b[0;m"): the last one, plain.
std::string plainLastMessage(const std::string& said) {
    static const std::regex colour("\x1b\\[[0-9;]*m");
    static const std::regex level("\\[Open3D [A-Z]+\\] ");
    std::string text = std::regex_replace(std::regex_replace(said, colour, "\n"), level, "");
    std::string last;
    std::size_t start = 0;
    while (start < text.size()) {
        const std::size_t end = text.find('\n', start);
        const std::string line = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (line.find_first_not_of(" \t\r") != std::string::npos) last = line;
        if (end == std::string::npos) break;
        start = end + 1;
    }
    return last;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) bool landsite_decode_cloud(const char* path, const char* format,
                                                                            landsite::DecodedCloud* out,
                                                                            std::string* error) {
    static std::mutex one_at_a_time;  // the logger and stderr are the process's
    std::lock_guard<std::mutex> lock(one_at_a_time);
    std::string said;
    auto& logger = open3d::utility::Logger::GetInstance();
    logger.SetPrintFunction([&said](const std::string& message) { said += message; });
    logger.SetVerbosityLevel(open3d::utility::VerbosityLevel::Warning);

    // RPly prints its own errors on stderr; the user gets landsite's one line instead.
    std::fflush(stderr);
    const int saved = ::dup(2);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (null >= 0) {
        ::dup2(null, 2);
        ::close(null);
    }
    open3d::geometry::PointCloud cloud;
    const bool ok = open3d::io::ReadPointCloud(path, cloud, open3d::io::ReadPointCloudOption(format, false, false, false));
    std::fflush(stderr);
    if (saved >= 0) {
        ::dup2(saved, 2);
        ::close(saved);
    }
    logger.ResetPrintFunction();
    if (!ok) {
        *error = plainLastMessage(said);
        if (error->empty()) *error = "Open3D could not read it";
        return false;
    }
    const std::size_t n = cloud.points_.size();
    out->xyz.resize(3 * n);
    for (std::size_t k = 0; k < n; ++k)
        for (int c = 0; c < 3; ++c) out->xyz[3 * k + c] = static_cast<float>(cloud.points_[k][c]);
    out->rgb.clear();
    if (cloud.colors_.size() == n && n > 0) {
        out->rgb.resize(3 * n);
        for (std::size_t k = 0; k < n; ++k)
            for (int c = 0; c < 3; ++c) {
                const double v = cloud.colors_[k][c] * 255.0 + 0.5;
                out->rgb[3 * k + c] = static_cast<std::uint8_t>(v < 0 ? 0 : v > 255 ? 255 : v);
            }
    }
    return true;
}

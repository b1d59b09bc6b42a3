#include "landsite/io/PosesFile.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "landsite/core/Error.h"
#include "landsite/io/InputFile.h"

namespace landsite {
namespace {

std::string where(const std::string& name, int line) { return name + ":" + std::to_string(line); }

std::string formatOffset(const Eigen::Vector2d& offset) {
    char text[64];
    std::snprintf(text, sizeof text, "(%g, %g)", offset.x(), offset.y());
    return text;
}

}  // namespace

std::vector<Eigen::Vector2d> parsePoses(const std::string& text, const std::string& name, std::size_t frames) {
    std::istringstream in(text);
    std::vector<Eigen::Vector2d> offsets;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        line = line.substr(0, line.find('#'));
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream fields(line);
        double u = 0, v = 0;
        std::string rest;
        if (!(fields >> u)) {
            if (line.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank
            throw InputError(where(name, number) + ": expected 'u v' in metres");
        }
        if (!(fields >> v) || (fields >> rest)) throw InputError(where(name, number) + ": expected 'u v' in metres");
        const Eigen::Vector2d offset(u, v);
        if (!offset.allFinite() || offset.norm() > kMaxPoseOffset)
            throw InputError(where(name, number) + ": the pose " + formatOffset(offset) +
                             " is over 1e6 m from the first frame's origin");
        offsets.push_back(offset);
    }
    if (offsets.size() != frames)
        throw InputError(name + ": " + std::to_string(offsets.size()) + " poses for " + std::to_string(frames) +
                         " data sets");
    return offsets;
}

std::vector<Eigen::Vector2d> readPoses(const std::filesystem::path& path, std::size_t frames) {
    return parsePoses(readInputFile(path, "a poses file"), path.string(), frames);
}

}  // namespace landsite

#include "landsite/io/VerticalFile.h"

#include <charconv>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "landsite/core/Error.h"
#include "landsite/io/InputFile.h"

namespace landsite {

std::filesystem::path verticalFileFor(const std::filesystem::path& data_set) {
    std::filesystem::path file = data_set;
    return file.replace_extension(".up");
}

Eigen::Vector3d readVerticalFile(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec))
        throw InputError(path.string() + ": no vertical file (its data set's --up sidecar)");
    std::istringstream in(readInputFile(path, "a vertical file"));
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        line = line.substr(0, line.find('#'));
        std::vector<double> values;
        const char* p = line.data();
        const char* end = line.data() + line.size();
        bool bad = false;
        while (p < end && !bad) {
            while (p < end && (*p == ',' || *p == ' ' || *p == '\t' || *p == '\r')) ++p;
            if (p == end) break;
            double v = 0;
            const auto [next, ec] = std::from_chars(p, end, v);
            bad = ec != std::errc();
            values.push_back(v);
            p = next;
        }
        if (values.empty() && !bad) continue;  // blank or comment
        const std::string where = path.string() + ":" + std::to_string(number);
        if (bad || values.size() != 3) throw InputError(where + ": expected the vertical as three numbers 'x y z'");
        const Eigen::Vector3d up(values[0], values[1], values[2]);
        if (!up.allFinite()) throw InputError(where + ": the vertical must be finite");
        if (!(up.norm() > 1e-12)) throw InputError(where + ": the vertical has zero length");
        return up.normalized();
    }
    throw InputError(path.string() + ": holds no vertical (one line 'x y z')");
}

}  // namespace landsite

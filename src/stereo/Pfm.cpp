#include "landsite/stereo/Pfm.h"

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "landsite/core/Error.h"
#include "landsite/io/InputFile.h"
#include "landsite/io/InputText.h"

namespace landsite {
namespace {

[[noreturn]] void fail(const std::string& name, const std::string& what) { throw InputError(name + ": " + what); }

// One header line: up to '\n' (a '\r' before it is dropped), leading and trailing blanks trimmed.
std::string headerLine(const std::string& bytes, std::size_t& pos, const std::string& name) {
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos || end - pos > 256) fail(name, "truncated PFM header");
    const std::string_view line = trimmed(std::string_view(bytes).substr(pos, end - pos));
    pos = end + 1;
    return std::string(line);
}

}  // namespace

cv::Mat parsePfm(const std::string& bytes, const std::string& name) {
    std::size_t pos = 0;
    const std::string magic = headerLine(bytes, pos, name);
    int channels = 0;
    if (magic == "Pf") channels = 1;
    else if (magic == "PF") channels = 3;
    else fail(name, "not a PFM file (the first line should be Pf or PF)");

    std::istringstream dims(headerLine(bytes, pos, name));
    long long width = 0, height = 0;
    std::string rest;
    if (!(dims >> width >> height) || (dims >> rest) || width <= 0 || height <= 0 || width > 65536 ||
        height > 65536)
        fail(name, "the second line should be two positive numbers, width and height");

    const std::string scale_text = headerLine(bytes, pos, name);
    double scale = 0;
    try {
        std::size_t used = 0;
        scale = std::stod(scale_text, &used);
        if (used != scale_text.size()) throw std::invalid_argument(scale_text);
    } catch (const std::exception&) {
        fail(name, "the third line should be the scale, a number");
    }
    if (scale == 0 || !std::isfinite(scale)) fail(name, "the scale must be a non-zero number");
    const bool little = scale < 0;

    const std::size_t count = static_cast<std::size_t>(width) * height * channels;
    if (bytes.size() - pos < count * 4)
        fail(name, "has " + std::to_string(bytes.size() - pos) + " bytes of data, needs " +
                       std::to_string(count * 4));

    cv::Mat image(static_cast<int>(height), static_cast<int>(width), CV_MAKETYPE(CV_32F, channels));
    const bool swap = little != (std::endian::native == std::endian::little);
    const std::size_t row_bytes = static_cast<std::size_t>(width) * channels * 4;
    for (int r = 0; r < image.rows; ++r) {
        // File row 0 is the bottom image row.
        const char* src = bytes.data() + pos + static_cast<std::size_t>(image.rows - 1 - r) * row_bytes;
        auto* dst = image.ptr<float>(r);
        for (std::size_t k = 0; k < static_cast<std::size_t>(width) * channels; ++k) {
            std::uint32_t u;
            std::memcpy(&u, src + 4 * k, 4);
            if (swap) u = __builtin_bswap32(u);
            std::memcpy(dst + k, &u, 4);
        }
    }
    return image;
}

cv::Mat readPfm(const std::filesystem::path& path) {
    return parsePfm(readInputFile(path, "a PFM file"), path.string());
}

std::string formatPfm(const cv::Mat& image) {
    if (image.depth() != CV_32F || (image.channels() != 1 && image.channels() != 3))
        throw InputError("PFM: only 1- or 3-channel float images can be written");
    std::string out = (image.channels() == 1 ? "Pf\n" : "PF\n") + std::to_string(image.cols) + " " +
                      std::to_string(image.rows) + "\n-1\n";
    const std::size_t row_bytes = static_cast<std::size_t>(image.cols) * image.channels() * 4;
    for (int r = image.rows - 1; r >= 0; --r) {
        const auto* p = image.ptr<float>(r);
        for (std::size_t k = 0; k < row_bytes / 4; ++k) {
            std::uint32_t u;
            std::memcpy(&u, p + k, 4);
            if constexpr (std::endian::native != std::endian::little) u = __builtin_bswap32(u);
            out.append(reinterpret_cast<const char*>(&u), 4);
        }
    }
    return out;
}

}  // namespace landsite

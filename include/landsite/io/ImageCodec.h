#pragma once
// Image files in and out without OpenCV's imgcodecs: stb_image decodes (PNG 8 and 16 bit, JPEG,
// BMP, binary PGM/PPM, TGA, GIF, PSD, HDR), stb_image_write encodes PNG. imgcodecs brings in about
// 140 shared libraries (GDAL, codecs) whose loading cost every landsite command 0.1 s at start
// (docs/performance.md); the two stb libraries are one small one.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "landsite/core/Image.h"

namespace landsite {

// A decoded image, row-major, channels interleaved in file order (grey, grey+alpha, RGB, RGBA).
struct DecodedImage {
    int width = 0, height = 0;
    int channels = 0;  // 1 to 4
    int bits = 8;      // 8: `bytes` holds the samples; 16: `words` does
    std::vector<std::uint8_t> bytes;
    std::vector<std::uint16_t> words;
};

// Decodes an image in memory; 16-bit PNGs and PGMs keep their depth. Throws InputError naming
// `what` when the bytes are not an image stb_image reads.
DecodedImage decodeImage(const std::uint8_t* data, std::size_t size, const std::string& what);
// The same for a file. Throws InputError for a missing file, a folder, or bytes that do not decode.
DecodedImage decodeImageFile(const std::filesystem::path& path);

// PNG bytes of 8-bit samples, `channels` (1 to 4) interleaved, rows in `order` (a GL read-back
// is encoded as it is, never flipped first). Throws InputError.
std::string encodePng(const std::uint8_t* pixels, int width, int height, int channels,
                      RowOrder order = RowOrder::TopFirst);

}  // namespace landsite

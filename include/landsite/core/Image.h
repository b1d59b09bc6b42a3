#pragma once
#include <cstdint>
#include <vector>

namespace landsite {

// An interleaved RGB image. Samples are kept at the file's own depth (maxval up to 65535), so that a
// 16-bit data set is written back exactly as it was read.
struct Image {
    int width = 0;
    int height = 0;
    int maxval = 255;
    std::vector<std::uint16_t> rgb;  // width * height * 3 samples, row-major, top row first

    Image() = default;
    Image(int w, int h, int max_value = 255)
        : width(w), height(h), maxval(max_value), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}

    bool empty() const { return width <= 0 || height <= 0; }
    std::size_t sampleIndex(int row, int col) const {
        return (static_cast<std::size_t>(row) * width + col) * 3;
    }
    // The image scaled to 8 bits per sample, for display and PNG output.
    std::vector<std::uint8_t> toRgb8() const;
};

// An 8-bit interleaved RGB picture, top row first: what is drawn on (the overlay) and encoded.
struct Rgb8Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb;  // width * height * 3 bytes

    bool empty() const { return width <= 0 || height <= 0; }
};

// The order of a buffer's rows: images run top first, OpenGL's glReadPixels bottom first.
enum class RowOrder { TopFirst, BottomFirst };

}  // namespace landsite

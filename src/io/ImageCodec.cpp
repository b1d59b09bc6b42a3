#include "landsite/io/ImageCodec.h"

#include <iterator>
#include <memory>

#include <stb_image.h>
#include <stb_image_write.h>

#include "landsite/core/Error.h"
#include "landsite/io/InputFile.h"

namespace landsite {
namespace {

struct StbFree {
    void operator()(void* p) const { stbi_image_free(p); }
};

}  // namespace

DecodedImage decodeImage(const std::uint8_t* data, std::size_t size, const std::string& what) {
    if (data == nullptr || size == 0 || size > static_cast<std::size_t>(INT32_MAX))
        throw InputError(what + ": not an image (empty)");
    const int n = static_cast<int>(size);
    DecodedImage out;
    int w = 0, h = 0, c = 0;
    if (stbi_is_16_bit_from_memory(data, n)) {
        std::unique_ptr<stbi_us, StbFree> pixels(stbi_load_16_from_memory(data, n, &w, &h, &c, 0));
        if (!pixels) throw InputError(what + ": not an image landsite can read (" + stbi_failure_reason() + ")");
        out.bits = 16;
        out.words.assign(pixels.get(), pixels.get() + static_cast<std::size_t>(w) * h * c);
    } else {
        std::unique_ptr<stbi_uc, StbFree> pixels(stbi_load_from_memory(data, n, &w, &h, &c, 0));
        if (!pixels)
            throw InputError(what + ": not an image landsite can read (PNG, JPEG, BMP, PGM/PPM, TGA; " +
                             stbi_failure_reason() + ")");
        out.bits = 8;
        out.bytes.assign(pixels.get(), pixels.get() + static_cast<std::size_t>(w) * h * c);
    }
    out.width = w;
    out.height = h;
    out.channels = c;
    return out;
}

DecodedImage decodeImageFile(const std::filesystem::path& path) {
    const std::string bytes = readInputFile(path, "an image");
    return decodeImage(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size(), path.string());
}

std::string encodePng(const std::uint8_t* pixels, int width, int height, int channels, RowOrder order) {
    if (pixels == nullptr || width <= 0 || height <= 0 || channels < 1 || channels > 4)
        throw InputError("a PNG needs pixels, a size and 1 to 4 channels");
    std::string out;
    auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
    };
    // stb_image_write walks rows by a signed stride: from the last row backwards reads a bottom-first
    // buffer top first, without a flipped copy.
    const int stride = width * channels;
    const std::uint8_t* first = pixels;
    if (order == RowOrder::BottomFirst) first += static_cast<std::size_t>(height - 1) * stride;
    if (!stbi_write_png_to_func(append, &out, width, height, channels, first,
                                order == RowOrder::BottomFirst ? -stride : stride))
        throw InputError("the image could not be encoded as PNG");
    return out;
}

}  // namespace landsite

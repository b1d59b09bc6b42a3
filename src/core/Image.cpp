#include "landsite/core/Image.h"

namespace landsite {

std::vector<std::uint8_t> Image::toRgb8() const {
    std::vector<std::uint8_t> out(rgb.size());
    if (maxval == 255) {
        for (std::size_t k = 0; k < rgb.size(); ++k) out[k] = static_cast<std::uint8_t>(rgb[k]);
        return out;
    }
    const unsigned m = maxval > 0 ? static_cast<unsigned>(maxval) : 255u;
    for (std::size_t k = 0; k < rgb.size(); ++k) {
        const unsigned v = rgb[k] > m ? m : rgb[k];
        out[k] = static_cast<std::uint8_t>((v * 255u + m / 2) / m);
    }
    return out;
}

}  // namespace landsite

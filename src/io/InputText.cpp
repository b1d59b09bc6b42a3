#include "landsite/io/InputText.h"

#include <cstddef>

namespace landsite {

std::string quotedInput(std::string_view text) {
    constexpr std::size_t kMaxShown = 40;
    std::string out = "'";
    for (std::size_t k = 0; k < text.size() && k < kMaxShown; ++k) {
        const auto c = static_cast<unsigned char>(text[k]);
        if (c >= 0x20 && c < 0x7f) {
            out += static_cast<char>(c);
        } else {
            static constexpr char kHex[] = "0123456789abcdef";
            out += "\\x";
            out += kHex[c >> 4];
            out += kHex[c & 15];
        }
    }
    if (text.size() > kMaxShown) out += "...";
    out += "'";
    return out;
}

std::string_view trimmed(std::string_view text, std::string_view blanks) {
    const std::size_t first = text.find_first_not_of(blanks);
    if (first == std::string_view::npos) return {};
    return text.substr(first, text.find_last_not_of(blanks) - first + 1);
}

}  // namespace landsite

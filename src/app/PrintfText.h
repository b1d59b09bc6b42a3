#pragma once
// printf's formatting into a std::string, for the panel's lines that are worked out apart from
// ImGui: they read as ImGui::Text(fmt, ...) would have drawn them.
#include <cstdio>
#include <string>

namespace landsite::app {

template <typename... Values>
std::string printfText(const char* fmt, Values... values) {
    const int length = std::snprintf(nullptr, 0, fmt, values...);
    if (length <= 0) return {};
    std::string text(static_cast<std::size_t>(length), '\0');
    std::snprintf(text.data(), text.size() + 1, fmt, values...);
    return text;
}

}  // namespace landsite::app

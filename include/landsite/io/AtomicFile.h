#pragma once
#include <filesystem>
#include <string_view>

namespace landsite {

// Writes `bytes` to `path` so that the file is either the old one or the whole new one, and a
// killed process leaves no partial file (an OutputSet of one file: see OutputSet.h). Throws
// InputError if the path exists and `overwrite` is false, or if the folder cannot be written.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes, bool overwrite);

}  // namespace landsite

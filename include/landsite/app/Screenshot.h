#pragma once
// Screenshots (F12 / K): the window's pixels as a PNG whose name is the local time it was taken,
// "landsite-20240131-142501.png", with "-2", "-3", ... when that exists, so none is overwritten.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "landsite/core/Image.h"

namespace landsite::app {

std::filesystem::path screenshotPath(const std::filesystem::path& folder,
                                     std::chrono::system_clock::time_point when);

// Writes `rgb` (width * height * 3 bytes, rows in `order`: a glReadPixels buffer is BottomFirst)
// as a PNG through a temporary file and a rename. Throws InputError when `path` exists or cannot
// be written.
void writeScreenshot(const std::vector<std::uint8_t>& rgb, int width, int height, const std::filesystem::path& path,
                     RowOrder order = RowOrder::TopFirst);

}  // namespace landsite::app

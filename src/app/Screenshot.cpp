#include "landsite/app/Screenshot.h"

#include <ctime>
#include <string>
#include <string_view>

#include "landsite/core/Error.h"
#include "landsite/io/AtomicFile.h"
#include "landsite/io/ImageCodec.h"

namespace landsite::app {

std::filesystem::path screenshotPath(const std::filesystem::path& folder,
                                     std::chrono::system_clock::time_point when) {
    const std::time_t t = std::chrono::system_clock::to_time_t(when);
    std::tm local{};
    localtime_r(&t, &local);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "landsite-%Y%m%d-%H%M%S", &local);
    std::filesystem::path path = folder / (std::string(stamp) + ".png");
    for (int k = 2; std::filesystem::exists(path); ++k)
        path = folder / (std::string(stamp) + "-" + std::to_string(k) + ".png");
    return path;
}

void writeScreenshot(const std::vector<std::uint8_t>& rgb, int width, int height, const std::filesystem::path& path,
                     RowOrder order) {
    if (width <= 0 || height <= 0 || rgb.size() != static_cast<std::size_t>(width) * height * 3)
        throw InputError("screenshot: " + std::to_string(width) + "x" + std::to_string(height) +
                         " does not match " + std::to_string(rgb.size()) + " bytes");
    writeFileAtomically(path, encodePng(rgb.data(), width, height, 3, order), false);
}

}  // namespace landsite::app

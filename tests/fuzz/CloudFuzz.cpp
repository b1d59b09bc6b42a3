// Feeds arbitrary bytes to the PCD and PLY readers: the strict header checks here, then, for what
// they accept, Open3D's decoding in its module (not instrumented: its own faults show only as
// crashes). A refusal is one printable line naming the file; an accepted cloud must be a scene
// whose every point lies on a pixel of its image.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "FuzzChecks.h"
#include "landsite/core/Error.h"
#include "landsite/io/PointCloudFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = "/tmp/landsite-fuzz-cloud-" + std::to_string(::getpid());
    FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) return 0;
    std::fwrite(data, 1, size, file);
    std::fclose(file);
    try {
        const landsite::Scene scene = landsite::readScene(path);
        for (const landsite::Point& p : scene.points)
            if (p.i < 0 || p.j < 0 || p.i >= scene.height() || p.j >= scene.width())
                landsite::fuzz::failCheck("a point off the image at (" + std::to_string(p.i) + ", " + std::to_string(p.j) + ")");
        if (scene.image.rgb.size() != static_cast<std::size_t>(scene.width()) * scene.height() * 3)
            landsite::fuzz::failCheck("the image's samples do not match its size");
    } catch (const landsite::InputError& e) {
        landsite::fuzz::requireOneLineNaming(e, path);
    }
    return 0;
}

// Feeds arbitrary text to the poses parser. The first byte is the number of frames the descent has
// (modulo 8), so that the fuzzer can match the count and reach what is accepted; the rest is the
// file. A refusal is a one-line InputError naming the file; what is accepted is one finite pose per
// frame, none over kMaxPoseOffset from the first frame's origin.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "FuzzChecks.h"
#include "landsite/core/Error.h"
#include "landsite/io/PosesFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    const std::size_t frames = data[0] % 8;
    const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
    const std::string name = "fuzz-poses.txt";
    std::vector<Eigen::Vector2d> poses;
    try {
        poses = landsite::parsePoses(text, name, frames);
    } catch (const landsite::InputError& error) {
        landsite::fuzz::requireOneLineNaming(error, name);
        return 0;
    }
    if (poses.size() != frames) landsite::fuzz::failCheck("the pose count differs from the frames'");
    for (const Eigen::Vector2d& pose : poses)
        if (!pose.allFinite() || !(pose.norm() <= landsite::kMaxPoseOffset))
            landsite::fuzz::failCheck("a pose that is not finite or too far was accepted");
    return 0;
}

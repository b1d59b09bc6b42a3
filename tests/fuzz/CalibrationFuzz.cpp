// Feeds arbitrary text to the calibration parser, whichever of its kinds the text looks like
// (OpenCV FileStorage YAML/XML/JSON, Middlebury calib.txt, KIT "name: values"), then rectifies what
// it accepts and takes its geometry, as `landsite stereo` does. Each step may refuse with a one-line
// InputError naming the file; nothing may crash, hit undefined behaviour or throw anything else (a
// cv::Exception that escapes is a finding). What is accepted must be what the header promises, so
// that the stereo pipeline can trust it: single-channel doubles of the documented sizes, finite, and
// a geometry with a positive focal length and baseline.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

#include "FuzzChecks.h"
#include "landsite/core/Error.h"
#include "landsite/stereo/StereoCalibration.h"

namespace {

using landsite::fuzz::failCheck;
using landsite::fuzz::requireOneLineNaming;

const std::string kName = "fuzz-calib.txt";

void requireMatrix(const cv::Mat& m, const char* key, int rows, int cols) {
    if (m.empty()) return;
    if (m.type() != CV_64FC1) failCheck(std::string(key) + " is not single-channel double");
    if (m.rows != rows || (cols > 0 && m.cols != cols))
        failCheck(std::string(key) + " is " + std::to_string(m.rows) + "x" + std::to_string(m.cols));
    if (!cv::checkRange(m)) failCheck(std::string(key) + " holds a value that is not finite");
}

void requireWellFormed(const landsite::StereoCalibration& c) {
    requireMatrix(c.M1, "M1", 3, 3);
    requireMatrix(c.M2, "M2", 3, 3);
    requireMatrix(c.D1, "D1", 1, 0);
    requireMatrix(c.D2, "D2", 1, 0);
    requireMatrix(c.R, "R", 3, 3);
    requireMatrix(c.T, "T", 3, 1);
    requireMatrix(c.R1, "R1", 3, 3);
    requireMatrix(c.R2, "R2", 3, 3);
    requireMatrix(c.P1, "P1", 3, 4);
    requireMatrix(c.P2, "P2", 3, 4);
    requireMatrix(c.Q, "Q", 4, 4);
    if (!c.needsRectification() && !c.hasRectification()) failCheck("neither cameras nor projections");
    if (c.image_size.width < 0 || c.image_size.height < 0 || (c.image_size.width > 0) != (c.image_size.height > 0))
        failCheck("image size " + std::to_string(c.image_size.width) + "x" + std::to_string(c.image_size.height));
    if (c.num_disparities < 0) failCheck("negative num_disparities");
}

void requireUsableGeometry(const landsite::StereoCalibration& c) {
    const landsite::RectifiedGeometry g = c.geometry();  // must not refuse what was accepted
    for (const double v : {g.f, g.cx_left, g.cx_right, g.cy, g.baseline})
        if (!std::isfinite(v)) failCheck("the geometry holds a value that is not finite");
    if (!(g.f > 0) || !(g.baseline > 0)) failCheck("the geometry's f or baseline is not positive");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    landsite::StereoCalibration calibration;
    try {
        calibration = landsite::parseStereoCalibration(text, kName);
    } catch (const landsite::InputError& error) {
        requireOneLineNaming(error, kName);
        return 0;
    }
    requireWellFormed(calibration);
    if (calibration.hasRectification()) requireUsableGeometry(calibration);
    try {
        completeRectification(calibration, cv::Size(640, 480));
    } catch (const landsite::InputError& error) {
        requireOneLineNaming(error, kName);
        return 0;
    }
    requireWellFormed(calibration);
    requireUsableGeometry(calibration);
    return 0;
}

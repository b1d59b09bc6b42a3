#pragma once
// The calibration of a stereo pair: what `landsite calibrate` writes and what `stereo` and
// `capture` read.
//
// Two kinds of file are understood:
//  - OpenCV FileStorage (YAML, XML or JSON) as stereoCalibrate / stereoRectify write it: the raw
//    cameras M1 D1 M2 D2 and the pose R T of camera 2 in camera 1 (the pair is then rectified here),
//    optionally with the rectification R1 R2 P1 P2 Q; or only P1 P2 (and Q) for a pair whose images
//    are already rectified. image_width / image_height, when present, fix the image size.
//  - Middlebury's calib.txt (cam0=, cam1=, baseline= in mm, doffs=, width=, height=, ndisp=) for
//    pairs that are already rectified.
//  - "name: values" lines with 3x4 projections by rows (the KIT Karlsruhe sequences' calib.txt):
//    P1_roi P2_roi when present (images cropped to the region of interest), else P1 P2; the
//    images are rectified already.
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

namespace landsite {

// The rectified geometry that depth comes from: both views share f and cy; the principal points'
// columns may differ (Middlebury's doffs = cx_right - cx_left).
struct RectifiedGeometry {
    double f = 0;          // focal length, pixels
    double cx_left = 0;    // principal point column of the rectified left view
    double cx_right = 0;   // ... and of the right view
    double cy = 0;         // principal point row of both views
    double baseline = 0;   // metres, > 0 (the right camera sits at +baseline along x)

    // Depth in metres of a point whose columns differ by `disparity` = x_left - x_right pixels.
    double depth(double disparity) const { return f * baseline / (disparity + cx_right - cx_left); }
};

struct StereoCalibration {
    cv::Size image_size;   // the size the calibration is for; empty: take the images' size
    // The raw cameras (empty for a pair that is rectified already).
    cv::Mat M1, D1, M2, D2;  // 3x3 camera matrices, 1xN distortion (k1 k2 p1 p2 [k3 ...])
    cv::Mat R, T;            // 3x3 rotation and 3x1 translation of camera 2 relative to camera 1
    // The rectification (computed by completeRectification when only the raw cameras are given).
    cv::Mat R1, R2;          // 3x3 rectifying rotations
    cv::Mat P1, P2;          // 3x4 projections of the rectified views
    cv::Mat Q;               // 4x4 disparity-to-depth matrix
    int num_disparities = 0; // a bound on the disparity range when the file gives one (ndisp), else 0
    std::string source;      // the file it came from, for messages

    // True when the images must be undistorted and rectified before matching.
    bool needsRectification() const { return !M1.empty(); }
    // True once P1 and P2 are known (after completeRectification for raw cameras).
    bool hasRectification() const { return !P1.empty() && !P2.empty(); }
    // The geometry of P1, P2; throws InputError if they do not describe a horizontal rig.
    RectifiedGeometry geometry() const;
};

// Reads either kind of file (detected by its content). Throws InputError naming the file and the
// missing or malformed entry.
StereoCalibration readStereoCalibration(const std::filesystem::path& path);

// What readStereoCalibration does with the file's text once it has read it; `name` is the file, for
// messages. Every refusal is an InputError, OpenCV's parsing faults included.
StereoCalibration parseStereoCalibration(const std::string& text, const std::string& name);

// Parses Middlebury's calib.txt: tokens are trimmed, keys may come in any order.
StereoCalibration parseMiddleburyCalibration(const std::string& text, const std::string& name);

// Computes R1 R2 P1 P2 Q from M1 D1 M2 D2 R T with cv::stereoRectify (zero disparity at infinity,
// alpha 0: only valid pixels) for `size` (the calibration's own size when it has one). Does nothing
// when the rectification is already there or the pair needs none.
void completeRectification(StereoCalibration& calibration, cv::Size size);

// Writes a YAML file that readStereoCalibration reads back; through a temporary file and a rename.
// Throws InputError if `path` exists and `overwrite` is false.
void writeStereoCalibration(const StereoCalibration& calibration, const std::filesystem::path& path,
                            bool overwrite);

}  // namespace landsite

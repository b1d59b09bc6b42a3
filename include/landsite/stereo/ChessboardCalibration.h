#pragma once
// Stereo calibration from chessboard pairs, as OpenCV's stereo_calib sample does it: find the inner
// corners, refine them, calibrate each camera, then the pair, then rectify.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "landsite/stereo/StereoCalibration.h"

namespace landsite {

struct ChessboardOptions {
    cv::Size board{9, 6};   // inner corners per row and column
    double square = 0.025;  // side of a square in metres: the unit of T and so of every depth
    void check() const;     // throws OptionsError
};

struct ChessboardPair {
    cv::Mat left, right;  // 8-bit grey or BGR, one size
    std::string name;     // for messages ("left01.jpg + right01.jpg")
};

struct ChessboardCalibration {
    StereoCalibration calibration;  // M1 D1 M2 D2 R T and R1 R2 P1 P2 Q, image_size set
    double rms = 0;                 // stereoCalibrate's RMS reprojection error, pixels
    double left_rms = 0, right_rms = 0;  // the single-camera calibrations' RMS
    // After rectification a corner lies on the same row in both views: the mean and largest
    // |y_left - y_right| over every corner of every pair used, pixels.
    double epipolar_mean = 0, epipolar_max = 0;
    std::vector<std::string> used;     // the pairs where both views showed the whole board
    std::vector<std::string> skipped;  // ... and the others
};

// Throws InputError when the pairs differ in size or fewer than 3 pairs show the whole board.
ChessboardCalibration calibrateFromChessboards(const std::vector<ChessboardPair>& pairs,
                                               const ChessboardOptions& options);

// Mean and largest |y_left - y_right| of corresponding image points after undistorting and
// rectifying them with `calibration` (which must have M1 D1 M2 D2 R1 R2 P1 P2).
std::pair<double, double> rectifiedRowError(const StereoCalibration& calibration,
                                            const std::vector<std::vector<cv::Point2f>>& left_points,
                                            const std::vector<std::vector<cv::Point2f>>& right_points);

}  // namespace landsite

#include "landsite/stereo/ChessboardCalibration.h"

#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

cv::Mat grey(const cv::Mat& image) {
    cv::Mat g = image;
    if (g.channels() == 3) cv::cvtColor(g, g, cv::COLOR_BGR2GRAY);
    if (g.depth() != CV_8U) g.convertTo(g, CV_8U, g.depth() == CV_16U ? 1.0 / 257 : 1.0);
    return g;
}

bool findCorners(const cv::Mat& image, cv::Size board, std::vector<cv::Point2f>& corners) {
    const cv::Mat g = grey(image);
    if (!cv::findChessboardCorners(g, board, corners,
                                   cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
        return false;
    cv::cornerSubPix(g, corners, cv::Size(11, 11), cv::Size(-1, -1),
                     cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01));
    return true;
}

}  // namespace

void ChessboardOptions::check() const {
    if (board.width < 2 || board.height < 2 || board.width > 100 || board.height > 100)
        throw OptionsError("the board must have 2 to 100 inner corners each way");
    if (board.width == board.height)
        throw OptionsError("a square board (" + std::to_string(board.width) + "x" + std::to_string(board.height) +
                           ") has no orientation; use one with different corner counts");
    if (!(square > 0) || !std::isfinite(square)) throw OptionsError("the square size must be a positive length");
}

std::pair<double, double> rectifiedRowError(const StereoCalibration& c,
                                            const std::vector<std::vector<cv::Point2f>>& left_points,
                                            const std::vector<std::vector<cv::Point2f>>& right_points) {
    double sum = 0, largest = 0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < left_points.size(); ++k) {
        std::vector<cv::Point2f> l, r;
        cv::undistortPoints(left_points[k], l, c.M1, c.D1, c.R1, c.P1);
        cv::undistortPoints(right_points[k], r, c.M2, c.D2, c.R2, c.P2);
        for (std::size_t q = 0; q < l.size(); ++q) {
            const double e = std::abs(l[q].y - r[q].y);
            sum += e;
            largest = std::max(largest, e);
            ++count;
        }
    }
    return {count ? sum / count : 0.0, largest};
}

ChessboardCalibration calibrateFromChessboards(const std::vector<ChessboardPair>& pairs,
                                               const ChessboardOptions& options) {
    options.check();
    if (pairs.empty()) throw InputError("calibration: no image pairs");
    const cv::Size size = pairs.front().left.size();

    ChessboardCalibration out;
    std::vector<std::vector<cv::Point2f>> left_points, right_points;
    for (const ChessboardPair& p : pairs) {
        if (p.left.empty() || p.right.empty()) throw InputError(p.name + ": an image is empty");
        if (p.left.size() != size || p.right.size() != size)
            throw InputError(p.name + ": the images are not all " + std::to_string(size.width) + "x" +
                             std::to_string(size.height));
        std::vector<cv::Point2f> l, r;
        if (findCorners(p.left, options.board, l) && findCorners(p.right, options.board, r)) {
            left_points.push_back(std::move(l));
            right_points.push_back(std::move(r));
            out.used.push_back(p.name);
        } else {
            out.skipped.push_back(p.name);
        }
    }
    if (left_points.size() < 3)
        throw InputError("calibration: only " + std::to_string(left_points.size()) + " of " +
                         std::to_string(pairs.size()) + " pairs show the whole " + std::to_string(options.board.width) +
                         "x" + std::to_string(options.board.height) +
                         " board in both views; at least 3 are needed (is --board right?)");

    std::vector<cv::Point3f> board;
    for (int y = 0; y < options.board.height; ++y)
        for (int x = 0; x < options.board.width; ++x)
            board.emplace_back(static_cast<float>(x * options.square), static_cast<float>(y * options.square), 0.f);
    const std::vector<std::vector<cv::Point3f>> object(left_points.size(), board);

    StereoCalibration& c = out.calibration;
    c.image_size = size;
    // Each camera alone first, with k3 fixed (a dozen views do not pin a sixth-order term), then
    // the pair, refining the intrinsics from there.
    const int single_flags = cv::CALIB_FIX_K3;
    std::vector<cv::Mat> rvecs, tvecs;
    try {
        out.left_rms = cv::calibrateCamera(object, left_points, size, c.M1, c.D1, rvecs, tvecs, single_flags);
        out.right_rms = cv::calibrateCamera(object, right_points, size, c.M2, c.D2, rvecs, tvecs, single_flags);
        cv::Mat E, F;
        out.rms = cv::stereoCalibrate(object, left_points, right_points, c.M1, c.D1, c.M2, c.D2, size, c.R, c.T, E, F,
                                      cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_FIX_K3,
                                      cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 100, 1e-6));
    } catch (const cv::Exception& e) {
        throw InputError(std::string("calibration failed: ") + e.err);
    }
    c.D1 = c.D1.reshape(1, 1);
    c.D2 = c.D2.reshape(1, 1);
    completeRectification(c, size);
    std::tie(out.epipolar_mean, out.epipolar_max) = rectifiedRowError(c, left_points, right_points);
    return out;
}

}  // namespace landsite

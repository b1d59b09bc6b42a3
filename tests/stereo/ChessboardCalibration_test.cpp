#include "landsite/stereo/ChessboardCalibration.h"

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "StereoTestData.h"
#include "landsite/core/Error.h"
#include "landsite/stereo/ImageFile.h"
#include "landsite/stereo/StereoRectifier.h"

namespace landsite {
namespace {

std::vector<ChessboardPair> opencvPairs() {
    std::vector<ChessboardPair> pairs;
    const auto dir = test::sharedData() / "opencv-calib";
    for (int k = 1; k <= 14; ++k) {
        if (k == 10) continue;  // the set has no pair 10
        const std::string n = (k < 10 ? "0" : "") + std::to_string(k);
        pairs.push_back({readImageFile(dir / ("left" + n + ".jpg")), readImageFile(dir / ("right" + n + ".jpg")), n});
    }
    return pairs;
}

// One calibration for the whole suite: finding corners in 26 images takes a few seconds.
class OpenCvCalibrationSet : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        if (!std::filesystem::exists(test::sharedData() / "opencv-calib")) return;
        pairs_ = new std::vector<ChessboardPair>(opencvPairs());
        result_ = new ChessboardCalibration(calibrateFromChessboards(*pairs_, ChessboardOptions{}));
    }
    static void TearDownTestSuite() {
        delete pairs_;
        delete result_;
    }
    void SetUp() override {
        if (!result_) GTEST_SKIP() << "no shared data at " << test::sharedData() / "opencv-calib";
    }
    static std::vector<ChessboardPair>* pairs_;
    static ChessboardCalibration* result_;
};
std::vector<ChessboardPair>* OpenCvCalibrationSet::pairs_ = nullptr;
ChessboardCalibration* OpenCvCalibrationSet::result_ = nullptr;

TEST_F(OpenCvCalibrationSet, ReprojectionAndEpipolarErrorsAreUnderAPixel) {
    const ChessboardCalibration& r = *result_;
    EXPECT_GE(r.used.size(), 10u);
    EXPECT_LT(r.rms, 1.0);
    EXPECT_GT(r.rms, 0.0);
    EXPECT_LT(r.epipolar_mean, 1.0);
    // One corner each near the image edge in pairs 02 and 05 reaches 2.7 and 3.7 px; all others < 0.9.
    EXPECT_LT(r.epipolar_max, 5.0);
    // The sample's intrinsics.yml has fx = 534.8 for these cameras.
    EXPECT_NEAR(r.calibration.M1.at<double>(0, 0), 534.8, 15.0);
    // Camera 2 is to the right, about 3.3 squares away.
    EXPECT_LT(r.calibration.T.at<double>(0), 0.0);
    EXPECT_NEAR(r.calibration.geometry().baseline, 3.3 * 0.025, 0.3 * 0.025);
}

TEST_F(OpenCvCalibrationSet, RectifiedImagesHaveTheBoardOnTheSameRows) {
    // Through the remap tables, not only the point formulas: corners found again in the rectified
    // images lie on one row in both.
    const StereoRectifier rectifier(result_->calibration, result_->calibration.image_size);
    double sum = 0;
    int count = 0;
    for (std::size_t k = 0; k < pairs_->size(); k += 3) {
        cv::Mat left, right;
        rectifier.rectify((*pairs_)[k].left, (*pairs_)[k].right, left, right);
        std::vector<cv::Point2f> l, r;
        if (!cv::findChessboardCorners(left, cv::Size(9, 6), l) || !cv::findChessboardCorners(right, cv::Size(9, 6), r))
            continue;
        cv::cornerSubPix(left, l, cv::Size(11, 11), cv::Size(-1, -1), {cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 0.01});
        cv::cornerSubPix(right, r, cv::Size(11, 11), cv::Size(-1, -1), {cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 0.01});
        for (std::size_t q = 0; q < l.size(); ++q) {
            sum += std::abs(l[q].y - r[q].y);
            ++count;
        }
    }
    ASSERT_GT(count, 54 * 3);
    EXPECT_LT(sum / count, 1.0);
}

TEST(ChessboardCalibration, TooFewBoardsWrongSizesAndBadOptions) {
    const cv::Mat blank(120, 160, CV_8U, cv::Scalar(200));
    std::vector<ChessboardPair> blanks(4, ChessboardPair{blank, blank, "blank"});
    try {
        calibrateFromChessboards(blanks, ChessboardOptions{});
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("0 of 4"), std::string::npos) << e.what();
    }
    blanks.push_back({cv::Mat(100, 160, CV_8U, cv::Scalar(0)), blank, "small"});
    EXPECT_THROW(calibrateFromChessboards(blanks, ChessboardOptions{}), InputError);
    EXPECT_THROW(calibrateFromChessboards({}, ChessboardOptions{}), InputError);
    ChessboardOptions square;
    square.board = cv::Size(7, 7);
    EXPECT_THROW(square.check(), OptionsError);
    ChessboardOptions size;
    size.square = 0;
    EXPECT_THROW(size.check(), OptionsError);
}

}  // namespace
}  // namespace landsite

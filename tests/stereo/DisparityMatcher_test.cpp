#include "landsite/stereo/DisparityMatcher.h"

#include <cmath>

#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/OptionsErrorOf.h"

#include "StereoTestData.h"
#include "landsite/core/Error.h"

namespace landsite {
namespace {

// A textured square at disparity `near` in front of a textured background at `far`: the square
// covers left columns [a, b) and right columns [a - near, b - near).
struct SquareScene {
    cv::Mat left, right;
    int a = 90, b = 150, top = 40, bottom = 100, near = 20, far = 6;
};

SquareScene squareScene() {
    SquareScene s;
    const cv::Size size(240, 140);
    const cv::Mat background = test::noiseTexture(cv::Size(size.width + s.far, size.height), 7);
    const cv::Mat square = test::noiseTexture(cv::Size(s.b - s.a, s.bottom - s.top), 8);
    s.left = background.colRange(0, size.width).clone();
    s.right = background.colRange(s.far, s.far + size.width).clone();
    square.copyTo(s.left(cv::Rect(s.a, s.top, s.b - s.a, s.bottom - s.top)));
    square.copyTo(s.right(cv::Rect(s.a - s.near, s.top, s.b - s.a, s.bottom - s.top)));
    return s;
}

// The share of pixels in `box` whose disparity is within `tolerance` of `expected`.
double shareNear(const cv::Mat& d, cv::Rect box, double expected, double tolerance) {
    int good = 0;
    for (int r = box.y; r < box.y + box.height; ++r)
        for (int c = box.x; c < box.x + box.width; ++c) good += std::abs(d.at<float>(r, c) - expected) <= tolerance;
    return double(good) / box.area();
}

class MatcherKinds : public ::testing::TestWithParam<MatcherKind> {};

TEST_P(MatcherKinds, EachReferenceViewIndexesItsOwnPixels) {
    const SquareScene s = squareScene();
    MatcherOptions options;
    options.kind = GetParam();
    options.num_disparities = 32;
    const DisparityMatcher matcher(options);
    const cv::Mat left_ref = matcher.compute(s.left, s.right, ReferenceView::Left);
    const cv::Mat right_ref = matcher.compute(s.left, s.right, ReferenceView::Right);
    ASSERT_EQ(left_ref.type(), CV_32F);
    ASSERT_EQ(left_ref.size(), s.left.size());

    // Inner parts of the square, away from its edges where the block straddles two depths.
    const cv::Rect in_left(s.a + 8, s.top + 8, s.b - s.a - 16, s.bottom - s.top - 16);
    const cv::Rect in_right = in_left - cv::Point(s.near, 0);
    EXPECT_GT(shareNear(left_ref, in_left, s.near, 0.5), 0.9);
    EXPECT_GT(shareNear(right_ref, in_right, s.near, 0.5), 0.9);
    // Columns where only the left view sees the square, and columns where only the right one does:
    // each map has the square's disparity in its own columns and not in the other's.
    const cv::Rect left_only(132, s.top + 8, 12, s.bottom - s.top - 16);
    const cv::Rect right_only(76, s.top + 8, 12, s.bottom - s.top - 16);
    EXPECT_GT(shareNear(left_ref, left_only, s.near, 0.5), 0.9);
    EXPECT_LT(shareNear(right_ref, left_only, s.near, 1.0), 0.1);
    EXPECT_GT(shareNear(right_ref, right_only, s.near, 0.5), 0.9);
    EXPECT_LT(shareNear(left_ref, right_only, s.near, 1.0), 0.1);
    // Background far from the square, in both.
    const cv::Rect corner(40, 5, 40, 25);
    EXPECT_GT(shareNear(left_ref, corner, s.far, 0.5), 0.9);
    EXPECT_GT(shareNear(right_ref, corner, s.far, 0.5), 0.9);
}

TEST_P(MatcherKinds, SubpixelDisparityOfAPlane) {
    // A slanted plane: the right image is the left resampled at x + d(x), d from 10 to 14 px.
    const cv::Size size(200, 100);
    const cv::Mat texture = test::noiseTexture(cv::Size(size.width + 20, size.height), 3);
    cv::Mat texture_f;
    texture.convertTo(texture_f, CV_32F);
    cv::Mat map_x(size, CV_32F), map_y(size, CV_32F), left_x(size, CV_32F);
    for (int r = 0; r < size.height; ++r)
        for (int c = 0; c < size.width; ++c) {
            left_x.at<float>(r, c) = static_cast<float>(c);
            map_y.at<float>(r, c) = static_cast<float>(r);
        }
    cv::Mat left, right;
    texture.colRange(0, size.width).copyTo(left);
    // A right pixel x sees the texture at u where u - d(u) = x, d(u) = 10 + 4 u / W.
    for (int r = 0; r < size.height; ++r)
        for (int c = 0; c < size.width; ++c)
            map_x.at<float>(r, c) = (c + 10.0f) / (1.0f - 4.0f / size.width);
    cv::remap(texture_f, right, map_x, map_y, cv::INTER_CUBIC);
    right.convertTo(right, CV_8U);

    MatcherOptions options;
    options.kind = GetParam();
    options.num_disparities = 32;
    const cv::Mat d = DisparityMatcher(options).compute(left, right, ReferenceView::Left);
    double error = 0;
    int n = 0;
    for (int r = 15; r < size.height - 15; ++r)
        for (int c = 40; c < size.width - 15; ++c) {
            const float v = d.at<float>(r, c);
            if (std::isnan(v)) continue;
            error += std::abs(v - (10.0 + 4.0 * c / size.width));
            ++n;
        }
    ASSERT_GT(n, 0.8 * (size.height - 30) * (size.width - 55));
    // Subpixel interpolation: well under the half pixel that integer disparities would give.
    EXPECT_LT(error / n, 0.2);
}

INSTANTIATE_TEST_SUITE_P(Kinds, MatcherKinds, ::testing::Values(MatcherKind::Sgbm, MatcherKind::Bm),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST(DisparityMatcher, PaddingMatchesTheFirstColumns) {
    const auto [left, right] = test::shiftedPair(cv::Size(160, 60), 10, 11);
    MatcherOptions options;
    options.num_disparities = 48;
    options.pad_border = false;
    const cv::Mat unpadded = DisparityMatcher(options).compute(left, right, ReferenceView::Left);
    options.pad_border = true;
    const cv::Mat padded = DisparityMatcher(options).compute(left, right, ReferenceView::Left);
    // OpenCV leaves the first num_disparities columns empty; padded, columns 12..47 are matched.
    const cv::Rect first(12, 8, 36, 44);
    EXPECT_LT(shareNear(unpadded, first, 10, 0.5), 0.05);
    EXPECT_GT(shareNear(padded, first, 10, 0.5), 0.9);
    // A left pixel whose match would lie left of the right image gets nothing.
    for (int r = 0; r < padded.rows; ++r)
        for (int c = 0; c < 10; ++c) {
            const float v = padded.at<float>(r, c);
            EXPECT_TRUE(std::isnan(v) || c - v >= 0) << r << "," << c << ": " << v;
        }
}

TEST(DisparityMatcher, TexturelessBlocksGetNoDisparity) {
    const cv::Mat flat(80, 160, CV_8U, cv::Scalar(128));
    MatcherOptions options;
    options.kind = MatcherKind::Bm;
    options.num_disparities = 16;
    const cv::Mat d = DisparityMatcher(options).compute(flat, flat, ReferenceView::Right);
    EXPECT_EQ(cv::countNonZero(d == d), 0);  // NaN != NaN: no valid pixel
}

// Issue 11, item 5: textured objects at disparity 14 over the left columns [0, 120) in front of a
// plain wall at disparity 4 (grey 140 and camera noise of sigma 1, each view its own) filling the
// rest. Right columns [106, 116) see what the left view does not (more texture).
struct PlainWallScene {
    cv::Mat left, right;
    int edge = 120, near = 14, far = 4;
};

PlainWallScene plainWallScene() {
    PlainWallScene s;
    const cv::Size size(320, 200);
    const cv::Mat objects = test::noiseTexture(cv::Size(size.width + 2 * s.near, size.height), 21);
    cv::Mat wall_left(size, CV_8U), wall_right(size, CV_8U);
    cv::RNG rng(22);
    rng.fill(wall_left, cv::RNG::NORMAL, 140, 1);
    rng.fill(wall_right, cv::RNG::NORMAL, 140, 1);
    s.left = wall_left;
    s.right = wall_right;
    objects.colRange(s.near, s.near + s.edge).copyTo(s.left.colRange(0, s.edge));
    const int seen_right = s.edge - s.near;  // right columns of the objects
    objects.colRange(2 * s.near, 2 * s.near + seen_right).copyTo(s.right.colRange(0, seen_right));
    test::noiseTexture(cv::Size(s.edge - s.far - seen_right, size.height), 23)
        .copyTo(s.right.colRange(seen_right, s.edge - s.far));
    return s;
}

int validIn(const cv::Mat& d, cv::Rect box) { return cv::countNonZero(d(box) == d(box)); }  // NaN != NaN

TEST(DisparityMatcher, APlainWallGetsNoInventedDisparities) {
    const PlainWallScene s = plainWallScene();
    MatcherOptions options;
    options.num_disparities = 32;
    options.plain_texture = 0;
    const cv::Mat unchecked = DisparityMatcher(options).compute(s.left, s.right, ReferenceView::Left);
    options.plain_texture = -1;  // the default
    const cv::Mat checked = DisparityMatcher(options).compute(s.left, s.right, ReferenceView::Left);

    // The wall beyond the reach (30 px) of the texture window's half (7 px) from the objects.
    const cv::Rect wall(s.edge + 40, 0, s.left.cols - s.edge - 40, s.left.rows);
    // Without the check SGBM fills much of the wall, the left-right check agreeing.
    EXPECT_GT(validIn(unchecked, wall), wall.area() / 5);
    EXPECT_EQ(validIn(checked, wall), 0);
    // The objects keep every disparity they had, and have the right one.
    const cv::Rect objects(0, 0, s.edge, s.left.rows);
    cv::Mat differs;
    cv::compare(checked(objects), unchecked(objects), differs, cv::CMP_NE);  // NaN too: NaN != NaN
    cv::Mat both_nan = (checked(objects) != checked(objects)) & (unchecked(objects) != unchecked(objects));
    EXPECT_EQ(cv::countNonZero(differs & ~both_nan), 0);
    EXPECT_GT(shareNear(checked, cv::Rect(20, 10, s.edge - 40, s.left.rows - 20), s.near, 0.5), 0.9);
}

TEST(DisparityMatcher, ANarrowPlainGapKeepsItsDisparities) {
    // A textured plane at disparity 9 with a plain band 30 px wide (under twice the reach).
    auto [left, right] = test::shiftedPair(cv::Size(240, 100), 9, 31);
    const int a = 100, width = 30;
    cv::Mat band(left.rows, width, CV_8U);
    cv::RNG rng(32);
    rng.fill(band, cv::RNG::NORMAL, 120, 1);
    band.copyTo(left.colRange(a, a + width));
    rng.fill(band, cv::RNG::NORMAL, 120, 1);
    band.copyTo(right.colRange(a - 9, a - 9 + width));
    MatcherOptions options;
    options.num_disparities = 16;
    options.plain_texture = 0;
    const cv::Mat unchecked = DisparityMatcher(options).compute(left, right, ReferenceView::Left);
    options.plain_texture = -1;
    const cv::Mat checked = DisparityMatcher(options).compute(left, right, ReferenceView::Left);
    const cv::Rect gap(a, 10, width, left.rows - 20);
    EXPECT_GT(validIn(unchecked, gap), gap.area() / 2);
    EXPECT_EQ(validIn(checked, gap), validIn(unchecked, gap));
    // Turned tighter, the same check empties the band's middle.
    options.plain_reach = 3;
    const cv::Mat tight = DisparityMatcher(options).compute(left, right, ReferenceView::Left);
    EXPECT_EQ(validIn(tight, cv::Rect(a + 12, 10, width - 24, left.rows - 20)), 0);
}

TEST(DisparityMatcher, ColourAndSixteenBitInputs) {
    auto [left, right] = test::shiftedPair(cv::Size(120, 60), 9, 5);
    cv::Mat left3, right3, left16, right16;
    cv::cvtColor(left, left3, cv::COLOR_GRAY2BGR);
    cv::cvtColor(right, right3, cv::COLOR_GRAY2BGR);
    left.convertTo(left16, CV_16U, 257);
    right.convertTo(right16, CV_16U, 257);
    MatcherOptions options;
    options.num_disparities = 16;
    const DisparityMatcher matcher(options);
    const cv::Rect inner(30, 10, 80, 40);
    EXPECT_GT(shareNear(matcher.compute(left3, right3, ReferenceView::Left), inner, 9, 0.5), 0.9);
    EXPECT_GT(shareNear(matcher.compute(left16, right16, ReferenceView::Left), inner, 9, 0.5), 0.9);
}

TEST(DisparityMatcher, BadInputsAndOptions) {
    const cv::Mat a(60, 100, CV_8U, cv::Scalar(0)), b(60, 90, CV_8U, cv::Scalar(0));
    const DisparityMatcher matcher{MatcherOptions{}};
    EXPECT_THROW(matcher.compute(a, b, ReferenceView::Left), InputError);
    EXPECT_THROW(matcher.compute(a, cv::Mat(), ReferenceView::Left), InputError);

    MatcherOptions o;
    o.num_disparities = 20;
    EXPECT_THROW(o.check(), OptionsError);
    o = {};
    o.block_size = 4;
    EXPECT_THROW(o.check(), OptionsError);
    o = {};
    o.kind = MatcherKind::Bm;
    o.block_size = 3;
    EXPECT_THROW(o.check(), OptionsError);
    o = {};
    o.uniqueness_ratio = 101;
    EXPECT_THROW(DisparityMatcher{o}, OptionsError);
    EXPECT_EQ(MatcherOptions{}.blockSize(), 3);
    EXPECT_EQ(MatcherOptions{}.plainTexture(), 1.5);
    o = {};
    o.kind = MatcherKind::Bm;
    EXPECT_EQ(o.plainTexture(), 0.0);  // BM's own texture check
    o.plain_texture = 2;
    EXPECT_EQ(o.plainTexture(), 2.0);
    EXPECT_EQ(parseMatcherKind("bm"), MatcherKind::Bm);
    EXPECT_THROW(parseMatcherKind("sad"), OptionsError);
    EXPECT_EQ(parseReferenceView("left"), ReferenceView::Left);
    EXPECT_THROW(parseReferenceView("centre"), OptionsError);
    EXPECT_EQ(parseSgbmMode("3way"), SgbmMode::ThreeWay);
    EXPECT_THROW(parseSgbmMode("fast"), OptionsError);
}

// Each option's error names the flag that sets it (issue 14).
TEST(DisparityMatcher, OptionErrorsNameTheirFlag) {
    const std::vector<std::pair<std::function<void(MatcherOptions&)>, std::string>> bad = {
        {[](MatcherOptions& o) { o.num_disparities = 20; }, "--num-disparities"},
        {[](MatcherOptions& o) { o.min_disparity = 2000; }, "--min-disparity"},
        {[](MatcherOptions& o) { o.block_size = 4; }, "--block"},
        {[](MatcherOptions& o) { o.kind = MatcherKind::Bm, o.block_size = 3; }, "--block"},
        {[](MatcherOptions& o) { o.uniqueness_ratio = 101; }, "--uniqueness"},
        {[](MatcherOptions& o) { o.texture_threshold = -1; }, "--texture"},
        {[](MatcherOptions& o) { o.speckle_range = -1; }, "--speckle-range"},
        {[](MatcherOptions& o) { o.lr_tolerance = std::nan(""); }, "--lr-tolerance"},
        {[](MatcherOptions& o) { o.plain_texture = -2; }, "--plain-texture"},
        {[](MatcherOptions& o) { o.plain_texture = std::nan(""); }, "--plain-texture"},
        {[](MatcherOptions& o) { o.plain_reach = -1; }, "--plain-reach"},
    };
    for (const auto& [change, flag] : bad) {
        MatcherOptions o;
        change(o);
        const std::string message = test::optionsErrorOf([&] { o.check(); });
        EXPECT_TRUE(test::namesFlagFirst(message, flag)) << flag << ": " << message;
    }
    for (const auto& [parse, flag] : std::vector<std::pair<std::function<void()>, std::string>>{
             {[] { parseMatcherKind("sad"); }, "--matcher"},
             {[] { parseSgbmMode("fast"); }, "--sgbm-mode"},
             {[] { parseReferenceView("centre"); }, "--reference"}}) {
        const std::string message = test::optionsErrorOf(parse);
        EXPECT_TRUE(test::namesFlagFirst(message, flag)) << flag << ": " << message;
    }
}

// Issue 13, item 11: BM's 11-pixel block on a 10x10 pair reached the user as OpenCV's own
// assertion text with an internal error.
TEST(DisparityMatcher, APairSmallerThanTheBlockIsAnInputError) {
    MatcherOptions o;
    o.kind = MatcherKind::Bm;
    const DisparityMatcher matcher{o};
    const cv::Mat tiny(10, 10, CV_8U, cv::Scalar(9));
    try {
        matcher.compute(tiny, tiny, ReferenceView::Right);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "stereo pair: the images are 10x10, not larger than the 11-pixel block (--block)");
    }
    EXPECT_THROW(matcher.compute(cv::Mat(11, 40, CV_8U), cv::Mat(11, 40, CV_8U), ReferenceView::Left), InputError);
    const cv::Mat just(12, 12, CV_8U, cv::Scalar(9));
    EXPECT_EQ(matcher.compute(just, just, ReferenceView::Right).size(), just.size());
}

}  // namespace
}  // namespace landsite

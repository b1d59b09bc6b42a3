#include "landsite/stereo/StereoCalibration.h"

#include <unistd.h>

#include <fstream>
#include <functional>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "StereoTestData.h"
#include "common/TempFolder.h"
#include "landsite/core/Error.h"

namespace landsite {
namespace {

namespace fs = std::filesystem;

struct TempDir {
    test::TempFolder folder;
    const fs::path& path = folder.path();
    fs::path write(const std::string& name, const std::string& text) const {
        std::ofstream(path / name, std::ios::binary) << text;
        return path / name;
    }
};

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

TEST(StereoCalibration, MiddleburyWithExtraWhitespaceAndAnyKeyOrder) {
    const std::string text =
        "  baseline= 176.252  \n"
        "cam1=[ 1038.018 0 375.308 ; 0 1038.018 243.393 ; 0 0 1 ]\r\n"
        "\n"
        " ndisp= 73 \n"
        "cam0=[1038.018 0 322.037;0 1038.018 243.393;0 0 1]   \n"
        "height= 496\n"
        " doffs= 53.271 \n"
        "width=718\n";
    const StereoCalibration c = parseMiddleburyCalibration(text, "calib.txt");
    EXPECT_FALSE(c.needsRectification());
    EXPECT_EQ(c.image_size, cv::Size(718, 496));
    EXPECT_EQ(c.num_disparities, 73);
    const RectifiedGeometry g = c.geometry();
    EXPECT_DOUBLE_EQ(g.f, 1038.018);
    EXPECT_DOUBLE_EQ(g.cx_left, 322.037);
    EXPECT_DOUBLE_EQ(g.cx_right, 375.308);
    EXPECT_DOUBLE_EQ(g.cy, 243.393);
    EXPECT_DOUBLE_EQ(g.baseline, 0.176252);  // millimetres become metres
    // Z = baseline * f / (d + doffs): d = 30 px -> 176.252 * 1038.018 / 83.271 mm.
    EXPECT_NEAR(g.depth(30.0), 176.252 * 1038.018 / (30.0 + 53.271) / 1000.0, 1e-9);
    EXPECT_NEAR(g.f * g.baseline / g.depth(30.0) - (g.cx_right - g.cx_left), 30.0, 1e-9) << "and back";
    // Q agrees with the same formula: W = (d + doffs) / B, Z = f / W.
    cv::Mat p = (cv::Mat_<double>(4, 1) << 100, 200, 30, 1);
    cv::Mat q = c.Q * p;
    EXPECT_NEAR(q.at<double>(2) / q.at<double>(3), g.depth(30.0), 1e-9);
    EXPECT_NEAR(q.at<double>(0) / q.at<double>(3), (100 - 322.037) * g.depth(30.0) / g.f, 1e-9);
}

TEST(StereoCalibration, ReadsEverySharedMiddleburyFile) {
    for (const char* scene : {"Adirondack", "Motorcycle", "Piano", "Recycle"}) {
        const auto path = test::middlebury(scene) / "calib.txt";
        LANDSITE_REQUIRE_DATA(path);
        const StereoCalibration c = readStereoCalibration(path);
        EXPECT_GT(c.geometry().baseline, 0.17) << scene;
        EXPECT_LT(c.geometry().baseline, 0.20) << scene;
        EXPECT_GE(c.num_disparities, 65) << scene;
    }
}

TEST(StereoCalibration, KarlsruheProjectionsByRows) {
    const auto path = test::sharedData() / "karlsruhe" / "calib.txt";
    LANDSITE_REQUIRE_DATA(path);
    const StereoCalibration c = readStereoCalibration(path);
    EXPECT_FALSE(c.needsRectification());
    const RectifiedGeometry g = c.geometry();
    // The README's figures for the cropped images: f = 645.2401, cx = 635.9587, cy = 194.1291,
    // B = 368.2632 / f = 0.5707 m, no doffs.
    EXPECT_NEAR(g.f, 645.2401, 1e-4);
    EXPECT_NEAR(g.cx_left, 635.9587, 1e-4);
    EXPECT_NEAR(g.cy, 194.1291, 1e-4);
    EXPECT_NEAR(g.baseline, 0.5707, 1e-4);
    EXPECT_NEAR(g.depth(85.0), 368.2632 / 85.0, 1e-3);
}

TEST(StereoCalibration, MiddleburyFaultsNameTheKey) {
    const std::string good_cams =
        "cam0=[1 0 2; 0 1 3; 0 0 1]\ncam1=[1 0 4; 0 1 3; 0 0 1]\n";
    EXPECT_NE(messageOf([&] { parseMiddleburyCalibration(good_cams, "m.txt"); }).find("baseline"), std::string::npos);
    EXPECT_NE(messageOf([&] { parseMiddleburyCalibration(good_cams + "baseline=abc\n", "m.txt"); }).find("baseline"),
              std::string::npos);
    EXPECT_NE(messageOf([&] { parseMiddleburyCalibration("cam0=[1 0 2; 0 1 3]\ncam1=[1 0 4; 0 1 3; 0 0 1]\nbaseline=5", "m.txt"); })
                  .find("cam0"),
              std::string::npos);
    EXPECT_NE(messageOf([&] { parseMiddleburyCalibration(good_cams + "baseline=-5\n", "m.txt"); }).find("positive"),
              std::string::npos);
    EXPECT_NE(messageOf([&] { parseMiddleburyCalibration(good_cams + "baseline=5\ndoffs=7\n", "m.txt"); }).find("doffs"),
              std::string::npos);
    EXPECT_NE(messageOf([&] { parseMiddleburyCalibration(good_cams + "baseline 5\n", "m.txt"); }).find("key=value"),
              std::string::npos);
}

TEST(StereoCalibration, CamerasWithoutTheirPoseAskForCalibrate) {
    const auto path = test::sharedData() / "opencv-calib" / "intrinsics.yml";
    LANDSITE_REQUIRE_DATA(path);
    const std::string message = messageOf([&] { readStereoCalibration(path); });
    EXPECT_NE(message.find("R T"), std::string::npos) << message;
    EXPECT_NE(message.find("landsite calibrate"), std::string::npos) << message;
}

TEST(StereoCalibration, BadFilesAreInputErrors) {
    TempDir dir;
    EXPECT_NE(messageOf([&] { readStereoCalibration(dir.path / "missing.yml"); }).find("no such file"), std::string::npos);
    EXPECT_NE(messageOf([&] { readStereoCalibration(dir.path); }).find("folder"), std::string::npos);
    EXPECT_NE(messageOf([&] { readStereoCalibration(dir.write("empty.yml", "")); }).find("empty"), std::string::npos);
    EXPECT_THROW(readStereoCalibration(dir.write("junk.yml", "\x01\x02 not yaml {{{")), InputError);
    EXPECT_NE(messageOf([&] { readStereoCalibration(dir.write("nothing.yml", "%YAML:1.0\nfoo: 3\n")); }).find("P1 P2"),
              std::string::npos);
    const std::string bad_m1 =
        "%YAML:1.0\nM1: !!opencv-matrix\n   rows: 2\n   cols: 2\n   dt: d\n   data: [1, 0, 0, 1]\n"
        "D1: [0, 0, 0, 0, 0]\nM2: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
        "D2: [0, 0, 0, 0, 0]\n";
    EXPECT_NE(messageOf([&] { readStereoCalibration(dir.write("m1.yml", bad_m1)); }).find("M1"), std::string::npos);
    const std::string swapped =
        "%YAML:1.0\nP1: !!opencv-matrix\n   rows: 3\n   cols: 4\n   dt: d\n   data: [500, 0, 320, 0, 0, 500, 240, 0, 0, 0, 1, 0]\n"
        "P2: !!opencv-matrix\n   rows: 3\n   cols: 4\n   dt: d\n   data: [500, 0, 320, 50, 0, 500, 240, 0, 0, 0, 1, 0]\n";
    EXPECT_NE(messageOf([&] { readStereoCalibration(dir.write("swapped.yml", swapped)); }).find("swapped"),
              std::string::npos);
}

TEST(StereoCalibration, WritesWhatItReads) {
    TempDir dir;
    StereoCalibration c;
    c.image_size = cv::Size(640, 480);
    c.M1 = (cv::Mat_<double>(3, 3) << 530, 0, 320, 0, 531, 240, 0, 0, 1);
    c.M2 = (cv::Mat_<double>(3, 3) << 529, 0, 322, 0, 530, 238, 0, 0, 1);
    c.D1 = (cv::Mat_<double>(1, 5) << 0.1, -0.2, 0.001, 0.002, 0);
    c.D2 = (cv::Mat_<double>(1, 5) << -0.1, 0.05, 0, 0, 0);
    cv::Mat rvec = (cv::Mat_<double>(3, 1) << 0.01, -0.02, 0.005);
    cv::Rodrigues(rvec, c.R);
    c.T = (cv::Mat_<double>(3, 1) << -0.12, 0.001, 0.002);
    completeRectification(c, c.image_size);
    ASSERT_TRUE(c.hasRectification());
    EXPECT_NEAR(c.geometry().baseline, cv::norm(c.T), 1e-6);

    const fs::path path = dir.path / "stereo.yml";
    writeStereoCalibration(c, path, false);
    const StereoCalibration back = readStereoCalibration(path);
    EXPECT_EQ(back.image_size, c.image_size);
    for (auto [a, b] : {std::pair{&c.M1, &back.M1}, {&c.D1, &back.D1}, {&c.R, &back.R}, {&c.T, &back.T},
                        {&c.P2, &back.P2}, {&c.Q, &back.Q}, {&c.R2, &back.R2}})
        EXPECT_LT(cv::norm(*a, *b, cv::NORM_INF), 1e-12);
    // Never overwritten silently.
    EXPECT_THROW(writeStereoCalibration(c, path, false), InputError);
    EXPECT_NO_THROW(writeStereoCalibration(c, path, true));
}

// What the calibration fuzzer (tests/fuzz/CalibrationFuzz.cpp) found: each input must be refused
// with a one-line InputError naming the file, not crash or escape as another exception.

std::string parseMessage(const std::string& text) {
    return messageOf([&] { parseStereoCalibration(text, "c.txt"); });
}

TEST(StereoCalibration, MessagesQuoteInputBytesPrintably) {
    const std::string message = parseMessage("cam0=[1038 0 322 ; 0 1038 24\x01\x1b[2J ; 0 0 1]\ncam1=[1 0 4; 0 1 3; 0 0 1]\n");
    EXPECT_NE(message.find("'cam0' is not a number: '24\\x01\\x1b[2J'"), std::string::npos) << message;
    const std::string line = parseMessage("cam0=[1 0 2; 0 1 3; 0 0 1]\nbase\rline\n");
    EXPECT_NE(line.find("line 'base\\x0dline' is not key=value"), std::string::npos) << line;
}

TEST(StereoCalibration, MatrixSizesAreCheckedBeforeOpenCvAllocatesThem) {
    // OpenCV allocated rows x cols (gigabytes) before counting the data.
    for (const char* size : {"rows: 3\n   cols: 2147483647\n", "rows: 100000\n   cols: 100000\n", "rows: 3\n   cols:g3\n",
                             "rows: 17\n   cols: 1\n"}) {
        const std::string text = std::string("%YAML:1.0\nP1: !!opencv-matrix\n   ") + size +
                                 "   dt: d\n   data: [ 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17 ]\n";
        EXPECT_EQ(parseMessage(text), "c.txt: 'P1' is not a matrix") << size;
    }
}

TEST(StereoCalibration, WhatOpenCvsParserThrowsOrCrashesOnIsAnInputError) {
    // An !!opencv-matrix entry without a name: std::length_error from inside OpenCV.
    EXPECT_EQ(parseMessage("%YAML:1.0\nM1: !!opencv-matrix\n   rows: 3\n   : [ 1 ]\n"),
              "c.txt: not an OpenCV calibration file (YAML/XML) nor a Middlebury calib.txt");
    // XML cut short inside a tag: OpenCV 4.6 dereferences a null pointer.
    const std::string xml = "<?xml version=\"1.0\"?>\n<opencv_storage>\n<P1 type_id=";
    EXPECT_EQ(parseMessage(xml), "c.txt: is cut short: an OpenCV XML file ends with </opencv_storage>");
    EXPECT_EQ(parseMessage(xml + " \n"), "c.txt: is cut short: an OpenCV XML file ends with </opencv_storage>");
    // A NUL byte ends OpenCV's reading there, which cuts the XML short the same way.
    EXPECT_EQ(parseMessage(xml + std::string(1, '\0') + "\"opencv-matrix\"></P1></opencv_storage>"),
              "c.txt: holds a NUL byte: not a calibration file");
    // A whole XML file is still read.
    const std::string whole =
        "<?xml version=\"1.0\"?>\n<opencv_storage>\n"
        "<P1 type_id=\"opencv-matrix\"><rows>3</rows><cols>4</cols><dt>d</dt>"
        "<data>500 0 320 0 0 500 240 0 0 0 1 0</data></P1>\n"
        "<P2 type_id=\"opencv-matrix\"><rows>3</rows><cols>4</cols><dt>d</dt>"
        "<data>500 0 320 -60 0 500 240 0 0 0 1 0</data></P2>\n</opencv_storage>\n";
    EXPECT_NEAR(parseStereoCalibration(whole, "c.xml").geometry().baseline, 0.12, 1e-12);
}

// OpenCV 4.6's YAML parser loops for ever on a key indented less than the first one when a '-'
// follows (the fuzzer's input, reduced): refused before OpenCV sees it, with or without the header.
TEST(StereoCalibration, YamlIndentedLessThanItsFirstKeyIsRefusedBeforeOpenCvLoopsOnIt) {
    const std::string message = "c.txt: is not a well-formed calibration YAML file: a line is indented less than its first key";
    EXPECT_EQ(parseMessage("%YAML:1.0\n dt: d\n2: -\nR"), message);
    EXPECT_EQ(parseMessage("%YAML:1.0\n---\n  a: d\n b: - 1\nR"), message);
    EXPECT_EQ(parseMessage(" a: d\nb: -\nR"), message);
    // A first key on the document's "---" line stands after it: OpenCV loops for ever on this one
    // too (the fuzzer's input, reduced), with or without a space after the dashes.
    EXPECT_EQ(parseMessage("%YAML:1.0\n---,:1\n--1-\nR"), message);
    EXPECT_EQ(parseMessage("%YAML:1.0\n--- a: 1\n--1-\nR\n"), message);
    // Comments and blank lines do not count, nor the header (a comment after the dashes neither);
    // a matrix's lines are indented more.
    const std::string yaml = "%YAML:1.0\n--- # the document\n# a comment\n\n"
                             "P1: !!opencv-matrix\n   rows: 3\n   cols: 4\n   dt: d\n"
                             "   data: [ 500, 0, 320, 0, 0, 500, 240, 0,\n      0, 0, 1, 0 ]\n"
                             "  # an indented comment\n"
                             "P2: !!opencv-matrix\n   rows: 3\n   cols: 4\n   dt: d\n"
                             "   data: [ 500, 0, 320, -60, 0, 500, 240, 0, 0, 0, 1, 0 ]\n";
    EXPECT_NEAR(parseStereoCalibration(yaml, "c.yml").geometry().baseline, 0.12, 1e-12);
}

TEST(StereoCalibration, NumbersThatAreNotFiniteAreRefused) {
    const std::string p1 = "P1: !!opencv-matrix\n   rows: 3\n   cols: 4\n   dt: d\n   data: [ 500, 0, 320, 0, 0, 500, 240, 0, 0, 0, 1, 0 ]\n";
    // The third row, which the geometry does not read, let .inf through.
    EXPECT_EQ(parseMessage("%YAML:1.0\n" + p1 + "P2: [ 500, 0, 320, -60, 0, 500, 240, 0, 0, .inf, 1, 0 ]\n"),
              "c.txt: 'P2' holds a number that is not finite");
    EXPECT_EQ(parseMessage("%YAML:1.0\n" + p1 + "P2: [ 500, 0, .nan, -60, 0, 500, 240, 0, 0, 0, 1, 0 ]\n"),
              "c.txt: 'P2' holds a number that is not finite");
    EXPECT_EQ(parseMessage("P1: 700 0 600 0 0 700 180 0 0 0 1 0\nP2: 700 0 nan -380 0 700 180 0 0 0 1 0\n"),
              "c.txt: 'P2' holds a number that is not finite");
    // Finite numbers whose product overflows: f times the baseline.
    EXPECT_EQ(parseMessage("cam0=[1e300 0 2; 0 1e300 3; 0 0 1]\ncam1=[1e300 0 4; 0 1e300 3; 0 0 1]\nbaseline=1e300\n"),
              "c.txt: holds numbers too large to project with");
}

TEST(StereoCalibration, MiddleburyImageSizeIsBounded) {
    const std::string cams = "cam0=[1 0 2; 0 1 3; 0 0 1]\ncam1=[1 0 4; 0 1 3; 0 0 1]\nbaseline=5\n";
    // 1e300 was converted to int: undefined behaviour.
    EXPECT_EQ(parseMessage(cams + "width=1e300\nheight=5\n"), "c.txt: 'width' and 'height' must be positive, at most 32768");
    EXPECT_EQ(parseMessage(cams + "width=5\nheight=0\n"), "c.txt: 'width' and 'height' must be positive, at most 32768");
    EXPECT_EQ(parseStereoCalibration(cams + "width=32768\nheight=5\n", "c.txt").image_size, cv::Size(32768, 5));
}

// Issue 11: a calibration is checked before any work. A key given twice is refused in every format
// (OpenCV and a map would each silently keep one of them).
TEST(StereoCalibration, AKeyGivenTwiceIsRefusedInEveryFormat) {
    const std::string p = "P1: !!opencv-matrix\n   rows: 3\n   cols: 4\n   dt: d\n   data: [ 500, 0, 320, 0, 0, 500, 240, 0, 0, 0, 1, 0 ]\n"
                          "P2: !!opencv-matrix\n   rows: 3\n   cols: 4\n   dt: d\n   data: [ 500, 0, 320, -60, 0, 500, 240, 0, 0, 0, 1, 0 ]\n";
    EXPECT_EQ(parseMessage("%YAML:1.0\nimage_width: 640\nimage_height: 480\nimage_width: 320\n" + p),
              "c.txt: 'image_width' is given twice");
    EXPECT_EQ(parseMessage("<?xml version=\"1.0\"?>\n<opencv_storage>\n<num_disparities>64</num_disparities>\n"
                           "<num_disparities>32</num_disparities>\n</opencv_storage>\n"),
              "c.txt: 'num_disparities' is given twice");
    const std::string cams = "cam0=[1 0 2; 0 1 3; 0 0 1]\ncam1=[1 0 4; 0 1 3; 0 0 1]\n";
    EXPECT_EQ(parseMessage(cams + "baseline=5\nbaseline=50\n"), "c.txt: 'baseline' is given twice");
    const std::string kit = "P1_roi: 500 0 320 0 0 500 240 0 0 0 1 0\nP2_roi: 500 0 320 -60 0 500 240 0 0 0 1 0\n";
    EXPECT_NO_THROW(parseStereoCalibration(kit, "c.txt"));
    EXPECT_EQ(parseMessage(kit + "P2_roi: 500 0 320 -30 0 500 240 0 0 0 1 0\n"), "c.txt: 'P2_roi' is given twice");
}

// The cameras' pose and focal lengths, and a rectification that is not of these cameras.
TEST(StereoCalibration, TheCamerasPoseAndRectificationMustAgree) {
    auto yaml = [](const std::string& m1, const std::string& t, const std::string& p2) {
        return "%YAML:1.0\nimage_width: 640\nimage_height: 480\n"
               "M1: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ " + m1 + " ]\n"
               "D1: [ 0, 0, 0, 0, 0 ]\n"
               "M2: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 500, 0, 320, 0, 500, 240, 0, 0, 1 ]\n"
               "D2: [ 0, 0, 0, 0, 0 ]\n"
               "R: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 1, 0, 0, 0, 1, 0, 0, 0, 1 ]\n"
               "T: [ " + t + " ]\n" + p2;
    };
    const std::string m1 = "500, 0, 320, 0, 500, 240, 0, 0, 1";
    const std::string rect =
        "R1: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 1, 0, 0, 0, 1, 0, 0, 0, 1 ]\n"
        "R2: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ 1, 0, 0, 0, 1, 0, 0, 0, 1 ]\n"
        "P1: !!opencv-matrix\n   rows: 3\n   cols: 4\n   dt: d\n   data: [ 500, 0, 320, 0, 0, 500, 240, 0, 0, 0, 1, 0 ]\n";
    auto p2 = [](const char* tx) {
        return std::string("P2: !!opencv-matrix\n   rows: 3\n   cols: 4\n   dt: d\n   data: [ 500, 0, 320, ") + tx +
               ", 0, 500, 240, 0, 0, 0, 1, 0 ]\n";
    };
    // -f |T| = -500 * 0.12 = -60: these agree.
    EXPECT_NEAR(parseStereoCalibration(yaml(m1, "-0.12, 0, 0", rect + p2("-60")), "c.yml").geometry().baseline, 0.12,
                1e-12);
    const std::string other = parseMessage(yaml(m1, "-0.12, 0, 0", rect + p2("-120")));
    EXPECT_NE(other.find("P2's baseline (0.24) and T's length (0.12) disagree"), std::string::npos) << other;
    EXPECT_EQ(parseMessage(yaml(m1, "0, 0, 0", "")),
              "c.txt: 'T' is zero: the two cameras would sit at one place (no baseline)");
    EXPECT_EQ(parseMessage(yaml("-500, 0, 320, 0, 500, 240, 0, 0, 1", "-0.12, 0, 0", "")),
              "c.txt: 'M1' needs positive focal lengths (fx, fy on its diagonal)");
}

}  // namespace
}  // namespace landsite

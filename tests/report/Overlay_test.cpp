#include "landsite/report/Overlay.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "landsite/core/Error.h"
#include "landsite/io/AtomicFile.h"

namespace landsite {
namespace {

namespace fs = std::filesystem;

// A 3x3 grid over a 30x30 grey image with every cell safe and one site in the middle.
struct Fixture {
    Scene scene;
    GridAnalysis analysis;
    Fixture() {
        scene.image = Image(30, 30);
        std::fill(scene.image.rgb.begin(), scene.image.rgb.end(), 128);
        analysis.options.rows = 3;
        analysis.options.cols = 3;
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) {
                CellResult cell;
                cell.row = r;
                cell.col = c;
                cell.pixels = {c * 10, c * 10 + 10, r * 10, r * 10 + 10};
                cell.verdict = (r == 0 && c == 2) ? Verdict::Unsafe : Verdict::Safe;
                analysis.cells.push_back(cell);
            }
    }
};

std::array<int, 3> rgbAt(const Rgb8Image& im, int row, int col) {
    const auto k = (static_cast<std::size_t>(row) * im.width + col) * 3;
    return {im.rgb[k], im.rgb[k + 1], im.rgb[k + 2]};
}

TEST(Overlay, BoxesSafeCellsInBlueAndLeavesUnsafeOnesAlone) {
    Fixture f;
    const Rgb8Image out = makeOverlay(f.scene, f.analysis, {.top_sites = 0});
    ASSERT_EQ(out.width, 30);
    // The box of safe cell (0, 0) runs along row 1 from column 1 to 8.
    EXPECT_EQ(rgbAt(out, 1, 4), (std::array<int, 3>{0, 114, 178}));
    EXPECT_EQ(rgbAt(out, 5, 1), (std::array<int, 3>{0, 114, 178}));
    // Inside the box the image is untouched.
    EXPECT_EQ(rgbAt(out, 5, 5), (std::array<int, 3>{128, 128, 128}));
    // Unsafe cell (0, 2): no box.
    EXPECT_EQ(rgbAt(out, 1, 24), (std::array<int, 3>{128, 128, 128}));
}

TEST(Overlay, MarksTheTopSite) {
    Fixture f;
    LandingSite site;
    site.rank = site.row = site.col = 1;
    site.centroid = {0, 0, 2};
    f.analysis.sites.push_back(site);
    const Rgb8Image out = makeOverlay(f.scene, f.analysis);
    // The site's marker is a cross at the centre of cell (1, 1), in amber.
    const auto centre = rgbAt(out, 15, 15);
    EXPECT_GT(centre[0], 200);
    EXPECT_GT(centre[1], 150);
    EXPECT_LT(centre[2], 60);
}

TEST(Overlay, DrawsTheVehiclesDiscAsTheCameraSeesIt) {
    Fixture f;
    // A camera 4 m above level ground, 20 px focal length, centre (14.5, 14.5): a disc of 0.5 m
    // radius below it is a circle of 2.5 px; one of 1.0 m, 5 px.
    f.analysis.camera.valid = true;
    f.analysis.camera.fx = f.analysis.camera.fy = 20;
    f.analysis.camera.cx = f.analysis.camera.cy = 14.5;
    f.analysis.ground.valid = true;
    f.analysis.ground.up = {0, 0, -1};
    f.analysis.ground.offset = -4;
    f.analysis.ground.origin = {0, 0, 4};
    f.analysis.options.vehicle_radius_m = 1.0;
    LandingSite site;
    site.rank = 1;
    site.row = site.col = 1;
    site.centroid = {0, 0, 4};
    f.analysis.sites.push_back(site);
    const Rgb8Image out = makeOverlay(f.scene, f.analysis, {.box_safe = false});
    auto amber = [](std::array<int, 3> c) { return c[0] > 150 && c[1] > 100 && c[2] < 100; };
    // The circle passes 5 px right of and below the centre, not 9 px.
    EXPECT_TRUE(amber(rgbAt(out, 14, 19)) || amber(rgbAt(out, 15, 19)) || amber(rgbAt(out, 14, 20)));
    EXPECT_TRUE(amber(rgbAt(out, 19, 14)) || amber(rgbAt(out, 19, 15)) || amber(rgbAt(out, 20, 14)));
    EXPECT_FALSE(amber(rgbAt(out, 15, 24)));
    EXPECT_FALSE(amber(rgbAt(out, 24, 15)));
}

TEST(Overlay, PngAndPpmHoldTheDrawnPixels) {
    Fixture f;
    const fs::path dir = fs::temp_directory_path() / ("landsite-overlay-" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path png = dir / "overlay.png";
    const Rgb8Image out = makeOverlay(f.scene, f.analysis);
    writeFileAtomically(png, overlayPng(out, png.string()), false);
    const cv::Mat back = cv::imread(png.string(), cv::IMREAD_COLOR);
    ASSERT_EQ(back.cols, 30);
    const cv::Vec3b bgr = back.at<cv::Vec3b>(1, 4);
    EXPECT_EQ(bgr[0], 178);  // blue
    EXPECT_EQ(bgr[1], 114);
    EXPECT_EQ(bgr[2], 0);
    EXPECT_THROW(writeFileAtomically(png, overlayPng(out, png.string()), false), InputError);
    EXPECT_NO_THROW(writeFileAtomically(png, overlayPng(out, png.string()), true));
    writeFileAtomically(dir / "overlay.ppm", overlayPpm(out, "overlay.ppm"), false);
    std::ifstream ppm(dir / "overlay.ppm", std::ios::binary);
    std::string magic;
    ppm >> magic;
    EXPECT_EQ(magic, "P6");
    EXPECT_EQ(fs::file_size(dir / "overlay.ppm"), std::string("P6\n30 30\n255\n").size() + 30 * 30 * 3);
    for (const auto& e : fs::directory_iterator(dir))
        EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
    fs::remove_all(dir);
}

}  // namespace
}  // namespace landsite

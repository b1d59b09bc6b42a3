// `landsite render`'s 2D zoom and pan (src/cli/RenderCommand.cpp): the picture an operator sees
// zoomed in, camera pixels as sharp squares, and one-line errors for a zoom or pan out of range.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "common/CommandRun.h"
#include "common/TempFolder.h"
#include "landsite/io/ImageCodec.h"

namespace {

using landsite::test::CommandRun;
using landsite::test::landsite;

const std::string kScene = std::string(LANDSITE_SOURCE_DIR) + "/data/model-scene.ppm";

// Zoomed 8 times about the centre of a 320 x 240 picture of the 320 x 240 image, each camera pixel
// covers an 8 x 8 block of the picture (the image's left edge lands at 160 - 8 * 160, a multiple of
// 8), every pixel of it the same colour: no filtering smears one into the next.
TEST(RenderCommand, ZoomedInEachCameraPixelIsASharpSquare) {
    landsite::test::TempFolder folder;
    const std::filesystem::path out = folder / "zoom.png";
    const CommandRun run = landsite("render " + kScene + " --zoom 8 --pan 0.1,0.1 --tint 0 --no-legend -o " + out.string());
    ASSERT_EQ(run.status, 0) << run.out;
    const landsite::DecodedImage png = landsite::decodeImageFile(out);
    ASSERT_EQ(png.width, 320);
    ASSERT_EQ(png.height, 240);
    auto at = [&](int x, int y, int c) {
        return static_cast<int>(png.bytes[(static_cast<std::size_t>(y) * png.width + x) * png.channels + c]);
    };
    // The pan moves the image by 0.1 of the fitted image: 32 and 24 pixels, multiples of 8.
    int blocks = 0, uneven = 0, distinct_neighbours = 0;
    for (int by = 0; by + 8 <= png.height; by += 8)
        for (int bx = 0; bx + 8 <= png.width; bx += 8) {
            ++blocks;
            bool same = true;
            for (int y = by; y < by + 8 && same; ++y)
                for (int x = bx; x < bx + 8 && same; ++x)
                    for (int c = 0; c < 3; ++c) same = same && at(x, y, c) == at(bx, by, c);
            uneven += !same;
            if (bx > 0 && at(bx, by, 1) != at(bx - 1, by, 1)) ++distinct_neighbours;
        }
    EXPECT_EQ(blocks, 40 * 30);
    EXPECT_EQ(uneven, 0);
    EXPECT_GT(distinct_neighbours, blocks / 4) << "the photo's texture shows, block by block";
}

TEST(RenderCommand, AZoomOrPanOutOfRangeIsRefusedOnOneLine) {
    landsite::test::TempFolder folder;
    const std::string out = (folder / "r.png").string();
    for (const char* args : {"--zoom 40", "--zoom 0.5", "--zoom 2 --pan 3,0", "--pan 0.1", "--pan a,b"}) {
        const CommandRun run = landsite("render " + kScene + " " + args + " -o " + out);
        EXPECT_EQ(run.status, 1) << args << "\n" << run.out;
        EXPECT_EQ(run.out.rfind("landsite: error: --", 0), 0u) << args << "\n" << run.out;
        EXPECT_EQ(run.out.find('\n'), run.out.size() - 1) << args << "\n" << run.out;
        EXPECT_FALSE(std::filesystem::exists(out)) << args;
    }
}


// The benchmark's two figures a frame: the drawing, and the drawing with the multisampled picture
// resolved, which is what a window's frame must also do (scripts/bench-window.sh compares both).
TEST(RenderCommand, BenchPrintsTheDrawnAndTheResolvedFrame) {
    landsite::test::TempFolder folder;
    const CommandRun run = landsite("render " + kScene + " --bench 3 -o " + (folder / "b.png").string());
    ASSERT_EQ(run.status, 0) << run.out;
    double drawn = -1, worst = -1, resolved = -1;
    const std::size_t at = run.out.find("on ");
    ASSERT_NE(at, std::string::npos) << run.out;
    const std::size_t colon = run.out.find(": mean ", at);
    ASSERT_NE(colon, std::string::npos) << run.out;
    ASSERT_EQ(std::sscanf(run.out.c_str() + colon, ": mean %lf ms, max %lf ms; resolved: mean %lf ms", &drawn, &worst,
                          &resolved),
              3)
        << run.out;
    EXPECT_EQ(run.out.rfind("3 frames of 320x240, 2d view", 0), 0u) << run.out;
    EXPECT_GT(drawn, 0.0);
    EXPECT_GE(worst, drawn);
    EXPECT_GE(resolved, drawn) << "the resolve comes after the drawing, in the same frame";
    EXPECT_TRUE(std::filesystem::exists(folder / "b.png"));
}

}  // namespace

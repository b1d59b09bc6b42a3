#include "landsite/analysis/GroundMemory.h"

#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

// A hand-made ground map: width x height pixels of `resolution` metres, pixel (0, 0)'s centre at
// `origin`, every pixel in `state`, each its own cell.
GroundMap makeMap(int width, int height, double resolution, Eigen::Vector2d origin, GroundState state) {
    GroundMap map;
    map.resolution_m = resolution;
    map.origin = origin;
    map.resize(width, height);
    std::fill(map.state.begin(), map.state.end(), state);
    for (std::size_t i = 0; i < map.size(); ++i) map.cell[i] = static_cast<std::int32_t>(i);
    computeClearances(map);
    return map;
}

// The memory's pixel over ground point g (first frame's coordinates).
std::size_t memoryPixel(const GroundMemory& memory, Eigen::Vector2d g) {
    const std::ptrdiff_t i = memory.fused().indexAt(g);
    EXPECT_GE(i, 0) << g.transpose();
    return static_cast<std::size_t>(i);
}

GroundState stateAt(const GroundMemory& memory, Eigen::Vector2d g) { return memory.fused().state[memoryPixel(memory, g)]; }
float beliefAt(const GroundMemory& memory, Eigen::Vector2d g) { return memory.safeBelief()[memoryPixel(memory, g)]; }

const GroundMap kSafe = makeMap(10, 10, 0.1, {0, 0}, GroundState::Safe);
const GroundMap kUnsafe = makeMap(10, 10, 0.1, {0, 0}, GroundState::Unsafe);
const GroundMap kUnknown = makeMap(10, 10, 0.1, {0, 0}, GroundState::Unknown);
const Eigen::Vector2d kMiddle(0.45, 0.45);

TEST(MemoryOptions, CheckNamesTheFlag) {
    EXPECT_NO_THROW(MemoryOptions{}.check());
    EXPECT_NO_THROW((MemoryOptions{0.0, 1.0}.check()));
    for (double decay : {1.0, -0.1, std::nan("")}) {
        try {
            MemoryOptions{decay, 0.5}.check();
            ADD_FAILURE() << decay;
        } catch (const OptionsError& e) {
            EXPECT_NE(std::string(e.what()).find("--memory-decay"), std::string::npos) << e.what();
        }
    }
    for (double threshold : {0.0, 1.5}) {
        try {
            MemoryOptions{0.9, threshold}.check();
            ADD_FAILURE() << threshold;
        } catch (const OptionsError& e) {
            EXPECT_NE(std::string(e.what()).find("--memory-threshold"), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(GroundMemory(MemoryOptions{1.0, 0.5}), OptionsError);
}

TEST(GroundMemory, TheFirstJudgementSetsTheBelief) {
    GroundMemory safe, unsafe;
    safe.add(kSafe);
    unsafe.add(kUnsafe);
    EXPECT_EQ(safe.frames(), 1);
    EXPECT_FLOAT_EQ(beliefAt(safe, kMiddle), 1.0f);
    EXPECT_EQ(stateAt(safe, kMiddle), GroundState::Safe);
    EXPECT_FLOAT_EQ(beliefAt(unsafe, kMiddle), 0.0f);
    EXPECT_EQ(stateAt(unsafe, kMiddle), GroundState::Unsafe);
}

TEST(GroundMemory, SeenSafeThenUnsafeIsNinetyPercentSafe) {
    GroundMemory memory;  // decay 0.9, threshold 0.5
    memory.add(kSafe);
    memory.add(kUnsafe);
    EXPECT_NEAR(beliefAt(memory, kMiddle), 0.9, 1e-6);  // 0.9 * 1 + 0.1 * 0
    EXPECT_EQ(stateAt(memory, kMiddle), GroundState::Safe);
    // 0.9^6 = 0.531 is still safe; 0.9^7 = 0.478 is not.
    for (int k = 2; k <= 6; ++k) memory.add(kUnsafe);
    EXPECT_NEAR(beliefAt(memory, kMiddle), std::pow(0.9, 6), 1e-5);
    EXPECT_EQ(stateAt(memory, kMiddle), GroundState::Safe);
    memory.add(kUnsafe);
    EXPECT_NEAR(beliefAt(memory, kMiddle), std::pow(0.9, 7), 1e-5);
    EXPECT_EQ(stateAt(memory, kMiddle), GroundState::Unsafe);
    EXPECT_EQ(memory.frames(), 8);
}

TEST(GroundMemory, DecayAndThresholdAreTheOptions) {
    GroundMemory forgetful(MemoryOptions{0.5, 0.5});  // safe, unsafe: 0.5 * 1 + 0.5 * 0 = 0.5
    forgetful.add(kSafe);
    forgetful.add(kUnsafe);
    EXPECT_NEAR(beliefAt(forgetful, kMiddle), 0.5, 1e-6);
    EXPECT_EQ(stateAt(forgetful, kMiddle), GroundState::Safe);
    GroundMemory strict(MemoryOptions{0.9, 0.95});
    strict.add(kSafe);
    strict.add(kUnsafe);
    EXPECT_EQ(stateAt(strict, kMiddle), GroundState::Unsafe);
    GroundMemory none(MemoryOptions{0.0, 0.5});  // no memory: the newest frame alone
    none.add(kSafe);
    none.add(kUnsafe);
    EXPECT_EQ(stateAt(none, kMiddle), GroundState::Unsafe);
}

TEST(GroundMemory, UnknownGroundChangesNothingAndUnseenGroundStaysOutside) {
    GroundMemory memory;
    memory.add(kUnknown);
    EXPECT_EQ(stateAt(memory, kMiddle), GroundState::Unknown);
    memory.add(kSafe);
    memory.add(kUnsafe);
    for (int k = 0; k < 5; ++k) memory.add(kUnknown);
    EXPECT_NEAR(beliefAt(memory, kMiddle), 0.9, 1e-6);
    EXPECT_EQ(stateAt(memory, kMiddle), GroundState::Safe);
    // The margin round the first view was never seen.
    EXPECT_EQ(stateAt(memory, {-0.3, 0.45}), GroundState::Outside);
    EXPECT_EQ(stateAt(memory, {1.3, 1.3}), GroundState::Outside);
}

TEST(GroundMemory, TheFirstFrameFixesTheRasterWithHalfItsExtentOnEverySide) {
    GroundMemory memory;
    memory.add(makeMap(20, 11, 0.05, {-1.0, -0.5}, GroundState::Safe));
    const GroundMap& fused = memory.fused();
    EXPECT_DOUBLE_EQ(fused.resolution_m, 0.05);
    EXPECT_EQ(fused.width, 20 + 2 * 10);
    EXPECT_EQ(fused.height, 11 + 2 * 6);
    EXPECT_NEAR(fused.origin.x(), -1.0 - 10 * 0.05, 1e-12);
    EXPECT_NEAR(fused.origin.y(), -0.5 - 6 * 0.05, 1e-12);
    // The frame's pixels land on themselves.
    int safe = 0;
    for (std::size_t i = 0; i < fused.size(); ++i) safe += fused.state[i] == GroundState::Safe;
    EXPECT_EQ(safe, 20 * 11);
    EXPECT_EQ(fused.state[fused.index(10, 6)], GroundState::Safe);
    EXPECT_EQ(fused.state[fused.index(9, 6)], GroundState::Outside);
    EXPECT_EQ(fused.state[fused.index(29, 16)], GroundState::Safe);
    EXPECT_EQ(fused.state[fused.index(30, 16)], GroundState::Outside);
    // Clearances are computed: the view's edge bounds them.
    EXPECT_NEAR(fused.clearance_m[fused.index(10, 6)], 0.5 * 0.05, 1e-6);
}

TEST(GroundMemory, AnOffsetShiftsWhereAFrameLands) {
    GroundMemory memory;
    memory.add(kSafe);
    // The second camera's origin lies at (0.3, -0.2) in the first one's ground coordinates.
    GroundMap shifted = makeMap(10, 10, 0.1, {0, 0}, GroundState::Outside);
    shifted.state[shifted.index(4, 4)] = GroundState::Unsafe;  // its ground (0.4, 0.4)
    shifted.state[shifted.index(9, 9)] = GroundState::Safe;    // its ground (0.9, 0.9)
    memory.add(shifted, {0.3, -0.2});
    EXPECT_NEAR(beliefAt(memory, {0.7, 0.2}), 0.9, 1e-6);
    EXPECT_FLOAT_EQ(beliefAt(memory, {0.4, 0.4}), 1.0f);  // where the unsafe pixel would be unshifted
    // Beyond the first view, inside the memory's margin: seen now.
    EXPECT_EQ(stateAt(memory, {1.2, 0.7}), GroundState::Safe);
    // The cell layer names the second frame's cells, none where it does not see.
    EXPECT_EQ(memory.fused().cell[memoryPixel(memory, {0.7, 0.2})], static_cast<std::int32_t>(shifted.index(4, 4)));
    EXPECT_EQ(memory.fused().cell[memoryPixel(memory, {0.1, 0.1})], -1);
    // A frame off the memory's raster is dropped, and does not break it.
    memory.add(kUnsafe, {100.0, 100.0});
    memory.add(kUnsafe, {-1e12, 3e12});
    EXPECT_NEAR(beliefAt(memory, {0.7, 0.2}), 0.9, 1e-6);
    EXPECT_EQ(memory.frames(), 4);
    EXPECT_THROW(memory.add(kUnsafe, {std::nan(""), 0.0}), InputError);
}

TEST(GroundMemory, ObstructionsAreRememberedToo) {
    GroundMap obstructed = kUnsafe;
    std::fill(obstructed.obstruction.begin(), obstructed.obstruction.end(), 1);
    GroundMemory memory;
    memory.add(obstructed);
    memory.add(kSafe);  // 0.9 * 1 + 0.1 * 0: still an obstruction
    const GroundMap& fused = memory.fused();
    const std::size_t i = memoryPixel(memory, kMiddle);
    EXPECT_EQ(fused.obstruction[i], 1);
    EXPECT_FLOAT_EQ(fused.obstacle_distance_m[i], 0.0f);
    EXPECT_EQ(fused.obstruction[memoryPixel(memory, {-0.3, 0.45})], 0);  // never seen
}

TEST(GroundMemory, AFrameWithoutARasterAddsNothing) {
    GroundMemory memory;
    memory.add(GroundMap{});
    EXPECT_EQ(memory.frames(), 0);
    EXPECT_EQ(memory.fused().width, 0);
    memory.add(kSafe);
    memory.add(GroundMap{});
    EXPECT_EQ(memory.frames(), 1);
    memory.clear();
    EXPECT_EQ(memory.frames(), 0);
    EXPECT_EQ(memory.fused().width, 0);
    memory.add(kUnsafe);  // a fresh raster, a fresh belief
    EXPECT_FLOAT_EQ(beliefAt(memory, kMiddle), 0.0f);
}

// A patch of safe ground just large enough for the vehicle, in unsafe surroundings; one frame
// has a noisy unsafe blotch in its middle.
struct PatchScene {
    static constexpr double kResolution = 0.05;
    GroundMap clean = patch(false), noisy = patch(true);
    const Eigen::Vector2d centre{1.5, 1.5};

    static GroundMap patch(bool blotch) {
        GroundMap map = makeMap(60, 60, kResolution, {0.025, 0.025}, GroundState::Unsafe);
        for (int y = 16; y < 44; ++y)  // 1.4 x 1.4 m about (1.5, 1.5)
            for (int x = 16; x < 44; ++x) map.state[map.index(x, y)] = GroundState::Safe;
        if (blotch)
            for (int y = 28; y < 32; ++y)
                for (int x = 28; x < 32; ++x) map.state[map.index(x, y)] = GroundState::Unsafe;
        std::fill(map.cell.begin(), map.cell.end(), -1);
        computeClearances(map);
        return map;
    }
};

TEST(GroundMemory, OneNoisyFrameDoesNotRemoveASiteTheMemoryKeeps) {
    const PatchScene scene;
    const AnalysisOptions options;  // vehicle radius 0.5 m, margin 0.25 m
    const std::vector<LandingSite> clean_sites = findLandingSites(scene.clean, options);
    ASSERT_EQ(clean_sites.size(), 1u);
    EXPECT_LT((clean_sites[0].ground - scene.centre).norm(), 0.1);
    // Without memory the blotch leaves no room for the vehicle anywhere on the patch.
    EXPECT_TRUE(findLandingSites(scene.noisy, options).empty());

    GroundMemory memory;
    for (int k = 0; k < 4; ++k) memory.add(scene.clean);
    memory.add(scene.noisy);
    const std::vector<LandingSite> remembered = findLandingSites(memory.fused(), options);
    ASSERT_EQ(remembered.size(), 1u);
    EXPECT_LT((remembered[0].ground - scene.centre).norm(), 0.1);
    EXPECT_GE(remembered[0].clearance_m, options.vehicle_radius_m);

    // Evidence that persists wins: seven noisy frames in a row take the site away.
    for (int k = 0; k < 6; ++k) memory.add(scene.noisy);
    EXPECT_TRUE(findLandingSites(memory.fused(), options).empty());
}

TEST(GroundMemory, RememberedSitesAreInTheNewestFramesCoordinates) {
    const PatchScene scene;
    const AnalysisOptions options;
    GroundFrame level;
    level.valid = true;
    level.up = {0, 0, -1};
    level.offset = -2.0;
    level.origin = {0, 0, 2.0};
    level.axis_u = {1, 0, 0};
    level.axis_v = level.axis_u.cross(level.up);
    level.camera_height_m = 2.0;

    GroundMemory memory;
    EXPECT_TRUE(rememberedSites(memory, {}, level, Eigen::Vector2d::Zero(), options).empty());
    memory.add(scene.clean);
    // The second camera stands 0.4 m along u from the first: it sees the patch 0.4 m nearer its origin.
    const Eigen::Vector2d offset(0.4, 0.0);
    GroundMap moved = scene.noisy;
    moved.origin -= offset;
    memory.add(moved, offset);
    const std::vector<LandingSite> sites = rememberedSites(memory, {}, level, offset, options);
    ASSERT_EQ(sites.size(), 1u);
    EXPECT_LT((sites[0].ground - (scene.centre - offset)).norm(), 0.1);
    EXPECT_NEAR(sites[0].distance_m, sites[0].ground.norm(), 1e-9);
    // Without cells under it, the centre lies on the ground plane below it.
    EXPECT_EQ(sites[0].row, -1);
    EXPECT_NEAR(level.heightOf(sites[0].centroid), 0.0, 1e-9);
    EXPECT_LT((level.toGround(sites[0].centroid) - sites[0].ground).norm(), 1e-9);

    // The newest frame's cells: a 6 x 6 grid of 10-pixel cells, planes 0.1 m above the ground.
    // The site takes the cell under it in that frame, and stands on its plane.
    GroundMap gridded = moved;
    gridded.grid_cols = 6;
    for (int y = 0; y < gridded.height; ++y)
        for (int x = 0; x < gridded.width; ++x) gridded.cell[gridded.index(x, y)] = (y / 10) * 6 + x / 10;
    std::vector<CellResult> cells(36);
    for (int k = 0; k < 36; ++k) {
        cells[k].row = k / 6;
        cells[k].col = k % 6;
        cells[k].has_plane = true;
        cells[k].normal = level.up;
        cells[k].centroid = level.fromGround(Eigen::Vector2d::Zero(), 0.1);
    }
    memory.add(gridded, offset);
    const std::vector<LandingSite> placed = rememberedSites(memory, cells, level, offset, options);
    ASSERT_EQ(placed.size(), 1u);
    const std::ptrdiff_t under = gridded.indexAt(placed[0].ground);
    ASSERT_GE(under, 0);
    EXPECT_EQ(placed[0].row * 6 + placed[0].col, gridded.cell[under]);
    EXPECT_NEAR(level.heightOf(placed[0].centroid), 0.1, 1e-9);
}

}  // namespace
}  // namespace landsite

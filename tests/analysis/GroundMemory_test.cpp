// A descent's memory of elevation maps made by hand: how heights and their sigmas are fused, what a
// frame that disagrees, sees nothing or is elsewhere does, and the sites the fused map gives.
#include "landsite/analysis/GroundMemory.h"

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "HandMadeMaps.h"
#include "landsite/analysis/FootprintMap.h"
#include "landsite/core/Error.h"

namespace landsite {
namespace {

constexpr double kRes = 0.05;

// A 20 x 20 map of level ground at `height`, its means' sigma `sigma` (4 points a cell).
ElevationMap level(double height, double sigma) {
    ElevationMap m = makeMap(20, 20, kRes, [&](double, double) { return height; }, 2 * sigma, 4);
    return m;
}

// The memory's cell over ground point g (first frame's coordinates).
std::size_t memoryCell(const GroundMemory& memory, Vector2d g) {
    const std::ptrdiff_t i = memory.fused().indexAt(g);
    EXPECT_GE(i, 0) << g.transpose();
    return static_cast<std::size_t>(i);
}

float meanAt(const GroundMemory& memory, Vector2d g) { return memory.fused().mean_m[memoryCell(memory, g)]; }
float sigmaAt(const GroundMemory& memory, Vector2d g) { return memory.fused().mean_sigma_m[memoryCell(memory, g)]; }

const Vector2d kMiddle(0.0, 0.0);  // makeMap centres its maps on the origin

TEST(MemoryOptions, CheckNamesTheFlag) {
    EXPECT_NO_THROW(MemoryOptions{}.check());
    EXPECT_NO_THROW(MemoryOptions{0.0}.check());
    for (double decay : {1.0, -0.1, std::nan("")}) {
        try {
            MemoryOptions{decay}.check();
            ADD_FAILURE() << decay;
        } catch (const OptionsError& e) {
            EXPECT_NE(std::string(e.what()).find("--memory-decay"), std::string::npos) << e.what();
        }
    }
}

TEST(GroundMemory, TheFirstFrameFixesTheMapWithHalfItsExtentOnEverySide) {
    GroundMemory memory;
    const ElevationMap frame = level(0.02, 0.01);
    memory.add(frame);
    const ElevationMap& fused = memory.fused();
    EXPECT_EQ(memory.frames(), 1);
    EXPECT_EQ(fused.width, 40);
    EXPECT_EQ(fused.height, 40);
    EXPECT_DOUBLE_EQ(fused.resolution_m, kRes);
    EXPECT_NEAR((fused.origin - (frame.origin - 10 * kRes * Vector2d::Ones())).norm(), 0.0, 1e-12);
    EXPECT_FALSE(fused.camera.valid);
    // The first frame is taken as it is; beyond it nothing is known.
    EXPECT_FLOAT_EQ(meanAt(memory, kMiddle), 0.02f);
    EXPECT_FLOAT_EQ(sigmaAt(memory, kMiddle), 0.01f);
    EXPECT_EQ(memory.frameCounts()[memoryCell(memory, kMiddle)], 1);
    EXPECT_FALSE(fused.known(memoryCell(memory, Vector2d(0.8, 0.8))));
}

TEST(GroundMemory, FramesThatAgreeAreFusedByTheirInverseVariance) {
    GroundMemory memory;  // decay 0.9
    memory.add(level(0.00, 0.02));
    memory.add(level(0.03, 0.01));  // 0.03 apart: within 3 sigma of the difference (0.067)
    // w_old = 0.9 / 0.02^2 = 2250, w_new = 1 / 0.01^2 = 10000
    EXPECT_NEAR(meanAt(memory, kMiddle), 0.03 * 10000 / 12250, 1e-6);
    EXPECT_NEAR(sigmaAt(memory, kMiddle), 1 / std::sqrt(12250.0), 1e-6);
    EXPECT_EQ(memory.frameCounts()[memoryCell(memory, kMiddle)], 2);
    // The column's extremes are the newest frame's.
    EXPECT_FLOAT_EQ(memory.fused().max_m[memoryCell(memory, kMiddle)], level(0.03, 0.01).max_m[0]);

    GroundMemory newest(MemoryOptions{0.0});  // no memory: the newest frame where it sees
    newest.add(level(0.00, 0.02));
    newest.add(level(0.03, 0.01));
    EXPECT_FLOAT_EQ(meanAt(newest, kMiddle), 0.03f);
    EXPECT_FLOAT_EQ(sigmaAt(newest, kMiddle), 0.01f);
}

TEST(GroundMemory, SigmasShrinkAsAgreeingFramesComeIn) {
    GroundMemory memory;
    double information = 0;
    for (int k = 0; k < 30; ++k) {
        memory.add(level(0.0, 0.02));
        information = 0.9 * information + 1 / (0.02 * 0.02);
    }
    EXPECT_NEAR(sigmaAt(memory, kMiddle), 1 / std::sqrt(information), 1e-6);
    // Decay bounds what the memory can learn: at most 1 / (1 - 0.9) = 10 frames' worth.
    EXPECT_GT(sigmaAt(memory, kMiddle), 0.02 / std::sqrt(10.0));
    EXPECT_LT(sigmaAt(memory, kMiddle), 0.02 / std::sqrt(9.0));
}

TEST(GroundMemory, AThingThatAppearsIsInTheWayAtOnce) {
    GroundMemory memory;
    for (int k = 0; k < 5; ++k) memory.add(level(0.0, 0.01));
    ElevationMap box = level(0.0, 0.01);
    const std::size_t k = box.indexAt(kMiddle);
    box.mean_m[k] = 0.25f;  // a box 0.25 m high in one cell
    box.max_m[k] = 0.27f;
    memory.add(box);
    EXPECT_FLOAT_EQ(meanAt(memory, kMiddle), 0.25f);
    EXPECT_FLOAT_EQ(sigmaAt(memory, kMiddle), 0.01f);
    EXPECT_EQ(memory.frameCounts()[memoryCell(memory, kMiddle)], 1);
    // Its neighbours agreed and kept their memory.
    EXPECT_EQ(memory.frameCounts()[memoryCell(memory, kMiddle + Vector2d(kRes, 0))], 6);
}

TEST(GroundMemory, UnknownCutAndFilledCellsChangeNothingTheMemoryKnows) {
    GroundMemory memory;
    memory.add(level(0.0, 0.01));
    ElevationMap frame = level(0.5, 0.01);  // would disagree everywhere it counts
    const Vector2d unseen(-0.2, 0.0), cut(0.2, 0.0), guessed(0.0, 0.2);
    frame.count[frame.indexAt(unseen)] = 0;
    frame.in_view[frame.indexAt(cut)] = 0;
    frame.count[frame.indexAt(guessed)] = 0;
    frame.filled[frame.indexAt(guessed)] = 1;
    memory.add(frame);
    for (const Vector2d& g : {unseen, cut, guessed}) EXPECT_FLOAT_EQ(meanAt(memory, g), 0.0f) << g.transpose();
    EXPECT_FLOAT_EQ(meanAt(memory, kMiddle), 0.5f);

    // A filled gap stands in where the memory knows nothing.
    GroundMemory fresh;
    fresh.add(frame);
    const std::size_t i = memoryCell(fresh, guessed);
    EXPECT_TRUE(fresh.fused().filled[i]);
    EXPECT_FLOAT_EQ(fresh.fused().mean_m[i], 0.5f);
    EXPECT_FALSE(fresh.fused().known(memoryCell(fresh, unseen)));
    EXPECT_FALSE(fresh.fused().known(memoryCell(fresh, cut)));
}

TEST(GroundMemory, AnOffsetShiftsWhereAFrameLands) {
    GroundMemory memory;
    memory.add(level(0.0, 0.01));
    // The second camera stands 0.25 m along u from the first: its ground u = 0 is the first's 0.25.
    const Vector2d offset(0.25, 0.0);
    ElevationMap frame = level(0.0, 0.01);
    frame.mean_m[frame.indexAt(Vector2d(0.3, 0.0))] = 0.5f;
    memory.add(frame, offset);
    EXPECT_FLOAT_EQ(meanAt(memory, Vector2d(0.55, 0.0)), 0.5f);
    EXPECT_NEAR(meanAt(memory, Vector2d(0.3, 0.0)), 0.0f, 1e-6);
    // Ground the first frame never saw, seen by the second.
    EXPECT_TRUE(memory.fused().known(memoryCell(memory, Vector2d(0.7, 0.0))));
    EXPECT_EQ(memory.frameCounts()[memoryCell(memory, Vector2d(0.7, 0.0))], 1);
}

TEST(GroundMemory, BadFramesAreRefusedOrAddNothing) {
    GroundMemory memory;
    memory.add(ElevationMap{});
    EXPECT_EQ(memory.frames(), 0);
    EXPECT_EQ(memory.fused().width, 0);
    memory.add(level(0.0, 0.01));
    memory.add(ElevationMap{});
    EXPECT_EQ(memory.frames(), 1);
    EXPECT_THROW(memory.add(level(0.0, 0.01), Vector2d(std::nan(""), 0)), InputError);
    ElevationMap coarser = makeMap(20, 20, 0.1, [](double, double) { return 0.0; });
    EXPECT_THROW(memory.add(coarser), InputError);
    memory.clear();
    EXPECT_EQ(memory.frames(), 0);
    EXPECT_EQ(memory.fused().width, 0);
    memory.add(coarser);  // a fresh map
    EXPECT_DOUBLE_EQ(memory.fused().resolution_m, 0.1);
}

// Level ground where stereo failed in places: 2 x 2 cells with no point every 12 cells each way,
// the pattern placed anew in each frame, so that no disc of the vehicle's radius is wholly seen
// in any one frame.
ElevationMap frameWithHoles(unsigned seed) {
    std::mt19937 rng(seed);
    ElevationMap m = makeMap(60, 60, kRes, [](double, double) { return 0.0; }, 0.02, 20, &rng);
    std::uniform_int_distribution<int> phase(0, 11);
    const int x0 = phase(rng), y0 = phase(rng);
    for (int y = y0; y < m.height; y += 12)
        for (int x = x0; x < m.width; x += 12)
            for (int dy = 0; dy < 2; ++dy)
                for (int dx = 0; dx < 2; ++dx)
                    if (x + dx < m.width && y + dy < m.height) m.count[m.index(x + dx, y + dy)] = 0;
    return m;
}

TEST(GroundMemory, FramesWithHolesTogetherGiveASiteNoneOfThemGivesAlone) {
    const AnalysisOptions options = vehicle();
    GroundFrame ground;  // sites only need heights here, not a camera
    std::vector<LandingSite> sites;
    for (unsigned seed = 1; seed <= 6; ++seed) {
        const ElevationMap frame = frameWithHoles(seed);
        findMapSites(frame, evaluateFootprints(frame, options), ground, options, sites);
        EXPECT_TRUE(sites.empty()) << seed;
    }
    GroundMemory memory;
    for (unsigned seed = 1; seed <= 6; ++seed) memory.add(frameWithHoles(seed));
    findMapSites(memory.fused(), evaluateFootprints(memory.fused(), options), ground, options, sites);
    ASSERT_FALSE(sites.empty());
    EXPECT_GE(sites.front().p_safe, options.confidence);
    EXPECT_DOUBLE_EQ(sites.front().unknown_share, 0.0);
    EXPECT_LT(sites.front().ground.norm(), 1.0);

    // A box 0.3 m high appears under the best site: the next frame takes the site away.
    ElevationMap with_box = frameWithHoles(7);
    const Vector2d at = sites.front().ground;
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            const std::ptrdiff_t k = with_box.indexAt(at + kRes * Vector2d(dx, dy));
            ASSERT_GE(k, 0);
            with_box.count[k] = 20;
            with_box.mean_m[k] += 0.3f;
            with_box.second_m[k] += 0.3f;
            with_box.max_m[k] += 0.3f;
        }
    memory.add(with_box);
    const FootprintMap after = evaluateFootprints(memory.fused(), options);
    EXPECT_TRUE(after.reasons[static_cast<std::size_t>(memory.fused().indexAt(at))] & kMapObstruction);
    findMapSites(memory.fused(), after, ground, options, sites);
    for (const LandingSite& site : sites)
        EXPECT_GE((site.ground - at).norm(), options.vehicle_radius_m + options.margin_m) << site.ground.transpose();
}

TEST(GroundMemory, RememberedSitesAreInTheNewestFramesCoordinates) {
    GridAnalysis frame;
    frame.options = vehicle();
    frame.ground.valid = true;
    frame.ground.up = {0, 0, -1};
    frame.ground.offset = -2.0;
    frame.ground.origin = {0, 0, 2.0};
    frame.ground.axis_u = {1, 0, 0};
    frame.ground.axis_v = frame.ground.axis_u.cross(frame.ground.up);
    frame.ground.camera_height_m = 2.0;

    GroundMemory memory;
    EXPECT_TRUE(rememberedSites(memory, frame, Vector2d::Zero()).empty());
    const ElevationMap quiet = makeMap(60, 60, kRes, [](double, double) { return 0.0; }, 0.01, 20);
    memory.add(quiet);
    const std::vector<LandingSite> first = rememberedSites(memory, frame, Vector2d::Zero());
    ASSERT_FALSE(first.empty());
    // From a camera 0.4 m along u, the same site lies 0.4 m nearer its origin.
    const Vector2d offset(0.4, 0.0);
    const std::vector<LandingSite> moved = rememberedSites(memory, frame, offset);
    ASSERT_EQ(moved.size(), first.size());
    // The ranking weighs the distance from the camera, so the order may change but not the places
    // the footprint allows: each is a clear, confident position of the memory's map.
    const FootprintMap footprints = evaluateFootprints(memory.fused(), frame.options);
    for (const LandingSite& site : moved) {
        const std::ptrdiff_t k = memory.fused().indexAt(site.ground + offset);
        ASSERT_GE(k, 0);
        EXPECT_GE(footprints.p_safe[k], frame.options.confidence);
        EXPECT_GE(footprints.clearance_m[k], frame.options.vehicle_radius_m);
        EXPECT_NEAR(footprints.clearance_m[k], site.clearance_m, 1e-6);
    }
    EXPECT_NEAR(moved.front().distance_m, moved.front().ground.norm(), 1e-9);
    // Without a camera no cell of the frame sees it; it stands on the ground at its plane's height.
    EXPECT_EQ(moved.front().row, -1);
    EXPECT_NEAR(frame.ground.heightOf(moved.front().centroid), 0.0, 1e-3);

    // The thesis's criteria have no elevation map, so no remembered site.
    frame.options.criteria = Criteria::Thesis;
    EXPECT_TRUE(rememberedSites(memory, frame, Vector2d::Zero()).empty());
}

}  // namespace
}  // namespace landsite

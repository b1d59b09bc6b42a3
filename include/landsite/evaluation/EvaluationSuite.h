#pragma once
// The scenes `landsite evaluate` scores landsite on: synth's presets over seeds, heights, pallet
// tilts, sloped ground and a steeply tilted camera, and (optionally) the sim rig's stereo pairs
// through the stereo pipeline. Each case is reproducible from its spec alone.
#include <cstdint>
#include <string>
#include <vector>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/core/Scene.h"
#include "landsite/stereo/StereoPipeline.h"
#include "landsite/synth/GroundTruth.h"
#include "landsite/synth/SynthSpec.h"

namespace landsite {

enum class SuiteFamily {
    Obstacles,     // synth's obstacle field, once per height
    Pallet,        // the pallet at Table 7's tilts in turn, placed and turned by the seed
    Holes,         // level grass with regions of no points
    SlopedGround,  // grass sloping at 12 degrees (landable) and at 32 (too steep everywhere)
    TiltedCamera,  // level grass seen by a camera tilted 35 or 57 degrees off straight down
    SimRig,        // the sim rig's two views (pallet, barrels, debris) through the stereo pipeline
    WideBaseline,  // the obstacle field from 6, 10 and 15 m by a camera with B 0.30 m, f 1000 px, depth to 20 m
    Overhang,      // a table and a footbridge over grass, seen 35 to 55 degrees off straight down
    Road,          // a road with kerbs and cars ahead of a forward-looking camera (B 0.54 m, depth to 20 m)
};
const char* toString(SuiteFamily family);
SuiteFamily parseSuiteFamily(const std::string& text);  // the names above, lower case: "obstacles",
                                                        // "pallet", "holes", "sloped", "tilted", "sim",
                                                        // "wide", "overhang", "road"
std::vector<SuiteFamily> allSuiteFamilies();

// The thesis's Table 7 (degrees): the pallet's true tilts as the table prints them (its Figure 44
// and the user study's tables give image A as 15.89, the table 15.81), and the point cloud
// viewer's estimates beside them.
inline constexpr double kTable7Tilts[] = {0.0, 4.10, 13.07, 15.81, 21.29, 26.52};
inline constexpr double kTable7ViewerEstimates[] = {1.51, 4.13, 12.89, 15.26, 21.51, 26.53};

struct SuiteCase {
    std::string name;  // "obstacles h2.44 s1", unique within a suite
    SuiteFamily family = SuiteFamily::Obstacles;
    SynthSpec spec;    // the sim rig takes its height, seed and pallet tilt from here
    // The synth scene's ground tilt is the camera's: the true vertical is the ground's normal, so
    // that the ground is level and the camera looks ground_tilt_deg off straight down.
    bool camera_tilted = false;
};

struct SuiteOptions {
    int seeds = 10;
    std::uint64_t first_seed = 1;
    std::vector<SuiteFamily> families{SuiteFamily::Obstacles, SuiteFamily::Pallet, SuiteFamily::Holes,
                                      SuiteFamily::SlopedGround, SuiteFamily::TiltedCamera};
    std::vector<double> heights{2.44, 3.2, 4.0};  // camera heights, metres; cycled by the seed
    void check() const;  // throws OptionsError naming the flag (--seeds, --scenes, --heights)
};

// The cases, family by family, seed by seed: per seed one obstacle field per height, one pallet,
// one holes scene, two sloped grounds, one tilted camera, one sim-rig frame, three wide-baseline
// obstacle fields (kWideBaselineHeights), one overhang, one road.
inline constexpr double kWideBaselineHeights[] = {6.0, 10.0, 15.0};
std::vector<SuiteCase> makeSuite(const SuiteOptions& options);

struct CaseScene {
    Scene scene;
    GroundTruth truth;
};

// Makes a case's scene: synth's, or the sim rig's views matched with `stereo` (the rig's own ideal
// calibration). For a tilted camera the truth's vertical is turned to the ground's normal.
CaseScene makeCaseScene(const SuiteCase& c, const StereoOptions& stereo = {});

// The analysis options for one case: `base` with `criteria` and the scene's true vertical (an
// IMU's) unless the vertical is to be estimated (up_auto). The sim rig's scenes come through a
// matcher, whose disparity noise the map's model takes unless base asks for more.
AnalysisOptions caseAnalysisOptions(const AnalysisOptions& base, Criteria criteria, const GroundTruth& truth,
                                    const SuiteCase& c, const StereoOptions& stereo);

}  // namespace landsite

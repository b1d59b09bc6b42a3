#include "landsite/evaluation/EvaluationSuite.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "landsite/capture/SimRigFrameSource.h"
#include "landsite/core/Error.h"
#include "landsite/evaluation/RigTruth.h"
#include "landsite/stereo/DisparityMatcher.h"
#include "landsite/synth/SyntheticScene.h"

namespace landsite {
namespace {

struct FamilyName {
    SuiteFamily family;
    const char* name;
};
constexpr FamilyName kFamilyNames[] = {
    {SuiteFamily::Obstacles, "obstacles"}, {SuiteFamily::Pallet, "pallet"},  {SuiteFamily::Holes, "holes"},
    {SuiteFamily::SlopedGround, "sloped"}, {SuiteFamily::TiltedCamera, "tilted"}, {SuiteFamily::SimRig, "sim"},
    {SuiteFamily::WideBaseline, "wide"},   {SuiteFamily::Overhang, "overhang"},   {SuiteFamily::Road, "road"},
};

// Pallet places, metres on the ground from the point below the camera: below it, and off toward
// each quarter of a 2.44 m view (3.2 x 2.4 m), the whole pallet still in view.
constexpr double kPalletPlaces[][2] = {{0.0, 0.0}, {0.55, -0.3}, {-0.6, 0.35}, {0.35, 0.4}, {-0.4, -0.35}};

std::string caseName(const char* family, const std::string& detail, double height, std::uint64_t seed) {
    char text[96];
    std::snprintf(text, sizeof text, "%s%s h%.2f s%llu", family, detail.c_str(), height,
                  static_cast<unsigned long long>(seed));
    return text;
}

std::string degreesText(double deg) {
    char text[32];
    std::snprintf(text, sizeof text, " %gdeg", deg);
    return text;
}

}  // namespace

const char* toString(SuiteFamily family) {
    for (const FamilyName& f : kFamilyNames)
        if (f.family == family) return f.name;
    return "?";
}

SuiteFamily parseSuiteFamily(const std::string& text) {
    for (const FamilyName& f : kFamilyNames)
        if (text == f.name) return f.family;
    throw OptionsError("--scenes: unknown scene family '" + text +
                       "'; expected obstacles, pallet, holes, sloped, tilted, sim, wide, overhang, road or all");
}

std::vector<SuiteFamily> allSuiteFamilies() {
    std::vector<SuiteFamily> out;
    for (const FamilyName& f : kFamilyNames) out.push_back(f.family);
    return out;
}

void SuiteOptions::check() const {
    if (seeds < 1 || seeds > 100000) throw OptionsError("--seeds must be 1 to 100000");
    if (families.empty()) throw OptionsError("--scenes: no scene family given");
    if (heights.empty()) throw OptionsError("--heights: no height given");
    for (const double h : heights)
        if (!(h >= 0.5 && h <= 4.5))
            throw OptionsError("--heights: each height must be 0.5 to 4.5 m (the 5 m depth limit must leave ground in view)");
}

std::vector<SuiteCase> makeSuite(const SuiteOptions& o) {
    o.check();
    std::vector<SuiteCase> cases;
    const std::size_t heights = o.heights.size();
    for (const SuiteFamily family : o.families)
        for (int s = 0; s < o.seeds; ++s) {
            const std::uint64_t seed = o.first_seed + static_cast<std::uint64_t>(s);
            const std::size_t k = static_cast<std::size_t>(s);
            SuiteCase c;
            c.family = family;
            c.spec.seed = seed;
            c.spec.timestamp = static_cast<std::int64_t>(seed);
            const char* name = toString(family);
            switch (family) {
            case SuiteFamily::Obstacles:
                c.spec.scene = SynthSceneKind::Obstacles;
                for (const double h : o.heights) {
                    c.spec.camera_height_m = h;
                    c.name = caseName(name, "", h, seed);
                    cases.push_back(c);
                }
                continue;
            case SuiteFamily::Pallet:
            case SuiteFamily::SimRig: {
                // The sim rig's pallet goes through the tilts three steps out of phase with synth's.
                const std::size_t tilt = (k + (family == SuiteFamily::SimRig ? 3 : 0)) % std::size(kTable7Tilts);
                c.spec.scene = SynthSceneKind::Pallet;
                c.spec.tilt_deg = kTable7Tilts[tilt];
                c.spec.camera_height_m = o.heights[k % heights];
                if (family == SuiteFamily::Pallet) {
                    const auto& place = kPalletPlaces[k % std::size(kPalletPlaces)];
                    c.spec.pallet_x_m = place[0];
                    c.spec.pallet_y_m = place[1];
                    c.spec.pallet_yaw_deg = std::fmod(37.0 * static_cast<double>(k), 180.0);
                }
                c.name = caseName(name, degreesText(c.spec.tilt_deg), c.spec.camera_height_m, seed);
                break;
            }
            case SuiteFamily::Holes:
                c.spec.scene = SynthSceneKind::Holes;
                c.spec.camera_height_m = o.heights[(k + 1) % heights];
                c.name = caseName(name, "", c.spec.camera_height_m, seed);
                break;
            case SuiteFamily::SlopedGround:
                c.spec.scene = SynthSceneKind::Holes;
                c.spec.camera_height_m = o.heights[k % heights];
                c.spec.ground_tilt_axis_deg = std::fmod(45.0 * static_cast<double>(k), 180.0);
                for (const double tilt : {12.0, 32.0}) {
                    c.spec.ground_tilt_deg = tilt;
                    c.name = caseName(name, degreesText(tilt), c.spec.camera_height_m, seed);
                    cases.push_back(c);
                }
                continue;
            case SuiteFamily::WideBaseline:
                c.spec.scene = SynthSceneKind::Obstacles;
                c.spec.baseline_m = 0.30;
                c.spec.focal_px = 1000.0;
                c.spec.max_depth_m = 20.0;
                for (const double h : kWideBaselineHeights) {
                    c.spec.camera_height_m = h;
                    c.name = caseName(name, "", h, seed);
                    cases.push_back(c);
                }
                continue;
            case SuiteFamily::Overhang:
                c.spec.scene = SynthSceneKind::Overhang;
                c.spec.camera_height_m = o.heights[k % heights];
                c.spec.camera_pitch_deg = 35.0 + 10.0 * static_cast<double>(k % 3);
                c.spec.max_depth_m = 10.0;
                c.name = caseName(name, degreesText(c.spec.camera_pitch_deg), c.spec.camera_height_m, seed);
                break;
            case SuiteFamily::Road:
                c.spec.scene = SynthSceneKind::Road;
                c.spec.camera_height_m = 1.4 + 0.2 * static_cast<double>(k % 3);
                c.spec.camera_pitch_deg = 78.0 + 3.0 * static_cast<double>(k % 3);
                c.spec.baseline_m = 0.54;
                c.spec.max_depth_m = 20.0;
                c.name = caseName(name, degreesText(c.spec.camera_pitch_deg), c.spec.camera_height_m, seed);
                break;
            case SuiteFamily::TiltedCamera:
                c.spec.scene = SynthSceneKind::Holes;
                c.spec.camera_height_m = o.heights[k % heights];
                c.spec.ground_tilt_deg = k % 2 == 0 ? 57.0 : 35.0;
                c.spec.ground_tilt_axis_deg = k % 4 < 2 ? 90.0 : 0.0;  // looking along y, or along x
                c.camera_tilted = true;
                c.name = caseName(name, degreesText(c.spec.ground_tilt_deg), c.spec.camera_height_m, seed);
                break;
            }
            cases.push_back(c);
        }
    return cases;
}

CaseScene makeCaseScene(const SuiteCase& c, const StereoOptions& stereo) {
    CaseScene out;
    if (c.family != SuiteFamily::SimRig) {
        SyntheticScene s = makeScene(c.spec);
        out.scene = std::move(s.scene);
        out.truth = std::move(s.truth);
        if (c.camera_tilted) out.truth.up = out.truth.ground_normal;
        return out;
    }
    SimRigOptions rig;
    rig.heights = {c.spec.camera_height_m};
    rig.tilt_deg = c.spec.tilt_deg;
    rig.seed = c.spec.seed;
    SimRigFrameSource source(rig);
    const std::optional<StereoFrame> frame = source.next();
    if (!frame) throw InputError(c.name + ": the sim rig gave no frame");
    const StereoPipeline pipeline(*source.calibration(), stereo);
    out.scene = pipeline.process(frame->left, frame->right, c.spec.timestamp).scene;
    out.truth = groundTruthOfRig(source.truth(), rig.tilt_deg, stereo.max_depth);
    return out;
}

AnalysisOptions caseAnalysisOptions(const AnalysisOptions& base, Criteria criteria, const GroundTruth& truth,
                                    const SuiteCase& c, const StereoOptions& stereo) {
    AnalysisOptions o = base;
    o.criteria = criteria;
    if (c.family == SuiteFamily::SimRig)
        o.disparity_noise_px = std::max(o.disparity_noise_px, disparityNoisePx(stereo.matcher.kind));
    if (!o.up_auto) o.up = truth.up;
    o.check();
    return o;
}

}  // namespace landsite

#include "landsite/synth/SyntheticScene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "landsite/synth/SceneCaster.h"
#include "landsite/synth/SceneLayout.h"
#include "landsite/synth/SurfaceTexture.h"
#include "SynthRandom.h"
#include "landsite/core/Error.h"
#include "landsite/core/RasterDisc.h"

namespace landsite {
namespace {

using synth::RandomStream;
using synth::SceneLayout;
using synth::SynthRandom;

constexpr int kBaseWidth = 640;
constexpr int kBaseHeight = 480;

StereoCamera cameraFor(const SynthSpec& spec, int width, int height) {
    StereoCamera camera = StereoCamera::bumblebee2(width, height);
    if (spec.focal_px > 0) camera.focal_px = spec.focal_px;
    camera.baseline_m = spec.baseline_m;
    return camera;
}

// A pixel that stereo would give a point for, before the random dropout.
struct Candidate {
    std::uint32_t pixel;
    Eigen::Vector3f xyz;
    std::int32_t d;
};

struct Rendering {
    GroundTruth truth;
    Image image;
    std::vector<Candidate> candidates;
};

// The textureless blobs: the lowest `fraction` of a smooth noise field over the image, so that
// the share is exact whatever the seed.
std::vector<bool> lowTextureMask(const SynthSpec& spec, int width, int height) {
    const std::size_t n = static_cast<std::size_t>(width) * height;
    std::vector<bool> mask(n, false);
    if (spec.low_texture_fraction <= 0.0) return mask;
    const synth::ValueNoise field(spec.seed ^ 0x10fe7e37u);
    std::vector<float> value(n);
    const double scale = 7.0 / width;  // blobs about a seventh of the image across
    for (int i = 0; i < height; ++i)
        for (int j = 0; j < width; ++j)
            value[static_cast<std::size_t>(i) * width + j] =
                static_cast<float>(field.fractal(j * scale, i * scale, 0, 3));
    std::vector<float> sorted = value;
    const std::size_t k = static_cast<std::size_t>(std::llround(spec.low_texture_fraction * n));
    if (k == 0) return mask;
    std::nth_element(sorted.begin(), sorted.begin() + (k - 1), sorted.end());
    const float threshold = sorted[k - 1];
    for (std::size_t p = 0; p < n; ++p) mask[p] = value[p] <= threshold;
    return mask;
}

std::vector<bool> holeMask(const std::vector<HoleRegion>& holes, int width, int height) {
    std::vector<bool> mask(static_cast<std::size_t>(width) * height, false);
    for (const HoleRegion& h : holes)
        forEachPixelInDisc({h.u * width, h.v * height}, h.radius * width, [&](int j, int i) {
            if (i >= 0 && i < height && j >= 0 && j < width) mask[static_cast<std::size_t>(i) * width + j] = true;
        });
    return mask;
}

Rendering render(const SynthSpec& spec, const SceneLayout& layout, const StereoCamera& camera) {
    const int width = camera.width, height = camera.height;
    const std::size_t n = static_cast<std::size_t>(width) * height;

    Rendering out;
    GroundTruth& truth = out.truth;
    truth.camera = camera;
    truth.labels.assign(n, SurfaceLabel::None);
    truth.object_ids.assign(n, -1);
    truth.depth.assign(n, 0.0f);
    truth.normals.assign(n, Eigen::Vector3f::Zero());
    out.image = Image(width, height, 255);

    const synth::SceneCaster caster(layout.solids, layout.objects);
    // Which solids each pixel can see from the camera centre: most pixels see two or three.
    std::vector<synth::PixelRect> rects;
    for (const synth::ConvexSolid& s : layout.solids) rects.push_back(s.pixelRect(camera));

    const std::vector<bool> low_texture = lowTextureMask(spec, width, height);
    const std::vector<bool> holes = holeMask(layout.holes, width, height);
    const synth::SurfaceTexture texture(spec.seed);
    SynthRandom sensor(spec.seed, RandomStream::Image);
    SynthRandom noise(spec.seed, RandomStream::Noise);
    const double fb = camera.focal_px * camera.baseline_m;

    for (int i = 0; i < height; ++i) {
        for (int j = 0; j < width; ++j) {
            const std::size_t p = static_cast<std::size_t>(i) * width + j;
            const Eigen::Vector3d ray = camera.ray(i, j);
            const std::optional<synth::SceneHit> hit =
                caster.nearest(Eigen::Vector3d::Zero(), ray, [&](std::size_t k, const auto&) { return rects[k].contains(i, j); });
            const double best = hit ? hit->t : std::numeric_limits<double>::infinity();
            const Eigen::Vector3d normal = hit ? hit->normal : Eigen::Vector3d::Zero();
            const int id = hit ? hit->object : -1;

            Eigen::Vector3d rgb = Eigen::Vector3d::Zero();
            if (id >= 0) {
                const SceneObject& object = layout.objects[static_cast<std::size_t>(id)];
                rgb = texture.colour(object, best * ray, normal);
                if (holes[p]) {
                    rgb = 0.3 * texture.plainColour(object, normal);  // a deep shadow
                } else if (low_texture[p]) {
                    rgb = (0.15 * rgb + 0.85 * 1.3 * texture.plainColour(object, normal)).cwiseMin(255.0);
                }
            }
            for (int c = 0; c < 3; ++c) {
                const double v = std::round(rgb[c] + 1.5 * sensor.normal());
                out.image.rgb[p * 3 + c] = static_cast<std::uint16_t>(std::clamp(v, 0.0, 255.0));
            }

            if (id < 0 || best >= spec.max_depth_m) continue;  // nothing within the depth limit
            truth.labels[p] = holes[p] ? SurfaceLabel::Hole : layout.objects[static_cast<std::size_t>(id)].label;
            truth.object_ids[p] = id;
            truth.depth[p] = static_cast<float>(best);
            truth.normals[p] = normal.cast<float>();

            // Stereo measures disparity; its error lies along the ray, in depth as z^2 / (f B).
            const double disparity = fb / best + spec.noise_px * noise.normal();
            if (holes[p] || low_texture[p] || !(disparity > 0.0)) continue;
            const double z = fb / disparity;
            if (z >= spec.max_depth_m) continue;
            const Eigen::Vector3d xyz = z * ray;
            out.candidates.push_back({static_cast<std::uint32_t>(p), xyz.cast<float>(),
                                      static_cast<std::int32_t>(std::lround(disparity * kDisparityUnitsPerPixel))});
        }
    }
    return out;
}

// The candidates that survive: each with probability 1 - dropout, or exactly `count` of them.
std::vector<std::size_t> keptCandidates(const SynthSpec& spec, std::size_t available) {
    SynthRandom random(spec.seed, RandomStream::Dropout);
    std::vector<std::size_t> kept;
    if (spec.points > 0) {
        const auto count = static_cast<std::size_t>(spec.points);
        std::vector<std::size_t> order(available);
        for (std::size_t k = 0; k < available; ++k) order[k] = k;
        for (std::size_t k = 0; k < count; ++k) std::swap(order[k], order[k + random.below(available - k)]);
        kept.assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(count));
        std::sort(kept.begin(), kept.end());
        return kept;
    }
    kept.reserve(available);
    for (std::size_t k = 0; k < available; ++k)
        if (random.uniform() >= spec.dropout) kept.push_back(k);
    return kept;
}

// The smallest 4:3 size, from 640 x 480 up, whose candidates reach `points`.
Rendering renderGrowing(SynthSpec& resolved, const SceneLayout& layout) {
    int width = kBaseWidth, height = kBaseHeight;
    for (int attempt = 0;; ++attempt) {
        Rendering r = render(resolved, layout, cameraFor(resolved, width, height));
        const auto wanted = static_cast<std::size_t>(std::max<std::int64_t>(resolved.points, 0));
        if (r.candidates.size() >= wanted || attempt >= 8) {
            resolved.width = width;
            resolved.height = height;
            return r;
        }
        const double share = std::max(1e-3, double(r.candidates.size()) / (double(width) * height));
        const double pixels = 1.02 * double(wanted) / share;
        int grown = static_cast<int>(std::ceil(std::sqrt(pixels * 4.0 / 3.0) / 4.0)) * 4;
        width = std::max(grown, width + 4);
        height = width / 4 * 3;
    }
}

}  // namespace

SyntheticScene makeScene(const SynthSpec& spec) {
    spec.check();
    SynthSpec resolved = spec;
    const SceneLayout layout = synth::buildLayout(resolved);

    Rendering r = resolved.width > 0 ? render(resolved, layout, cameraFor(resolved, resolved.width, resolved.height))
                                     : renderGrowing(resolved, layout);
    resolved.focal_px = r.truth.camera.focal_px;
    if (resolved.points > 0 && r.candidates.size() < static_cast<std::size_t>(resolved.points)) {
        throw OptionsError("the " + std::string(toString(resolved.scene)) + " scene gives at most " +
                           std::to_string(r.candidates.size()) + " points at " + std::to_string(resolved.width) +
                           "x" + std::to_string(resolved.height) + "; ask for fewer points or a larger size");
    }

    SyntheticScene out;
    out.scene.timestamp = resolved.timestamp;
    out.scene.image = std::move(r.image);
    const std::vector<std::size_t> kept = keptCandidates(resolved, r.candidates.size());
    out.scene.points.reserve(kept.size());
    const int width = r.truth.camera.width;
    for (const std::size_t k : kept) {
        const Candidate& c = r.candidates[k];
        Point pt;
        pt.x = c.xyz.x();
        pt.y = c.xyz.y();
        pt.z = c.xyz.z();
        pt.i = static_cast<std::int32_t>(c.pixel / static_cast<std::uint32_t>(width));
        pt.j = static_cast<std::int32_t>(c.pixel % static_cast<std::uint32_t>(width));
        pt.d = c.d;
        const std::size_t s = static_cast<std::size_t>(c.pixel) * 3;
        pt.r = out.scene.image.rgb[s];
        pt.g = out.scene.image.rgb[s + 1];
        pt.b = out.scene.image.rgb[s + 2];
        out.scene.points.push_back(pt);
    }

    out.truth = std::move(r.truth);
    out.truth.spec = resolved;
    out.truth.point_count = out.scene.points.size();
    out.truth.up = layout.up;
    out.truth.ground_normal = layout.ground_normal;
    out.truth.objects = layout.objects;
    out.truth.clear_areas = layout.clear_areas;
    out.truth.holes = layout.holes;
    return out;
}

}  // namespace landsite

#include "landsite/capture/SimRigRenderer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Dense>
#include <opencv2/core/utility.hpp>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Smooth value noise on an integer lattice, hashed with the seed: the same point always has the
// same value, whichever eye looks at it.
double lattice(std::int64_t x, std::int64_t y, std::int64_t z, std::uint64_t seed) {
    std::uint64_t h = seed ^ 0x9e3779b97f4a7c15ull;
    for (std::int64_t v : {x, y, z}) {
        h ^= static_cast<std::uint64_t>(v) + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
        h *= 0xbf58476d1ce4e5b9ull;
        h ^= h >> 31;
    }
    return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

double smooth(double t) { return t * t * (3 - 2 * t); }

double valueNoise(double x, double y, double z, std::uint64_t seed) {
    const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
    const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy), iz = static_cast<std::int64_t>(fz);
    const double u = smooth(x - fx), v = smooth(y - fy), w = smooth(z - fz);
    double result = 0;
    for (int dz = 0; dz < 2; ++dz)
        for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx)
                result += (dx ? u : 1 - u) * (dy ? v : 1 - v) * (dz ? w : 1 - w) *
                          lattice(ix + dx, iy + dy, iz + dz, seed);
    return result;
}

double valueNoise2(double x, double y, std::uint64_t seed) {
    const double fx = std::floor(x), fy = std::floor(y);
    const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
    const double u = smooth(x - fx), v = smooth(y - fy);
    const double a = lattice(ix, iy, 0, seed), b = lattice(ix + 1, iy, 0, seed);
    const double c = lattice(ix, iy + 1, 0, seed), d = lattice(ix + 1, iy + 1, 0, seed);
    return (a + (b - a) * u) * (1 - v) + (c + (d - c) * u) * v;
}

// Octaves of 2D noise over a flat surface's own coordinates, in 0..1.
double fractal2(double x, double y, double scale, int octaves, std::uint64_t seed) {
    double sum = 0, weight = 0, amplitude = 1;
    for (int k = 0; k < octaves; ++k) {
        sum += amplitude * valueNoise2(x / scale, y / scale, seed + 131 * k);
        weight += amplitude;
        amplitude *= 0.55;
        scale *= 0.5;
    }
    return sum / weight;
}

// Octaves of noise from `scale` metres down, in 0..1.
double fractal(const Eigen::Vector3d& p, double scale, int octaves, std::uint64_t seed) {
    double sum = 0, weight = 0, amplitude = 1;
    for (int k = 0; k < octaves; ++k) {
        sum += amplitude * valueNoise(p.x() / scale, p.y() / scale, p.z() / scale, seed + 131 * k);
        weight += amplitude;
        amplitude *= 0.55;
        scale *= 0.5;
    }
    return sum / weight;
}

Eigen::Vector3d mix(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double t) { return a + (b - a) * std::clamp(t, 0.0, 1.0); }

}  // namespace

SimRigRenderer::SimRigRenderer(std::vector<SceneObject> objects, std::uint64_t seed)
    : objects_(std::move(objects)), seed_(seed) {
    for (const SceneObject& o : objects_) {
        solids_.push_back(synth::solidOf(o));
        Placement p;
        p.to_local = o.axes.transpose();
        p.sphere_radius = kInf;
        if (o.shape == "box") {
            p.sphere_centre = o.centre;
        } else {
            // Wedges and half barrels stand on their footprint's centre.
            p.sphere_centre = o.centre + o.axes.col(2) * (0.5 * o.size.z());
        }
        if (o.shape != "plane") p.sphere_radius = 0.5 * o.size.norm() + 1e-6;
        placements_.push_back(p);
    }
}

std::optional<SimRigRenderer::Hit> SimRigRenderer::cast(const Eigen::Vector3d& origin,
                                                        const Eigen::Vector3d& direction) const {
    std::optional<Hit> best;
    for (std::size_t k = 0; k < solids_.size(); ++k) {
        const Placement& p = placements_[k];
        if (std::isfinite(p.sphere_radius)) {
            const Eigen::Vector3d oc = p.sphere_centre - origin;
            const double along = oc.dot(direction) / direction.squaredNorm();
            const double miss2 = (oc - along * direction).squaredNorm();
            if (miss2 > p.sphere_radius * p.sphere_radius) continue;
            if (best && along * direction.norm() - p.sphere_radius > best->t * direction.norm()) continue;
        }
        const auto entry = solids_[k].intersect(origin, direction);
        if (!entry || (best && entry->t >= best->t)) continue;
        Hit hit;
        hit.t = entry->t;
        hit.object = static_cast<int>(k);
        hit.point = origin + entry->t * direction;
        hit.normal = entry->normal.normalized();
        best = hit;
    }
    return best;
}

Eigen::Vector3d SimRigRenderer::colour(const Hit& hit) const {
    const SceneObject& o = objects_[static_cast<std::size_t>(hit.object)];
    const Placement& p = placements_[static_cast<std::size_t>(hit.object)];
    const Eigen::Vector3d q = p.to_local * (hit.point - o.centre);  // the point in the object's frame
    const std::uint64_t seed = seed_ + 7919 * static_cast<std::uint64_t>(o.id + 1);
    // Fine grain at 4-6 mm, a few pixels at the heights the thesis flew: what block matching needs.
    const double fine = o.label == SurfaceLabel::Ground ? 0.0 : fractal(q, 0.006, 3, seed);
    Eigen::Vector3d rgb;
    switch (o.label) {
        case SurfaceLabel::Ground: {
            // The ground is flat: 2D noise over its own coordinates is enough and twice as quick.
            const double g_fine = fractal2(q.x(), q.y(), 0.006, 3, seed);
            const double g_medium = fractal2(q.x(), q.y(), 0.04, 2, seed + 1);
            const double patches = fractal2(q.x(), q.y(), 0.35, 2, seed + 2);
            const Eigen::Vector3d green(52, 108, 38), dry(128, 122, 64), soil(96, 76, 50);
            rgb = mix(mix(green, dry, 1.6 * (patches - 0.35)), soil, 2.5 * (g_medium - 0.7));
            rgb *= 0.55 + 0.8 * g_fine;
            break;
        }
        case SurfaceLabel::Pallet: {
            // Deck boards along the length, dark gaps between them, grain stretched along them.
            const Eigen::Vector3d wood(176, 132, 84);
            const double across = (q.y() + 0.5 * o.size.y()) / 0.12;
            const bool top = std::abs(q.z() - 0.5 * o.size.z()) < 1e-3;
            const bool gap = top && across - std::floor(across) > 0.82;
            const double grain = fractal(Eigen::Vector3d(q.x() / 12.0, q.y(), q.z()), 0.004, 3, seed + 3);
            rgb = gap ? Eigen::Vector3d(58, 44, 30) * (0.7 + 0.6 * fine) : wood * (0.55 + 0.45 * grain + 0.35 * (fine - 0.5));
            break;
        }
        case SurfaceLabel::Barrel: {
            const Eigen::Vector3d metal(96, 106, 118), rust(142, 84, 44);
            rgb = mix(metal, rust, 3.0 * (fractal(q, 0.09, 2, seed + 4) - 0.55));
            rgb *= 0.6 + 0.7 * fine;
            break;
        }
        case SurfaceLabel::Debris: {
            static const Eigen::Vector3d kinds[] = {{150, 62, 46}, {128, 128, 122}, {88, 90, 102}, {160, 150, 120}};
            rgb = kinds[o.id % 4] * (0.55 + 0.8 * fine);
            break;
        }
        case SurfaceLabel::Box: rgb = Eigen::Vector3d(172, 140, 96) * (0.6 + 0.7 * fine); break;
        default: rgb = Eigen::Vector3d(150, 150, 144) * (0.55 + 0.8 * fine); break;
    }
    // Lambertian light from above and a little to the side (the camera looks down: up is -z).
    static const Eigen::Vector3d light = Eigen::Vector3d(0.35, -0.25, -1.0).normalized();
    const double shade = 0.45 + 0.55 * std::max(0.0, hit.normal.dot(light));
    return (rgb * shade).cwiseMax(0.0).cwiseMin(255.0);
}

cv::Mat SimRigRenderer::render(const StereoCamera& camera, const Eigen::Vector3d& eye, int supersample,
                               cv::Mat* object_ids) const {
    camera.check();
    if (supersample < 1 || supersample > 8) throw OptionsError("supersampling must be 1 to 8 rays per pixel side");
    cv::Mat image(camera.height, camera.width, CV_8UC3);
    if (object_ids) object_ids->create(camera.height, camera.width, CV_32S);
    const double step = 1.0 / supersample;
    cv::parallel_for_(cv::Range(0, camera.height), [&](const cv::Range& rows) {
        for (int i = rows.start; i < rows.end; ++i) {
            auto* out = image.ptr<cv::Vec3b>(i);
            int* ids = object_ids ? object_ids->ptr<int>(i) : nullptr;
            for (int j = 0; j < camera.width; ++j) {
                Eigen::Vector3d sum = Eigen::Vector3d::Zero();
                for (int a = 0; a < supersample; ++a)
                    for (int b = 0; b < supersample; ++b) {
                        const double di = i - 0.5 + (a + 0.5) * step, dj = j - 0.5 + (b + 0.5) * step;
                        const auto hit = cast(eye, camera.ray(di, dj));
                        if (hit) sum += colour(*hit);
                    }
                sum /= supersample * supersample;
                out[j] = cv::Vec3b(cv::saturate_cast<uchar>(sum.z()), cv::saturate_cast<uchar>(sum.y()),
                                   cv::saturate_cast<uchar>(sum.x()));
                if (ids) {
                    const auto hit = cast(eye, camera.ray(i, j));
                    ids[j] = hit ? hit->object : -1;
                }
            }
        }
    });
    return image;
}

}  // namespace landsite

#include "landsite/analysis/ElevationMap.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "landsite/analysis/GroundMap.h"
#include "landsite/core/Point.h"
#include "landsite/core/Units.h"

namespace landsite {
namespace {

// Point.d counts 1/256 pixel (Triclops' 16-bit disparity, synth and landsite's stereo alike).
constexpr double kDisparityUnits = 256.0;
// How many points the extent and f B are estimated from: enough for percentiles to 0.1 %.
constexpr std::size_t kSamples = 8192;
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

double quantile(std::vector<double>& values, double q) {
    const auto at = values.begin() + static_cast<std::ptrdiff_t>(q * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), at, values.end());
    return *at;
}

bool usable(const Point& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && p.z > 0; }

// Empty: lo +inf, hi and second -inf, so that every point goes in without a branch (second stays
// -inf while the column holds one point).
struct ColumnSums {
    double w = 0, wh = 0, whh = 0;
    float lo = std::numeric_limits<float>::infinity();
    float hi = -std::numeric_limits<float>::infinity();
    float second = -std::numeric_limits<float>::infinity();
    std::uint32_t n = 0;
};

// A cell is in view when its four corners, at its mean height (the ground plane's where unknown),
// project inside the image (pixel centres 0 .. size - 1). GroundFrame::fromGround and
// PinholeModel::project, in their arithmetic order, on locals: every cell of the map comes here.
void markInView(ElevationMap& map, const GroundFrame& frame, const PinholeModel& camera, int width, int height) {
    const double half = 0.5 * map.resolution_m;
    const Eigen::Vector3d o = frame.origin, au = frame.axis_u, av = frame.axis_v, up = frame.up;
    const double fx = camera.fx, fy = camera.fy, cx = camera.cx, cy = camera.cy;
    const double max_i = height - 0.5, max_j = width - 0.5;
    auto seen = [&](double gu, double gv, double h) {
        double p[3];
        for (int i = 0; i < 3; ++i) p[i] = ((o[i] + gu * au[i]) + gv * av[i]) + h * up[i];
        if (!(p[2] > 0)) return false;
        const double pi = fy * p[1] / p[2] + cy, pj = fx * p[0] / p[2] + cx;
        return pi >= -0.5 && pj >= -0.5 && pi <= max_i && pj <= max_j;
    };
    for (int y = 0; y < map.height; ++y)
        for (int x = 0; x < map.width; ++x) {
            const std::size_t k = map.index(x, y);
            const double h = map.known(k) ? map.mean_m[k] : 0.0;
            const Eigen::Vector2d c = map.centre(x, y);
            const bool inside = seen(c.x() - half, c.y() - half, h) && seen(c.x() + half, c.y() - half, h) &&
                                seen(c.x() + half, c.y() + half, h) && seen(c.x() - half, c.y() + half, h);
            map.in_view[k] = inside ? 1 : 0;
        }
}

}  // namespace

double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

double normalQuantile(double p) {
    if (!(p > 0)) return -std::numeric_limits<double>::infinity();
    if (!(p < 1)) return std::numeric_limits<double>::infinity();
    // Acklam's rational approximation (relative error 1.2e-9), then one Halley step on erfc.
    static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                   1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
    static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                   6.680131188771972e+01,  -1.328068155288572e+01};
    static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                   -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
    static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                   3.754408661907416e+00};
    double x;
    if (p < 0.02425) {
        const double q = std::sqrt(-2 * std::log(p));
        x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    } else if (p <= 1 - 0.02425) {
        const double q = p - 0.5, r = q * q;
        x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
            (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
    } else {
        const double q = std::sqrt(-2 * std::log1p(-p));
        x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
            ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
    }
    const double e = normalCdf(x) - p;
    const double u = e * std::sqrt(2 * kPi) * std::exp(0.5 * x * x);
    return x - u / (1 + 0.5 * x * u);
}

DepthNoise estimateDepthNoise(const Scene& scene, double disparity_sigma_px, double given_focal_baseline_pxm,
                              const PinholeModel& camera) {
    DepthNoise noise;
    noise.disparity_sigma_px = disparity_sigma_px;
    const std::size_t n = scene.points.size();
    const std::size_t stride = std::max<std::size_t>(1, n / kSamples);
    std::vector<double> products;
    products.reserve(std::min(n, kSamples + 1));
    for (std::size_t k = 0; k < n; k += stride) {
        const Point& p = scene.points[k];
        if (p.d > 0 && usable(p)) products.push_back(static_cast<double>(p.z) * p.d);
    }
    if (products.size() >= 16) {
        const double median = quantile(products, 0.5);
        const double q1 = quantile(products, 0.25), q3 = quantile(products, 0.75);
        // Stereo points all share one f B; a file whose disparities do not follow 1/z has none to give.
        if (median > 0 && std::isfinite(median) && q1 >= 0.95 * median && q3 <= 1.05 * median) {
            const double focal = camera.valid ? 0.5 * (camera.fx + camera.fy) : 0.0;
            auto plausible = [&](double fb) { return focal <= 0 || (fb / focal >= 0.02 && fb / focal <= 2.0); };
            double fb = median / kDisparityUnits;
            if (!plausible(fb) && plausible(median)) fb = median;
            noise.focal_baseline_pxm = fb;
            noise.from_data = true;
            return noise;
        }
        noise.disparities_disagree = true;
    }
    if (given_focal_baseline_pxm > 0) {
        noise.focal_baseline_pxm = given_focal_baseline_pxm;
    } else {
        noise.focal_baseline_pxm = kAssumedFocalBaselinePxm;
        noise.assumed = true;
    }
    return noise;
}

std::ptrdiff_t ElevationMap::indexAt(const Eigen::Vector2d& g) const {
    if (width <= 0 || !(resolution_m > 0)) return -1;
    return rasterIndexAt(origin, 1.0 / resolution_m, width, height, g);
}

namespace {

// The raster's lattice-aligned extent: origin, width and height.
struct MapExtent {
    Eigen::Vector2d origin;
    int width = 0, height = 0;
};

// The extent from a sample of the points: percentiles, so that a wild point cannot stretch it;
// nullopt when no sampled point is usable.
std::optional<MapExtent> mapExtent(const Scene& scene, const GroundFrame& frame, const ElevationMapOptions& options) {
    const std::size_t n = scene.points.size();
    const double res = options.resolution_m;
    std::vector<double> us, vs;
    const std::size_t stride = std::max<std::size_t>(1, n / kSamples);
    us.reserve(std::min(n, kSamples + 1));
    vs.reserve(us.capacity());
    for (std::size_t k = 0; k < n; k += stride) {
        const Point& p = scene.points[k];
        if (!usable(p)) continue;
        const Eigen::Vector3d x(p.x, p.y, p.z);
        if (frame.heightOf(x) > options.max_height_m) continue;
        const Eigen::Vector2d g = frame.toGround(x);
        if (!std::isfinite(g.x()) || !std::isfinite(g.y())) continue;
        us.push_back(g.x());
        vs.push_back(g.y());
    }
    if (us.empty()) return std::nullopt;
    auto range = [&](std::vector<double>& values) {
        const auto [smallest, largest] = std::minmax_element(values.begin(), values.end());
        const double lo_sample = *smallest, hi_sample = *largest;
        const double q_lo = quantile(values, 0.01), q_hi = quantile(values, 0.99);
        const double pad = 0.25 * (q_hi - q_lo) + 2 * res;
        return std::pair{std::max(q_lo - pad, lo_sample - 2 * res), std::min(q_hi + pad, hi_sample + 2 * res)};
    };
    auto [u0, u1] = range(us);
    auto [v0, v1] = range(vs);
    // Cell centres on the lattice of the ground frame (multiples of the resolution), so that the
    // maps of a descent's frames line up cell on cell (GroundMemory.h).
    auto onLattice = [&](double lo) { return res * std::floor(lo / res); };
    u0 = onLattice(u0);
    v0 = onLattice(v0);
    auto cells = [&](double lo, double hi) { return std::max(1, static_cast<int>(std::ceil((hi - lo) / res)) + 1); };
    int w = cells(u0, u1), h = cells(v0, v1);
    // Too wide a view for the map: keep max_side cells about the middle of the points.
    if (w > options.max_side) {
        u0 = onLattice(quantile(us, 0.5) - 0.5 * options.max_side * res);
        w = options.max_side;
    }
    if (h > options.max_side) {
        v0 = onLattice(quantile(vs, 0.5) - 0.5 * options.max_side * res);
        h = options.max_side;
    }
    return MapExtent{Eigen::Vector2d(u0, v0), w, h};
}

// Each point's height into its column's sums, weighted by its depth's inverse variance; the map's
// point_cell and point counts. The sums are the caller's (one buffer a thread, reused).
void accumulateColumns(const Scene& scene, const GroundFrame& frame, const DepthNoise& noise,
                       const ElevationMapOptions& options, ElevationMap& map, std::vector<ColumnSums>& sums) {
    const std::size_t n = scene.points.size();
    sums.assign(map.size(), ColumnSums{});
    const Eigen::Vector2d origin = map.origin;
    const double inv_res = 1.0 / options.resolution_m;
    const double noise_scale = noise.disparity_sigma_px / noise.focal_baseline_pxm;
    const double inv_scale2 = 1.0 / (noise_scale * noise_scale);
    std::size_t used = 0;
    map.point_cell.resize(n);
    // The frame in locals: the stores to the sums could alias its doubles, and the compiler would
    // load it again for every point. The arithmetic is GroundFrame's and rasterIndexAt's, in their
    // order, so every point lands where they put it.
    const double ox = frame.origin.x(), oy = frame.origin.y(), oz = frame.origin.z();
    const double aux = frame.axis_u.x(), auy = frame.axis_u.y(), auz = frame.axis_u.z();
    const double avx = frame.axis_v.x(), avy = frame.axis_v.y(), avz = frame.axis_v.z();
    const double upx = frame.up.x(), upy = frame.up.y(), upz = frame.up.z(), offset = frame.offset;
    const double u0 = origin.x(), v0 = origin.y(), max_height = options.max_height_m;
    const double width = map.width, height_cells = map.height;
    const std::ptrdiff_t row_cells = map.width;
    std::int32_t* point_cell = map.point_cell.data();
    ColumnSums* columns = sums.data();
    for (std::size_t index = 0; index < n; ++index) {
        const Point& p = scene.points[index];
        if (!usable(p)) {
            point_cell[index] = -1;
            continue;
        }
        const double px = p.x, py = p.y, pz = p.z;
        const double dx = px - ox, dy = py - oy, dz = pz - oz;
        const double gu = (aux * dx + auy * dy) + auz * dz, gv = (avx * dx + avy * dy) + avz * dz;
        const double cu = (gu - u0) * inv_res + 0.5, cv = (gv - v0) * inv_res + 0.5;
        std::ptrdiff_t k = -1;
        if (cu >= 0 && cv >= 0 && cu < width && cv < height_cells)
            k = static_cast<std::ptrdiff_t>(static_cast<int>(cv)) * row_cells + static_cast<int>(cu);
        point_cell[index] = static_cast<std::int32_t>(k);
        const double height = ((upx * px + upy * py) + upz * pz) - offset;
        if (k < 0 || !(height <= max_height)) continue;
        ColumnSums& s = columns[k];
        // w = 1 / sigma_z^2 with sigma_z = z^2 sigma_d / (f B).
        const double z2 = pz * pz;
        const double weight = inv_scale2 / (z2 * z2);
        const float hf = static_cast<float>(height);
        s.lo = std::min(s.lo, hf);
        s.second = std::max(s.second, std::min(s.hi, hf));
        s.hi = std::max(s.hi, hf);
        ++s.n;
        s.w += weight;
        s.wh += weight * height;
        s.whh += weight * height * height;
        ++used;
    }
    map.points_used = used;
    map.points_dropped = n - used;
}

// The map's layers from the columns' sums.
void setColumns(const std::vector<ColumnSums>& sums, ElevationMap& map) {
    const std::size_t size = map.size();
    map.count.assign(size, 0);
    map.mean_m.assign(size, kNaN);
    map.mean_sigma_m.assign(size, kNaN);
    map.point_sigma_m.assign(size, kNaN);
    map.spread_m.assign(size, kNaN);
    map.min_m.assign(size, kNaN);
    map.max_m.assign(size, kNaN);
    map.second_m.assign(size, kNaN);
    map.filled.assign(size, 0);
    map.in_view.assign(size, 1);
    for (std::size_t k = 0; k < size; ++k) {
        const ColumnSums& s = sums[k];
        if (s.n == 0) continue;
        const double mean = s.wh / s.w;
        const double spread2 = std::max(0.0, s.whh / s.w - mean * mean);
        map.count[k] = s.n;
        map.mean_m[k] = static_cast<float>(mean);
        map.mean_sigma_m[k] = static_cast<float>(std::sqrt(std::max(1.0 / s.w, spread2 / s.n)));
        map.point_sigma_m[k] = static_cast<float>(std::sqrt(s.n / s.w));
        map.spread_m[k] = static_cast<float>(std::sqrt(spread2));
        map.min_m[k] = s.lo;
        map.max_m[k] = s.hi;
        map.second_m[k] = s.n > 1 ? s.second : s.hi;
    }
}

// One-cell gaps between known cells along a row or a column take their neighbours' mean; the
// sigma of a neighbour's mean, doubled, stands for not having looked there.
void fillOneCellGaps(ElevationMap& map) {
    auto fill = [&](std::size_t k, std::size_t a, std::size_t b) {
        map.filled[k] = 1;
        map.mean_m[k] = 0.5f * (map.mean_m[a] + map.mean_m[b]);
        map.mean_sigma_m[k] = 2.0f * std::max(map.mean_sigma_m[a], map.mean_sigma_m[b]);
        map.point_sigma_m[k] = std::max(map.point_sigma_m[a], map.point_sigma_m[b]);
        map.spread_m[k] = std::max(map.spread_m[a], map.spread_m[b]);
        map.min_m[k] = std::min(map.min_m[a], map.min_m[b]);
        map.max_m[k] = std::max(map.max_m[a], map.max_m[b]);
        map.second_m[k] = std::max(map.second_m[a], map.second_m[b]);
    };
    const int w = map.width, h = map.height;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t k = map.index(x, y);
            if (map.count[k] > 0) continue;
            if (x > 0 && x + 1 < w && map.count[k - 1] > 0 && map.count[k + 1] > 0) {
                fill(k, k - 1, k + 1);
            } else if (y > 0 && y + 1 < h && map.count[k - static_cast<std::size_t>(w)] > 0 &&
                       map.count[k + static_cast<std::size_t>(w)] > 0) {
                fill(k, k - static_cast<std::size_t>(w), k + static_cast<std::size_t>(w));
            }
        }
}

}  // namespace

void buildElevationMap(const Scene& scene, const GroundFrame& frame, const DepthNoise& noise,
                       const ElevationMapOptions& options, ElevationMap& map, const PinholeModel& camera) {
    map.width = map.height = 0;
    map.noise = noise;
    map.camera = camera;
    map.image_width = scene.width();
    map.image_height = scene.height();
    map.resolution_m = options.resolution_m;
    map.points_used = map.points_dropped = 0;
    const std::optional<MapExtent> extent =
        frame.valid && !scene.points.empty() && options.resolution_m > 0 && noise.focal_baseline_pxm > 0
            ? mapExtent(scene, frame, options)
            : std::nullopt;
    if (!extent) {
        map.count.clear();
        map.point_cell.clear();
        return;
    }
    map.width = extent->width;
    map.height = extent->height;
    map.origin = extent->origin;

    static thread_local std::vector<ColumnSums> sums;
    accumulateColumns(scene, frame, noise, options, map, sums);
    setColumns(sums, map);
    fillOneCellGaps(map);
    if (camera.valid && scene.width() > 0 && scene.height() > 0) markInView(map, frame, camera, scene.width(), scene.height());
}

ElevationMap buildElevationMap(const Scene& scene, const GroundFrame& frame, const DepthNoise& noise,
                               const ElevationMapOptions& options, const PinholeModel& camera) {
    ElevationMap map;
    buildElevationMap(scene, frame, noise, options, map, camera);
    return map;
}

}  // namespace landsite

#include "landsite/analysis/FootprintMap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <string>

#include "landsite/analysis/DistanceTransform.h"
#include "landsite/analysis/LandingSites.h"
#include "landsite/core/MemoryBudget.h"
#include "landsite/core/Units.h"

namespace landsite {
namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
// log P for a cell that cannot be under a site (unknown): far below any confidence.
constexpr double kLogImpossible = -50.0;

// The moments of the known cells: 1, x, y, xx, xy, yy, h, xh, yh, hh (x, y in cells).
constexpr int kMoments = 10;
using Moments = std::array<double, kMoments>;

// The rows of a summed-area table of the moments of the cells in `use` ((width + 1) wide, row 0
// all zero, row t summing map rows 0 to t - 1) that a (2 k + 1)-row square needs: each plane reads
// only the table rows k above and k + 1 below its own, so 2 k + 2 rows are kept in a ring and built
// as the planes' row moves down. The whole table of a forward view's map (800 x 500 cells) was
// 34 MB, written and read once a pass; the ring is 1.4 MB, and every sum is the one the whole
// table would hold, added in the same order.
class MomentRows {
public:
    MomentRows(const ElevationMap& map, const std::vector<std::uint8_t>& use, int k)
        : map_(map), use_(use), w_(map.width), ring_(2 * k + 2) {
        rows_.assign(static_cast<std::size_t>(ring_) * (w_ + 1), Moments{});  // table row 0: zeros
    }

    // Builds the table's rows up to `t` (at most the map's height), in order.
    void buildTo(int t) {
        for (; built_ < t; ++built_) {
            const int y = built_;  // map row y makes table row y + 1 from table row y
            const Moments* above = row(y);
            Moments* out = writableRow(y + 1);
            Moments sum{};
            for (int x = 0; x < w_; ++x) {
                const std::size_t k = map_.index(x, y);
                if (use_[k]) {
                    const double hh = map_.mean_m[k];
                    const double xs = x, ys = y;
                    const Moments m{1, xs, ys, xs * xs, xs * ys, ys * ys, hh, xs * hh, ys * hh, hh * hh};
                    for (std::size_t i = 0; i < kMoments; ++i) sum[i] += m[i];
                }
                // Column 0 of every row stays zero; column x + 1 sums columns 0 to x.
                for (std::size_t i = 0; i < kMoments; ++i) out[x + 1][i] = above[x + 1][i] + sum[i];
            }
        }
    }

    // Table row t, which must be in the ring (built, and at most 2 k + 1 rows back).
    const Moments* row(int t) const { return rows_.data() + static_cast<std::size_t>(t % ring_) * (w_ + 1); }

    // The moments of the map's cells x0..x1 in the rows between table rows `top` (y0) and
    // `bottom` (y1 + 1).
    static Moments window(const Moments* top, const Moments* bottom, int x0, int x1) {
        const Moments &a = bottom[x1 + 1], &b = bottom[x0], &c = top[x1 + 1], &d = top[x0];
        Moments s;
        for (std::size_t i = 0; i < kMoments; ++i) s[i] = a[i] - b[i] - c[i] + d[i];
        return s;
    }

private:
    Moments* writableRow(int t) { return rows_.data() + static_cast<std::size_t>(t % ring_) * (w_ + 1); }

    const ElevationMap& map_;
    const std::vector<std::uint8_t>& use_;
    int w_;
    int ring_;
    int built_ = 0;  // table rows 0..built_ are made
    std::vector<Moments> rows_;
};

// Summed-area table of 0/1 flags, (width + 1) x (height + 1), and the count over a window.
void summedCounts(const std::vector<std::uint8_t>& flags, int w, int h, std::vector<std::uint32_t>& table) {
    table.assign(static_cast<std::size_t>(w + 1) * (h + 1), 0);
    for (int y = 0; y < h; ++y) {
        std::uint32_t row = 0;
        for (int x = 0; x < w; ++x) {
            row += flags[static_cast<std::size_t>(y) * w + x];
            table[static_cast<std::size_t>(y + 1) * (w + 1) + (x + 1)] =
                table[static_cast<std::size_t>(y) * (w + 1) + (x + 1)] + row;
        }
    }
}

std::uint32_t windowCount(const std::vector<std::uint32_t>& table, int w, int x0, int y0, int x1, int y1) {
    auto at = [&](int x, int y) { return table[static_cast<std::size_t>(y) * (w + 1) + x]; };
    return at(x1 + 1, y1 + 1) - at(x0, y1 + 1) - at(x1 + 1, y0) + at(x0, y0);
}

struct WindowPlane {
    bool ok = false;
    double height = 0, height_var = 0;  // at the centre
    double gx = 0, gy = 0;              // dh per cell along x, y
    Eigen::Matrix2d gradient_cov = Eigen::Matrix2d::Zero();
    double rms = 0;
};

// Least squares h = c + gx (x - mx) + gy (y - my) over the square's known cells, each counting once;
// the residual variance s^2 = RSS / (n - 3) makes the covariance, so a rough footprint is uncertain.
WindowPlane fitWindow(const Moments& s, double cx, double cy, double min_cells) {
    WindowPlane p;
    const double n = s[0];
    if (n < std::max(min_cells, 6.0)) return p;
    // Every plane of every pass comes through here: one division for n and one for det.
    const double inv_n = 1.0 / n;
    const double mx = s[1] * inv_n, my = s[2] * inv_n, mh = s[6] * inv_n;
    const double cxx = s[3] * inv_n - mx * mx, cxy = s[4] * inv_n - mx * my, cyy = s[5] * inv_n - my * my;
    const double cxh = s[7] * inv_n - mx * mh, cyh = s[8] * inv_n - my * mh, chh = s[9] * inv_n - mh * mh;
    const double det = cxx * cyy - cxy * cxy;
    if (!(det > 1e-9)) return p;
    const double inv_det = 1.0 / det;
    p.gx = (cyy * cxh - cxy * cyh) * inv_det;
    p.gy = (cxx * cyh - cxy * cxh) * inv_det;
    const double rss = std::max(0.0, n * (chh - p.gx * cxh - p.gy * cyh));
    const double s2 = rss / std::max(1.0, n - 3);
    p.rms = std::sqrt(rss * inv_n);
    // cov(g) = s^2 (n C)^-1.
    const double scale = s2 * inv_n * inv_det;
    p.gradient_cov << scale * cyy, -scale * cxy, -scale * cxy, scale * cxx;
    const double dx = cx - mx, dy = cy - my;
    p.height = mh + p.gx * dx + p.gy * dy;
    p.height_var = s2 * inv_n + scale * (cyy * dx * dx - 2 * cxy * dx * dy + cxx * dy * dy);
    p.ok = true;
    return p;
}

// What is kept of each cell's plane until the passes end: what the passes and the deviations read,
// and what its layers are made of once the passes are over. A forward view's map has 400,000
// cells: the whole plane of each (WindowPlane, 80 bytes) was 34 MB of fresh memory every
// analysis, this 27. Whether the cell has a plane at all is kept in FootprintMap::has_plane.
struct PlaneAtCell {
    double height = 0, height_var = 0;
    double gx = 0, gy = 0;
    double cov_xx = 0, cov_xy = 0, cov_yy = 0;  // of the gradient
    double rms = 0;
};

PlaneAtCell keptOf(const WindowPlane& p) {
    return {p.height, p.height_var, p.gx, p.gy, p.gradient_cov(0, 0), p.gradient_cov(0, 1), p.gradient_cov(1, 1), p.rms};
}

// The plane's tilt and its standard error by the delta method; where the tilt is within its own
// noise of zero its direction is unknown, and the RMS error of the gradient stands in.
std::pair<double, double> slopeOf(const PlaneAtCell& p, double resolution) {
    const double gx = p.gx / resolution, gy = p.gy / resolution;
    Eigen::Matrix2d gradient_cov;
    gradient_cov << p.cov_xx, p.cov_xy, p.cov_xy, p.cov_yy;
    const Eigen::Matrix2d cov = gradient_cov / (resolution * resolution);
    const double g = std::hypot(gx, gy);
    const double rms = std::sqrt(0.5 * cov.trace());
    double sigma_g = rms;
    if (g > rms) {
        const Eigen::Vector2d dir(gx / g, gy / g);
        sigma_g = std::sqrt(std::max(0.0, dir.dot(cov * dir)));
    }
    return {degrees(std::atan(g)), degrees(sigma_g / (1 + g * g))};
}

// Sums of a layer over the disc of `radius` cells about any cell, from row-wise prefix sums: O(rows).
class DiscSums {
public:
    DiscSums(int w, int h, const std::vector<double>& values, double radius) : w_(w), h_(h) {
        prefix_.assign(static_cast<std::size_t>(w + 1) * h, 0.0);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                prefix_[row(y) + x + 1] = prefix_[row(y) + x] + values[static_cast<std::size_t>(y) * w + x];
        reach_ = static_cast<int>(std::floor(radius + 1e-9));
        for (int dy = -reach_; dy <= reach_; ++dy)
            half_width_.push_back(static_cast<int>(std::floor(std::sqrt(std::max(0.0, radius * radius - double(dy) * dy)) + 1e-9)));
    }
    // `off_map` is added once for each row of the disc that leaves the map, at either end.
    double sum(int x, int y, double off_map) const {
        double total = 0;
        for (int dy = -reach_; dy <= reach_; ++dy) {
            const int hw = half_width_[static_cast<std::size_t>(dy + reach_)], yy = y + dy;
            if (yy < 0 || yy >= h_) {
                total += off_map;
                continue;
            }
            const int x0 = x - hw, x1 = x + hw;
            if (x0 < 0 || x1 >= w_) total += off_map;
            total += prefix_[row(yy) + static_cast<std::size_t>(std::min(w_ - 1, x1) + 1)] -
                     prefix_[row(yy) + static_cast<std::size_t>(std::max(0, x0))];
        }
        return total;
    }

private:
    std::size_t row(int y) const { return static_cast<std::size_t>(y) * (w_ + 1); }
    int w_, h_, reach_ = 0;
    std::vector<double> prefix_;
    std::vector<int> half_width_;
};

// log P(|true deviation| <= limit) for a deviation e measured with sigma; floored, never -inf.
double logClear(double limit, double e, double sigma) {
    return std::log(std::max(1e-300, normalCdf((limit - std::abs(e)) / std::max(sigma, 1e-9))));
}

// Makes obstructions of the known cells, not obstructions or unknown yet, that touch one (of 8)
// and that `joins(x, y, cell)` accepts; each is judged against the obstructions as they were.
template <class Joins>
void joinObstructions(const ElevationMap& map, std::vector<std::uint8_t>& reasons, Joins joins) {
    const int w = map.width, h = map.height;
    std::vector<std::size_t> joined;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t at = map.index(x, y);
            if (!map.known(at) || (reasons[at] & (kMapObstruction | kMapUnknown))) continue;
            bool touches = false;
            for (int ny = std::max(0, y - 1); ny <= std::min(h - 1, y + 1) && !touches; ++ny)
                for (int nx = std::max(0, x - 1); nx <= std::min(w - 1, x + 1) && !touches; ++nx)
                    touches = (reasons[map.index(nx, ny)] & kMapObstruction) != 0;
            if (touches && joins(x, y, at)) joined.push_back(at);
        }
    for (const std::size_t at : joined) reasons[at] |= kMapObstruction;
}

// Every layer of `out` sized for `map`, each at its "nothing known" value.
void resetLayers(const ElevationMap& map, FootprintMap& out) {
    out.width = map.width;
    out.height = map.height;
    out.resolution_m = map.resolution_m;
    const std::size_t n = map.size();
    out.has_plane.assign(n, 0);
    out.plane_height_m.assign(n, 0.0f);
    out.plane_sigma_m.assign(n, 0.0f);
    out.slope_deg.assign(n, 0.0f);
    out.slope_sigma_deg.assign(n, 0.0f);
    out.roughness_m.assign(n, 0.0f);
    out.gradient_u.assign(n, 0.0f);
    out.gradient_v.assign(n, 0.0f);
    out.rise_m.assign(n, 0.0f);
    out.deviation_m.assign(n, 0.0f);
    out.deviation_sigma_m.assign(n, 0.0f);
    out.reasons.assign(n, 0);
    out.p_safe.assign(n, 0.0f);
    out.clearance_m.assign(n, 0.0f);
    out.obstacle_distance_m.assign(n, kInfinity);
}

// The plane about each cell over the (2 k + 1)-cell square, made robust by refitting without the
// cells that the last fit put too far from it, the limit halving from max_obstacle to max_step / 2
// (never under three of the cell's sigmas): an obstacle in the square would otherwise tilt and
// lift the plane, and the ground beside it would seem uneven. A cell left without a plane is tried
// again. `inlier` ends as the cells the last fit kept.
std::vector<PlaneAtCell> robustPlanes(const ElevationMap& map, int k, double min_cells, double obstacle, double uneven,
                                      std::vector<std::uint8_t>& inlier, FootprintMap& out) {
    const int w = map.width, h = map.height;
    const std::size_t n = map.size();
    inlier.resize(n);
    for (std::size_t c = 0; c < n; ++c) inlier[c] = map.known(c) ? 1 : 0;
    std::vector<PlaneAtCell> planes;
    reserveInHugePages(planes, n);
    planes.resize(n);
    std::vector<double> limits;
    for (double limit = obstacle; limit > uneven; limit *= 0.5) limits.push_back(limit);
    limits.push_back(uneven);
    limits.push_back(uneven);  // once more at the last limit: the plane has moved since
    // Only the planes whose square holds a cell that changed side are fitted again: the others'
    // sums are those of the last fit (a few hundred cells change in the first pass, a handful
    // later, out of thousands). `changed` counts, in a summed-area table, the cells that did.
    std::vector<std::uint8_t> flipped(n, 0);
    std::vector<std::uint32_t> changed;
    auto fitAll = [&](bool only_changed) {
        MomentRows table(map, inlier, k);
        if (only_changed) summedCounts(flipped, w, h, changed);
        for (int y = 0; y < h; ++y) {
            const int y0 = std::max(0, y - k), y1 = std::min(h - 1, y + k);
            table.buildTo(y1 + 1);
            const Moments* top = table.row(y0);
            const Moments* bottom = table.row(y1 + 1);
            for (int x = 0; x < w; ++x) {
                const int x0 = std::max(0, x - k), x1 = std::min(w - 1, x + k);
                if (only_changed && windowCount(changed, w, x0, y0, x1, y1) == 0) continue;
                const std::size_t at = map.index(x, y);
                const WindowPlane plane = fitWindow(MomentRows::window(top, bottom, x0, x1), x, y, min_cells);
                out.has_plane[at] = plane.ok ? 1 : 0;
                planes[at] = plane.ok ? keptOf(plane) : PlaneAtCell{};
            }
        }
    };
    fitAll(false);
    for (std::size_t pass = 0; pass < limits.size(); ++pass) {
        // A pass that changes no cell's side leaves every plane as it is.
        bool any = false;
        for (std::size_t c = 0; c < n; ++c) {
            flipped[c] = 0;
            if (!map.known(c)) continue;
            std::uint8_t side = 1;
            if (out.has_plane[c]) {
                const double e = map.mean_m[c] - planes[c].height;
                const double sigma =
                    std::sqrt(double(map.mean_sigma_m[c]) * map.mean_sigma_m[c] + planes[c].height_var);
                side = std::abs(e) <= std::max(limits[pass], 3.0 * sigma) ? 1 : 0;
            }
            flipped[c] = side != inlier[c];
            any = any || flipped[c];
            inlier[c] = side;
        }
        if (any) fitAll(true);
    }
    return planes;
}

// The plane's layers, and each known cell's deviation from the plane of its own square with the
// model's sigma.
void storePlanes(const ElevationMap& map, const std::vector<PlaneAtCell>& planes, FootprintMap& out) {
    const double res = map.resolution_m;
    for (std::size_t at = 0; at < map.size(); ++at) {
        if (out.has_plane[at]) {
            const PlaneAtCell& kept = planes[at];
            out.plane_height_m[at] = static_cast<float>(kept.height);
            out.plane_sigma_m[at] = static_cast<float>(std::sqrt(kept.height_var));
            const auto [slope, sigma] = slopeOf(kept, res);
            out.slope_deg[at] = static_cast<float>(slope);
            out.slope_sigma_deg[at] = static_cast<float>(sigma);
            out.roughness_m[at] = static_cast<float>(kept.rms);
            out.gradient_u[at] = static_cast<float>(kept.gx / res);
            out.gradient_v[at] = static_cast<float>(kept.gy / res);
        }
        if (!map.known(at)) continue;
        const PlaneAtCell& plane = planes[at];
        const bool ok = out.has_plane[at] != 0;
        // Without a plane of its own the cell is still judged for obstructions, against the
        // ground frame's plane (height 0).
        out.deviation_m[at] = static_cast<float>(map.mean_m[at] - (ok ? plane.height : 0.0));
        out.deviation_sigma_m[at] = static_cast<float>(
            std::sqrt(double(map.mean_sigma_m[at]) * map.mean_sigma_m[at] + (ok ? plane.height_var : 0.0)));
    }
}

// The model's sigma checked against the scene: a real matcher's errors are larger than its
// subpixel sigma and correlated from pixel to pixel (SGBM's streaks), so a cell's mean does not
// average them down by sqrt(n). The deviations of the cells the robust fit kept, divided by their
// sigmas, should have a median of 0.674 (a standard normal's); where it is larger every sigma is to
// be scaled up by that ratio, never down.
double noiseScaleOf(const ElevationMap& map, const std::vector<std::uint8_t>& inlier, const FootprintMap& out) {
    std::vector<double> z;
    for (std::size_t c = 0; c < map.size(); ++c)
        if (map.known(c) && out.has_plane[c] && inlier[c] && out.deviation_sigma_m[c] > 0)
            z.push_back(std::abs(out.deviation_m[c]) / out.deviation_sigma_m[c]);
    if (z.size() < 16) return 1.0;
    const auto mid = z.begin() + static_cast<std::ptrdiff_t>(z.size() / 2);
    std::nth_element(z.begin(), mid, z.end());
    return std::max(1.0, *mid / 0.6744897501960817);
}

// The spread of a column's heights beyond its points' noise and beyond twice the sampling noise of a
// variance of n points (sigma^2 sqrt(2 / (n - 1))): what the surface itself varies across the cell.
double excessSpread(const ElevationMap& map, std::size_t at) {
    const double noise2 = double(map.point_sigma_m[at]) * map.point_sigma_m[at];
    const double chance = map.count[at] > 1 ? 2.0 * noise2 * std::sqrt(2.0 / (map.count[at] - 1.0)) : 0.0;
    return std::sqrt(std::max(0.0, double(map.spread_m[at]) * map.spread_m[at] - noise2 - chance));
}

// Each cell's own reasons (no plane, steep, unknown, obstruction, uneven) and rise, its deviation's
// sigma scaled by the noise scale; returns log P(clear) per cell, kLogImpossible where unknown.
std::vector<double> judgeMapCells(const ElevationMap& map, const AnalysisOptions& options, FootprintMap& out) {
    const double obstacle = options.max_obstacle_m, uneven = 0.5 * options.max_step_m;
    std::vector<double> log_clear(map.size(), kLogImpossible);
    // The top test's quantile depends on the column's count alone: computed once per count (up to
    // a count no column of a camera's cloud nears; beyond it, every time).
    constexpr std::uint32_t kQuantilesKept = 4096;
    std::vector<double> top_quantile;
    auto topQuantile = [&](std::uint32_t count) {
        const std::uint32_t n = std::max<std::uint32_t>(1, count);
        if (n >= kQuantilesKept) return secondHighestQuantile(n, kColumnFalseAlarm);
        if (n >= top_quantile.size()) top_quantile.resize(n + 1, std::numeric_limits<double>::quiet_NaN());
        double& q = top_quantile[n];
        if (std::isnan(q)) q = secondHighestQuantile(n, kColumnFalseAlarm);
        return q;
    };
    const double mean_quantile = -normalQuantile(kColumnFalseAlarm);
    for (std::size_t at = 0; at < map.size(); ++at) {
        std::uint8_t reasons = 0;
        if (!out.has_plane[at]) reasons |= kMapNoPlane;
        else if (out.slope_deg[at] > options.max_slope_deg) reasons |= kMapSteep;
        if (!map.known(at)) {
            out.reasons[at] = reasons | kMapUnknown;
            continue;
        }
        out.deviation_sigma_m[at] = static_cast<float>(out.deviation_sigma_m[at] * out.noise_scale);
        const double e = out.deviation_m[at], sigma_e = out.deviation_sigma_m[at];
        const double base = map.mean_m[at] - e;
        // A thin pole or an overhang shows in the column's top, not its mean: one stray point
        // never decides (the second highest is judged), and noise passes the test with
        // probability at most kColumnFalseAlarm.
        const double top = map.second_m[at] - base;
        const double top_noise = map.point_sigma_m[at] * topQuantile(map.count[at]);
        // A surface rising across the cell (a barrel's flank) spreads its heights beyond the
        // noise: uniform over the cell, its highest part stands sqrt(3) of that excess spread
        // above the mean, which must stay under the limit too.
        const double excess = excessSpread(map, at);
        const double body = e + std::sqrt(3.0) * excess, rise = std::max(body, top - top_noise);
        out.rise_m[at] = static_cast<float>(rise);
        // The mean's rise is an obstruction where flat ground would show it by noise alone with
        // probability at most kColumnFalseAlarm, as the top's is: a column of a few points (a
        // cell at 4.5 m seen by one to five, sigma 3 to 6 cm) would otherwise pass 10 cm by chance
        // about once in twenty. What is not certain is still uncertain: p_safe counts it under a
        // disc, it is carried into unseen ground beside it (carryObstructionsIntoUnknown), and a
        // site's margin takes it for an obstacle (checkSite).
        if ((body > obstacle && body > mean_quantile * sigma_e) || top - top_noise > obstacle)
            reasons |= kMapObstruction;
        // Uneven: beyond max_step / 2 by more than kUnevenSigmas of the deviation's sigma, so a
        // cell is not called uneven by its noise alone (p_safe still counts it).
        if (std::abs(e) - kUnevenSigmas * sigma_e > uneven || top - top_noise > options.max_step_m)
            reasons |= kMapUneven;
        out.reasons[at] = reasons;
        log_clear[at] = logClear(obstacle, e, sigma_e);
    }
    return log_clear;
}

// A cell holding far fewer points than a neighbour (under a quarter), or none but filled, is only
// partly seen: what its mean shows is of part of its ground.
// `reach` cells about it are its neighbours (1: the eight next to it).
bool partlySeen(const ElevationMap& map, int x, int y, int reach = 1) {
    std::uint32_t most = 0;
    for (int ny = std::max(0, y - reach); ny <= std::min(map.height - 1, y + reach); ++ny)
        for (int nx = std::max(0, x - reach); nx <= std::min(map.width - 1, x + reach); ++nx)
            if (nx != x || ny != y) most = std::max(most, map.count[map.index(nx, ny)]);
    return 4 * std::uint64_t(map.count[map.index(x, y)]) < most;
}

// Ground reached from the ground found: flood from cells on the frame's plane through even
// neighbours whose means differ by at most max_step (beyond twice their noise); the known cells
// not reached are off the ground. A plateau, a box top or a table top is not ground the vehicle's
// margin can be judged on; the cells along its edge are uneven (they hold both heights), so the
// flood cannot climb it by them. A seed is on the plane beyond its noise (|mean| + 2 sigma within
// max_obstacle): one noisy cell of a plateau 15 cm high would otherwise pass for ground and take
// the plateau with it, the likelier the more cells it has (a smaller vehicle's finer map).
// Where stereo smooths the edge over several cells, or sees it by a few points, its cells need not
// be uneven: a cell whose heights spread beyond the noise as a step of max_step splitting it would
// (a standard deviation of max_step / 2), or one only partly seen against the cells within two of
// it (a step's shadow is a band of sparse cells two or three wide, each as sparse as the next), is
// reached but carries the flood no further, so ground is never found by a path over an edge that
// the cells themselves show.
void markOffGround(const ElevationMap& map, const AnalysisOptions& options, FootprintMap& out) {
    const int w = map.width, h = map.height;
    const std::size_t n = map.size();
    const auto carries = [&](std::size_t c) {
        const int x = static_cast<int>(c % static_cast<std::size_t>(w)), y = static_cast<int>(c / static_cast<std::size_t>(w));
        return excessSpread(map, c) <= 0.5 * options.max_step_m && !partlySeen(map, x, y, 2);
    };
    std::vector<std::uint8_t> reached(n, 0);
    std::deque<std::size_t> queue;
    for (std::size_t c = 0; c < n; ++c)
        if (map.known(c) && !(out.reasons[c] & (kMapObstruction | kMapUneven)) &&
            std::abs(map.mean_m[c]) + 2.0 * map.mean_sigma_m[c] <= options.max_obstacle_m) {
            reached[c] = 1;
            if (carries(c)) queue.push_back(c);
        }
    while (!queue.empty()) {
        const std::size_t c = queue.front();
        queue.pop_front();
        const int x = static_cast<int>(c % static_cast<std::size_t>(w)), y = static_cast<int>(c / static_cast<std::size_t>(w));
        const int dx[] = {1, -1, 0, 0}, dy[] = {0, 0, 1, -1};
        for (int d = 0; d < 4; ++d) {
            const int nx = x + dx[d], ny = y + dy[d];
            if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
            const std::size_t m = map.index(nx, ny);
            if (reached[m] || !map.known(m) || (out.reasons[m] & (kMapObstruction | kMapUneven))) continue;
            const double sigma = std::hypot(map.mean_sigma_m[c], map.mean_sigma_m[m]);
            if (std::abs(map.mean_m[m] - map.mean_m[c]) > options.max_step_m + 2.0 * sigma) continue;
            reached[m] = 1;
            if (carries(m)) queue.push_back(m);
        }
    }
    for (std::size_t c = 0; c < n; ++c)
        if (map.known(c) && !reached[c]) out.reasons[c] |= kMapOffGround;
}

// Unknown ground next to an obstruction may hide more of it (a pallet's edge in a patch stereo
// could not match): the obstruction is carried through the unknown cells it touches, as far as
// the margin is wide (further, it could not reach into a site's margin unseen). A rise over the
// limit that noise could have made is carried too: the cells at a patch's edge are seen by few
// points, and what they show of an edge is uncertain for that very reason.
void carryObstructionsIntoUnknown(const ElevationMap& map, double margin_m, double obstacle_m, FootprintMap& out) {
    const int w = map.width, h = map.height;
    const std::size_t n = map.size();
    const int reach = std::clamp(static_cast<int>(std::ceil(std::min(margin_m / map.resolution_m, 3e4))), 1, 30000);
    std::vector<std::int16_t> steps(n, -1);
    std::deque<std::size_t> hidden;
    for (std::size_t c = 0; c < n; ++c)
        if (((out.reasons[c] & kMapObstruction) || out.rise_m[c] > obstacle_m) && !(out.reasons[c] & kMapUnknown)) {
            steps[c] = 0;
            hidden.push_back(c);
        }
    while (!hidden.empty()) {
        const std::size_t c = hidden.front();
        hidden.pop_front();
        if (steps[c] >= reach) continue;
        const int x = static_cast<int>(c % static_cast<std::size_t>(w)), y = static_cast<int>(c / static_cast<std::size_t>(w));
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
                const int nx = x + dx, ny = y + dy;
                if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
                const std::size_t m = map.index(nx, ny);
                if (!(out.reasons[m] & kMapUnknown) || steps[m] >= 0) continue;
                out.reasons[m] |= kMapObstruction;
                steps[m] = static_cast<std::int16_t>(steps[c] + 1);
                hidden.push_back(m);
            }
    }
}

// Distances: to unknown ground (the map's edge counts), to any other reason, to obstructions.
void measureClearances(const ElevationMap& map, FootprintMap& out) {
    const int w = map.width, h = map.height;
    const std::size_t n = map.size();
    const double res = map.resolution_m;
    std::vector<std::uint8_t> blocked(n);
    for (std::size_t c = 0; c < n; ++c) blocked[c] = (out.reasons[c] & kMapUnknown) != 0;
    const std::vector<double> to_unknown = squaredDistancesToBlocked(blocked, h, w, true);
    for (std::size_t c = 0; c < n; ++c) blocked[c] = (out.reasons[c] & ~kMapUnknown) != 0;
    const std::vector<double> to_blocked = squaredDistancesToBlocked(blocked, h, w, true);
    bool any_obstruction = false;
    // Distances to the near side of the blocked cell; checkSite looks a half cell's diagonal
    // further, since a hazard can reach into a cell whose mean does not show it.
    for (std::size_t c = 0; c < n; ++c) {
        // The last known cell before unknown ground (the depth limit, a hole) may hold points on
        // only part of it: a further quarter cell is kept from unknown ground.
        const double room = std::min(std::sqrt(to_unknown[c]) - 0.25, std::sqrt(to_blocked[c])) - 0.5;
        out.clearance_m[c] = out.reasons[c] ? 0.0f : static_cast<float>(std::max(0.0, room) * res);
        any_obstruction |= (blocked[c] = (out.reasons[c] & kMapObstruction) != 0) != 0;
    }
    if (any_obstruction) {
        const std::vector<double> to_obstruction = squaredDistancesToBlocked(blocked, h, w, false);
        for (std::size_t c = 0; c < n; ++c)
            out.obstacle_distance_m[c] =
                blocked[c] ? 0.0f : static_cast<float>(clearRadiusCells(to_obstruction[c]) * res);
    }
}

// p_safe: the disc's cells must be clear both ways (|deviation|); sums of log P(clear) over the
// disc, read in O(rows) from row-wise prefix sums. A disc reaching off the map is impossible.
// (findMapSites checks a site's margin against the site's own plane.)
void measureSafety(const ElevationMap& map, const AnalysisOptions& options, const std::vector<double>& log_clear,
                   double radius_cells, FootprintMap& out) {
    const int w = map.width, h = map.height;
    const DiscSums disc(w, h, log_clear, radius_cells);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t at = map.index(x, y);
            if (!out.has_plane[at]) continue;
            const double log_p = disc.sum(x, y, kLogImpossible);
            const double p_slope = normalCdf((options.max_slope_deg - out.slope_deg[at]) /
                                             std::max(1e-6, double(out.slope_sigma_deg[at])));
            out.p_safe[at] = static_cast<float>(p_slope * std::exp(std::max(log_p, -700.0)));
        }
}

}  // namespace

std::vector<std::string> mapReasonNames(std::uint8_t reasons) {
    static constexpr const char* kNames[] = {"unknown", "no_plane", "obstruction", "uneven", "off_ground", "steep"};
    std::vector<std::string> names;
    for (std::uint32_t bit = 0; bit < std::size(kNames); ++bit)
        if (reasons & (1u << bit)) names.emplace_back(kNames[bit]);
    return names;
}

double secondHighestQuantile(std::uint32_t n, double alpha) {
    if (n <= 1) return -normalQuantile(alpha);
    const double pairs = 0.5 * static_cast<double>(n) * static_cast<double>(n - 1);
    return -normalQuantile(std::sqrt(alpha / pairs));
}

void evaluateFootprints(const ElevationMap& map, const AnalysisOptions& options, FootprintMap& out) {
    resetLayers(map, out);
    if (map.size() == 0 || !(map.resolution_m > 0)) return;
    const double radius_cells = options.vehicle_radius_m / map.resolution_m;
    const int k = std::max(1, static_cast<int>(std::ceil(radius_cells - 1e-9)));
    out.window = k;
    // A quarter of the square: a disc at the edge of the view still has its own half of it.
    const double min_cells = 0.25 * (2 * k + 1) * (2 * k + 1);

    std::vector<std::uint8_t> inlier;
    const std::vector<PlaneAtCell> planes =
        robustPlanes(map, k, min_cells, options.max_obstacle_m, 0.5 * options.max_step_m, inlier, out);
    storePlanes(map, planes, out);
    out.noise_scale = noiseScaleOf(map, inlier, out);
    const std::vector<double> log_clear = judgeMapCells(map, options, out);
    // An obstruction's edge may cover only a sliver of the next cell: too few of its points for
    // the column's second highest to show it, but enough to raise the cell's mean. A neighbour of
    // an obstruction that stands above its plane by more than kUnevenSigmas of its sigma holds part
    // of it (a pallet's low side; tested by the suite's false safe sites).
    joinObstructions(map, out.reasons, [&](int, int, std::size_t at) {
        return out.deviation_m[at] > kUnevenSigmas * out.deviation_sigma_m[at];
    });
    markOffGround(map, options, out);
    // Ground the view's edge cuts is not wholly seen.
    for (std::size_t c = 0; c < map.size(); ++c)
        if (!map.in_view[c]) out.reasons[c] |= kMapUnknown;
    carryObstructionsIntoUnknown(map, options.margin_m, options.max_obstacle_m, out);
    // A cell only partly seen next to an obstruction may hold some of it in its unseen part (a
    // pallet's edge in a patch where stereo found little): it counts as part of the obstruction.
    joinObstructions(map, out.reasons, [&](int x, int y, std::size_t) { return partlySeen(map, x, y); });
    measureClearances(map, out);
    measureSafety(map, options, log_clear, radius_cells, out);
}

double obstructionSpillCells(const FootprintMap& f, int x, int y, double max_obstacle_m) {
    double sigma = 0;
    for (int ny = std::max(0, y - 1); ny <= std::min(f.height - 1, y + 1); ++ny)
        for (int nx = std::max(0, x - 1); nx <= std::min(f.width - 1, x + 1); ++nx) {
            const std::size_t m = static_cast<std::size_t>(ny) * f.width + nx;
            if ((nx == x && ny == y) || (f.reasons[m] & kMapObstruction)) continue;
            if (!(f.deviation_sigma_m[m] > 0)) return 1.0;  // no noise known there: any share
            sigma = std::max(sigma, double(f.deviation_sigma_m[m]));
        }
    // The obstacle is at least as high as the limit (a lower one is no hazard), and as the cell's
    // own mean rises (the mean of a cell it covers only in part).
    const double obstacle = std::max(max_obstacle_m, double(f.rise_m[static_cast<std::size_t>(y) * f.width + x]));
    return std::min(1.0, (kUnevenSigmas + kMarginSigmas) * sigma / obstacle);
}

SiteCheck checkSite(const ElevationMap& map, const FootprintMap& f, int x, int y, const AnalysisOptions& options,
                    std::vector<FlaggedCell>* flagged) {
    SiteCheck check;
    const std::size_t at = map.index(x, y);
    if (!f.has_plane[at]) {
        check.reasons = kMapNoPlane;
        return check;
    }
    const double res = map.resolution_m;
    // A hazard may reach into a cell whose mean does not show it: the disc's hazards and the
    // margin's obstructions are looked for half a cell's diagonal beyond their radii.
    constexpr double kReach = 0.7071;
    const double radius = options.vehicle_radius_m / res;
    const double keep_away = (options.vehicle_radius_m + options.margin_m) / res;
    const double outer = keep_away + kReach;
    const double hazard_radius = radius + kReach;
    // An obstruction cell's near side keeps radius + margin from the centre (findMapSites), and its
    // spill beyond that side too: obstruction cells out to a whole cell's spill are looked at.
    const double spill_outer = keep_away + 0.5 + 1.0;
    const int reach = static_cast<int>(std::ceil(std::max(outer, spill_outer)));
    const double height = f.plane_height_m[at], gu = f.gradient_u[at] * res, gv = f.gradient_v[at] * res;
    const double obstacle = options.max_obstacle_m, uneven = 0.5 * options.max_step_m;
    double log_p = 0;
    int cells = 0, unknown = 0;
    for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
            const double d2 = double(dx) * dx + double(dy) * dy;
            const int xx = x + dx, yy = y + dy;
            const bool on_map = xx >= 0 && yy >= 0 && xx < map.width && yy < map.height;
            const std::size_t k = on_map ? map.index(xx, yy) : 0;
            // Its near side less what may have spilt past it unseen must keep out of the margin.
            const bool spills_into_margin =
                on_map && d2 <= spill_outer * spill_outer && (f.reasons[k] & kMapObstruction) &&
                std::sqrt(d2) - 0.5 - obstructionSpillCells(f, xx, yy, options.max_obstacle_m) < keep_away;
            std::uint8_t found = 0;  // this cell's reasons
            const auto flag = [&](std::uint8_t reasons) {
                if (!reasons) return;
                found |= reasons;
                check.reasons |= reasons;
            };
            const auto report = [&] {
                if (flagged && found && on_map) flagged->push_back({k, found});
            };
            if (spills_into_margin) flag(kMapObstruction);
            if (d2 > outer * outer) {  // beyond the margin only a spill counts
                if (found && !flagged) return check;
                report();
                continue;
            }
            ++cells;
            const bool in_disc = d2 <= radius * radius;
            // A cell whose sigma is half the obstacle limit or more cannot tell ground from an
            // obstacle: over the margin it counts as unseen, in the disc its p_safe tells.
            const bool seen = on_map && map.known(k) && map.in_view[k];
            if (!seen || (!in_disc && f.deviation_sigma_m[k] >= 0.5 * obstacle)) {
                ++unknown;
                if (in_disc) flag(kMapUnknown);
                // It may hide one; and one that rises over the limit, certain or not, is taken for one.
                if (on_map) flag((f.reasons[k] & kMapObstruction) || f.rise_m[k] > obstacle ? kMapObstruction : 0);
                report();
                continue;
            }
            if (d2 <= hazard_radius * hazard_radius)
                flag(f.reasons[k] & (kMapUneven | kMapSteep | kMapOffGround | kMapObstruction));
            // The cell's figures were taken against its own plane (or the ground frame's): move them
            // onto the site's.
            const double own = f.has_plane[k] ? f.plane_height_m[k] : 0.0;
            const double shift = own - (height + gu * dx + gv * dy);
            const double sigma = f.deviation_sigma_m[k];
            // Within the margin nothing may stand over max_obstacle above the site's plane, within
            // kMarginSigmas of the cell's sigma: where the noise is large (SGBM at altitude, a
            // blurred pallet edge) what might be an obstacle is taken for one.
            if (f.rise_m[k] + shift + kMarginSigmas * sigma > obstacle) flag(kMapObstruction);
            if (check.reasons && !flagged) return check;  // a candidate fails at its first hazard
            if (!in_disc) {
                report();
                continue;
            }
            const double e = f.deviation_m[k] + shift;
            if (std::abs(e) - kUnevenSigmas * sigma > uneven) flag(kMapUneven);
            // Ground whose points are each noisier than a step the vehicle cannot stand on is not
            // known to be flat, however many points average it: a matcher smooths away what its
            // depth resolution cannot show (SGBM's small stones at 4 m).
            if (map.point_sigma_m[k] > kFlatPointSigma * options.max_step_m) flag(kMapUnknown);
            report();
            if (std::abs(e) > check.deviation_m) {
                check.deviation_m = std::abs(e);
                check.deviation_sigma_m = sigma;
            }
            // The disc's cells must be clear both ways.
            log_p += logClear(obstacle, e, sigma);
        }
    check.unknown_share = cells > 0 ? double(unknown) / cells : 1.0;
    const double p_slope =
        normalCdf((options.max_slope_deg - f.slope_deg[at]) / std::max(1e-6, double(f.slope_sigma_deg[at])));
    check.p_safe = p_slope * std::exp(std::max(log_p, -700.0));
    check.ok = check.reasons == 0 && check.p_safe >= options.confidence;
    return check;
}

FootprintMap evaluateFootprints(const ElevationMap& map, const AnalysisOptions& options) {
    FootprintMap out;
    evaluateFootprints(map, options, out);
    return out;
}

}  // namespace landsite

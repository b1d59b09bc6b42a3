#include "landsite/evaluation/GroundTruthMap.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Geometry>

#include "landsite/core/RasterDisc.h"
#include "landsite/core/Error.h"
#include "landsite/evaluation/CellTruth.h"

namespace landsite {
namespace {

constexpr int kMaxSide = 4096;  // raster pixels per side; a 2 cm raster covers 80 m

std::string objectName(const GroundTruth& truth, int id) {
    if (id < 0 || id >= static_cast<int>(truth.objects.size())) return "unseen ground";
    return truth.objects[static_cast<std::size_t>(id)].name;
}

std::string formatMetres(double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f m", v);
    return text;
}

}  // namespace

TruthLimits TruthLimits::of(const AnalysisOptions& o) {
    TruthLimits t;
    t.max_slope_deg = o.max_slope_deg;
    t.max_step_m = o.max_step_m;
    t.vehicle_radius_m = o.vehicle_radius_m;
    t.margin_m = o.margin_m;
    t.max_obstacle_m = o.max_obstacle_m;
    return t;
}

void TruthLimits::check() const {
    auto require = [](bool ok, const char* what) {
        if (!ok) throw OptionsError(what);
    };
    // The analysis's own range (AnalysisOptions::check), so that one flag has one range.
    require(std::isfinite(max_slope_deg) && max_slope_deg > 0 && max_slope_deg <= 90,
            "--max-slope must be in (0, 90] degrees");
    require(std::isfinite(max_step_m) && max_step_m > 0, "--max-step must be positive");
    require(std::isfinite(vehicle_radius_m) && vehicle_radius_m > 0, "--vehicle-radius must be positive");
    require(std::isfinite(margin_m) && margin_m >= 0, "--margin must not be negative");
    require(std::isfinite(max_obstacle_m) && max_obstacle_m > 0, "--max-obstacle must be positive");
}

std::string DiscTruth::describe(const GroundTruth& truth) const {
    std::string text;
    auto add = [&](const std::string& part) { text += (text.empty() ? "" : "; ") + part; };
    if (!on_ground && ground_only && flat && level) add("on " + objectName(truth, other_object) + ", not the ground");
    if (!level)
        add("steep: " + objectName(truth, steepest_object) + " at " + std::to_string(std::lround(max_slope_deg)) +
            " deg under the disc");
    if (!flat) add("step: " + objectName(truth, highest_object) + ", relief " + formatMetres(relief_m) + " under the disc");
    if (!margin_clear)
        add("obstacle: " + objectName(truth, obstacle_object) + ", " + formatMetres(obstacle_height_m) + " high, " +
            formatMetres(obstacle_distance_m) + " from the centre");
    if (!in_view) {
        char share[48];
        std::snprintf(share, sizeof share, "%.1f %% of the disc unseen", 100 * unseen_share);
        add(std::string("outside the view: ") + share);
    }
    return text;
}

GroundTruthMap::GroundTruthMap(const GroundTruth& truth, double resolution_m) : resolution_(resolution_m) {
    if (!(resolution_m > 0)) throw OptionsError("the truth raster's resolution must be positive");
    const Eigen::Vector3d up = truth.up.normalized();
    up_ = up;
    ground_centre_ = truth.objects.empty() ? Eigen::Vector3d::Zero() : truth.objects.front().centre;
    ground_normal_ = truth.objects.empty() ? up : truth.objects.front().top_normal;
    // The camera's x laid flat, or its y when x looks straight along the vertical.
    Eigen::Vector3d a = Eigen::Vector3d::UnitX() - up.x() * up;
    if (a.norm() < 1e-6) a = Eigen::Vector3d::UnitY() - up.y() * up;
    axis_a_ = a.normalized();
    axis_b_ = axis_a_.cross(up).normalized();  // the camera's y, for a level camera

    // The extent of what the pixels see.
    const int W = truth.width(), H = truth.height();
    Eigen::Vector2d lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
    Eigen::Vector2d hi = -lo;
    for (int i = 0; i < H; ++i)
        for (int j = 0; j < W; ++j) {
            if (truth.object_ids[truth.index(i, j)] < 0) continue;
            const Eigen::Vector2d g = horizontal(truth.point(i, j));
            lo = lo.cwiseMin(g);
            hi = hi.cwiseMax(g);
        }
    if (!(lo.x() <= hi.x())) return;  // nothing seen: an empty raster, every disc unseen
    origin_ = lo;
    width_ = std::min(kMaxSide, static_cast<int>(std::floor((hi.x() - lo.x()) / resolution_)) + 1);
    height_ = std::min(kMaxSide, static_cast<int>(std::floor((hi.y() - lo.y()) / resolution_)) + 1);
    pixels_.assign(static_cast<std::size_t>(width_) * height_, Pixel{});

    // Each image pixel covers the ground half way to its neighbours' points (on the same object,
    // so that an edge does not smear a box over the ground beside it; at the image's edge and the
    // depth limit as far out as in). Far or grazing ground spreads one pixel over several raster
    // pixels; near ground puts several pixels in one.
    constexpr double kLargestFootprint = 0.25;  // metres; more is a jump between surfaces
    auto neighbour = [&](int i, int j, std::int32_t id, const Eigen::Vector2d& g) -> std::optional<Eigen::Vector2d> {
        if (i < 0 || j < 0 || i >= H || j >= W || truth.object_ids[truth.index(i, j)] != id) return std::nullopt;
        const Eigen::Vector2d half = 0.5 * (horizontal(truth.point(i, j)) - g);
        if (half.norm() > 0.5 * kLargestFootprint) return std::nullopt;
        return half;
    };
    // The half steps toward both neighbours along one image axis, one mirrored when it is missing.
    auto halfSteps = [](std::optional<Eigen::Vector2d> ahead, std::optional<Eigen::Vector2d> behind) {
        if (!ahead && behind) ahead = -*behind;
        if (!behind && ahead) behind = -*ahead;
        return std::pair{ahead.value_or(Eigen::Vector2d::Zero()), behind.value_or(Eigen::Vector2d::Zero())};
    };
    for (int i = 0; i < H; ++i)
        for (int j = 0; j < W; ++j) {
            const std::size_t k = truth.index(i, j);
            const std::int32_t id = truth.object_ids[k];
            if (id < 0) continue;
            const Eigen::Vector3d p = truth.point(i, j);
            const Eigen::Vector2d g = horizontal(p);
            const auto [right, left] = halfSteps(neighbour(i, j + 1, id, g), neighbour(i, j - 1, id, g));
            const auto [down, up_row] = halfSteps(neighbour(i + 1, j, id, g), neighbour(i - 1, j, id, g));
            Eigen::Vector2d lo_g = g, hi_g = g;
            for (const Eigen::Vector2d& across : {right, left})
                for (const Eigen::Vector2d& along : {down, up_row}) {
                    lo_g = lo_g.cwiseMin(g + across + along);
                    hi_g = hi_g.cwiseMax(g + across + along);
                }
            const float h = static_cast<float>(heightAboveTrueGround(truth, p));
            const float slope = static_cast<float>(slopeAgainstDeg(truth.normals[k].cast<double>(), up));
            const int x0 = std::max(0, static_cast<int>(std::lround((lo_g.x() - origin_.x()) / resolution_)));
            const int y0 = std::max(0, static_cast<int>(std::lround((lo_g.y() - origin_.y()) / resolution_)));
            const int x1 = std::min(width_ - 1, static_cast<int>(std::lround((hi_g.x() - origin_.x()) / resolution_)));
            const int y1 = std::min(height_ - 1, static_cast<int>(std::lround((hi_g.y() - origin_.y()) / resolution_)));
            for (int y = y0; y <= y1; ++y)
                for (int x = x0; x <= x1; ++x) {
                    Pixel& px = pixels_[static_cast<std::size_t>(y) * width_ + x];
                    if (px.samples == 0 || h > px.max_height) {
                        px.max_height = h;
                        px.highest_object = id;
                    }
                    if (px.samples == 0 || h < px.min_height) px.min_height = h;
                    if (px.samples == 0 || slope > px.max_slope_deg) {
                        px.max_slope_deg = slope;
                        px.steepest_object = id;
                    }
                    if (id != 0) px.other_object = id;
                    ++px.samples;
                }
        }
    // Close the gaps a finer raster than the image's pixels leaves: a raster pixel with a sampled
    // neighbour counts as seen (its figures stay empty; the neighbours carry them).
    for (int y = 0; y < height_; ++y)
        for (int x = 0; x < width_; ++x) {
            bool seen = false;
            for (int dy = -1; dy <= 1 && !seen; ++dy)
                for (int dx = -1; dx <= 1 && !seen; ++dx) {
                    const int xx = x + dx, yy = y + dy;
                    seen = xx >= 0 && yy >= 0 && xx < width_ && yy < height_ && at(xx, yy).samples > 0;
                }
            pixels_[static_cast<std::size_t>(y) * width_ + x].seen = seen;
        }
}

std::size_t GroundTruthMap::seenPixels() const {
    return static_cast<std::size_t>(std::count_if(pixels_.begin(), pixels_.end(), [](const Pixel& p) { return p.seen; }));
}

DiscTruth GroundTruthMap::judgeDisc(const Eigen::Vector2d& centre, const TruthLimits& limits) const {
    DiscTruth d;
    const double R = limits.vehicle_radius_m, outer = R + limits.margin_m;
    const Eigen::Vector2d c = (centre - origin_) / resolution_;  // in raster pixels
    const int reach = static_cast<int>(std::ceil(outer / resolution_));
    const double outer2 = (outer / resolution_) * (outer / resolution_);
    const int cx = static_cast<int>(std::lround(c.x())), cy = static_cast<int>(std::lround(c.y()));

    // Under the disc: seen, steepest, lowest and highest.
    int inside = 0, unseen = 0;
    float lowest = std::numeric_limits<float>::infinity(), highest = -lowest;
    forEachPixelInDisc(c, R / resolution_, [&](int x, int y) {
        ++inside;
        if (x < 0 || y < 0 || x >= width_ || y >= height_ || !at(x, y).seen) {
            ++unseen;
            return;
        }
        const Pixel& p = at(x, y);
        if (p.samples == 0) return;
        if (p.other_object >= 0) d.other_object = p.other_object;
        if (p.max_slope_deg > d.max_slope_deg) {
            d.max_slope_deg = p.max_slope_deg;
            d.steepest_object = p.steepest_object;
        }
        lowest = std::min(lowest, p.min_height);
        if (p.max_height > highest) {
            highest = p.max_height;
            d.highest_object = p.highest_object;
        }
    });
    d.unseen_share = inside > 0 ? double(unseen) / inside : 1.0;
    d.in_view = inside > 0 && unseen == 0;
    d.on_ground = d.other_object < 0;
    d.ground_only = limits.ground_only;
    d.level = d.max_slope_deg <= limits.max_slope_deg;
    const bool any = lowest <= highest;
    d.relief_m = any ? highest - lowest : 0.0;
    d.flat = d.relief_m <= limits.max_step_m;

    // Within radius + margin: the highest point above the disc's lowest.
    d.obstacle_height_m = 0;
    double nearest2 = std::numeric_limits<double>::infinity();
    if (any) {
        for (int y = std::max(0, cy - reach); y <= std::min(height_ - 1, cy + reach); ++y)
            for (int x = std::max(0, cx - reach); x <= std::min(width_ - 1, cx + reach); ++x) {
                const double dx = x - c.x(), dy = y - c.y();
                const double dist2 = dx * dx + dy * dy;
                if (dist2 > outer2) continue;
                const Pixel& p = at(x, y);
                if (p.samples == 0) continue;
                const double above = p.max_height - lowest;
                if (above > d.obstacle_height_m) {
                    d.obstacle_height_m = above;
                    d.obstacle_object = p.highest_object;
                }
                if (above > limits.max_obstacle_m) nearest2 = std::min(nearest2, dist2);
            }
    }
    d.margin_clear = d.obstacle_height_m <= limits.max_obstacle_m;
    d.obstacle_distance_m = std::isfinite(nearest2) ? std::sqrt(nearest2) * resolution_ : 0.0;
    return d;
}

Eigen::Vector3d GroundTruthMap::groundPointAt(const Eigen::Vector2d& place) const {
    // p = a u + b v + t up on the plane n . (p - c) = 0.
    const Eigen::Vector3d flat = place.x() * axis_a_ + place.y() * axis_b_;
    const double along = ground_normal_.dot(up_);
    const double t = std::abs(along) > 1e-9 ? ground_normal_.dot(ground_centre_ - flat) / along : 0.0;
    return flat + t * up_;
}

std::vector<Eigen::Vector2d> GroundTruthMap::findClearDiscs(const TruthLimits& limits, double step_m) const {
    std::vector<Eigen::Vector2d> found;
    if (width_ == 0 || !(step_m > 0)) return found;
    const double R = limits.vehicle_radius_m;
    const Eigen::Vector2d lo = origin_ + Eigen::Vector2d::Constant(R);
    const Eigen::Vector2d hi = origin_ + resolution_ * Eigen::Vector2d(width_ - 1, height_ - 1) -
                               Eigen::Vector2d::Constant(R);
    for (double v = lo.y(); v <= hi.y(); v += step_m)
        for (double u = lo.x(); u <= hi.x(); u += step_m) {
            const Eigen::Vector2d g(u, v);
            const int x = static_cast<int>(std::lround((u - origin_.x()) / resolution_));
            const int y = static_cast<int>(std::lround((v - origin_.y()) / resolution_));
            const Pixel& p = at(x, y);
            // Quick rejections before the disc: the centre itself must be seen, level ground.
            if (!p.seen || p.max_slope_deg > limits.max_slope_deg) continue;
            if (judgeDisc(g, limits).clear()) found.push_back(g);
        }
    return found;
}

}  // namespace landsite

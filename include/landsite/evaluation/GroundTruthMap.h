#pragma once
// The true surface of a synthetic scene laid on the level ground: a raster, in metres along the
// true horizontal, of what the pixels see (heights above the true ground plane, the steepest
// surface, the tallest object), so that a landing site's disc can be judged against the truth
// wherever the analysis put it. Built from the per-pixel truth (landsite/synth/GroundTruth.h), so
// only what the camera sees is known: ground hidden behind an object or outside the image is not.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "landsite/analysis/AnalysisOptions.h"
#include "landsite/synth/GroundTruth.h"

namespace landsite {

// The limits the truth is judged by: the analysis's own (AnalysisOptions.h), so that a site is
// truly clear exactly when the analysis was right to call it one.
struct TruthLimits {
    double max_slope_deg = 25.0;
    double max_step_m = 0.05;       // the disc's surface may span this much in height
    double vehicle_radius_m = 0.5;
    double margin_m = 0.25;
    double max_obstacle_m = 0.10;   // nothing higher above the disc within radius + margin
    // The disc must lie on the ground itself (object 0), as landsite's margin test demands: seen
    // from the ground, the edge of a plateau is an obstruction. false: any level, flat surface
    // counts (the top of synth's 0.15 m step).
    bool ground_only = true;

    static TruthLimits of(const AnalysisOptions& options);
    void check() const;  // throws OptionsError
};

// What the truth says about a disc of the vehicle's radius on the ground.
struct DiscTruth {
    bool in_view = false;       // the whole disc is seen, so the truth knows what lies under it
    bool on_ground = false;     // every surface under the disc is the ground (object 0)
    bool level = false;         // no surface under the disc steeper than the slope limit
    bool flat = false;          // the surface under the disc spans at most max_step in height
    bool margin_clear = false;  // nothing stands more than max_obstacle above the disc within radius + margin
    double max_slope_deg = 0;   // the steepest surface under the disc
    double relief_m = 0;        // its height span
    double obstacle_height_m = 0;    // the highest point within radius + margin, above the disc's lowest
    double obstacle_distance_m = 0;  // to the nearest point over max_obstacle (0: none)
    int steepest_object = -1;   // index into GroundTruth::objects; -1: none
    int other_object = -1;      // an object under the disc that is not the ground
    int highest_object = -1;    // the object of the highest point under the disc
    int obstacle_object = -1;   // the object of the highest point within radius + margin
    double unseen_share = 0;    // of the disc's area

    bool ground_only = true;    // the limits' ground_only, which clear() honours
    bool clear() const { return in_view && (on_ground || !ground_only) && level && flat && margin_clear; }
    // What is wrong with the disc, for a person: "" when clear, else e.g. "obstacle: box 2, 0.45 m
    // high, 0.62 m from the centre; step: ..." naming the objects from `truth`.
    std::string describe(const GroundTruth& truth) const;
};

class GroundTruthMap {
public:
    // `resolution_m`: the raster's pixel side on the ground; 2 cm resolves a 0.5 m disc to 1 %.
    explicit GroundTruthMap(const GroundTruth& truth, double resolution_m = 0.02);

    // Where a camera-frame point lies on the level ground: metres along two horizontal axes.
    Eigen::Vector2d horizontal(const Eigen::Vector3d& point) const {
        return {axis_a_.dot(point), axis_b_.dot(point)};
    }
    // The camera-frame point of the true ground plane at a horizontal place.
    Eigen::Vector3d groundPointAt(const Eigen::Vector2d& place) const;
    DiscTruth judgeDisc(const Eigen::Vector2d& centre, const TruthLimits& limits) const;
    // The centres of truly clear discs, trying centres every `step_m` over the seen ground (in
    // raster order); empty when no disc of the vehicle's radius is truly clear anywhere in view.
    std::vector<Eigen::Vector2d> findClearDiscs(const TruthLimits& limits, double step_m = 0.05) const;

    double resolution() const { return resolution_; }
    int width() const { return width_; }
    int height() const { return height_; }
    // Raster pixels with a surface seen in them.
    std::size_t seenPixels() const;

private:
    struct Pixel {
        float min_height = 0, max_height = 0;  // above the true ground plane, metres
        float max_slope_deg = 0;
        std::int32_t highest_object = -1, steepest_object = -1;
        std::int32_t other_object = -1;  // an object other than the ground that fell here
        std::uint32_t samples = 0;  // image pixels that fell here
        bool seen = false;           // samples > 0 here or beside (closes gaps between image pixels)
    };
    const Pixel& at(int x, int y) const { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }

    Eigen::Vector3d up_, axis_a_, axis_b_;
    Eigen::Vector3d ground_centre_, ground_normal_;  // the true ground plane
    double resolution_ = 0.02;
    Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();  // horizontal place of pixel (0, 0)'s centre
    int width_ = 0, height_ = 0;
    std::vector<Pixel> pixels_;
};

}  // namespace landsite

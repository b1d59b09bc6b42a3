#include "landsite/synth/SceneLayout.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "SynthRandom.h"
#include "landsite/core/Units.h"

namespace landsite::synth {
namespace {

// Builds objects on the level ground below a camera at height H. Ground positions (x, y) are the
// camera's x and y; heights h are above the ground, so a ground point is (x, y, H - h).
class LayoutBuilder {
public:
    explicit LayoutBuilder(const SynthSpec& spec) : spec_(spec), up_(0.0, 0.0, -1.0) {}

    Eigen::Vector3d ground(double x, double y, double h = 0.0) const {
        return {x, y, spec_.camera_height_m - h};
    }
    static Eigen::Vector3d horizontal(double yaw_deg) {
        return {std::cos(radians(yaw_deg)), std::sin(radians(yaw_deg)), 0.0};
    }

    void addGround() {
        const Eigen::Vector3d axis = horizontal(spec_.ground_tilt_axis_deg);
        const Eigen::Vector3d normal =
            Eigen::AngleAxisd(radians(spec_.ground_tilt_deg), axis) * up_;
        SceneObject o = object(SurfaceLabel::Ground, "plane", "ground");
        o.centre = ground(0.0, 0.0);
        o.axes.col(0) = axis;
        o.axes.col(1) = normal.cross(axis).normalized();
        o.axes.col(2) = normal;
        o.top_normal = normal;
        o.slope_deg = spec_.ground_tilt_deg;
        layout_.ground_normal = normal;
        layout_.solids.push_back(solidOf(o));
        layout_.objects.push_back(o);
    }

    // A box standing on the level ground (or on `base_m` above it), turned by yaw.
    void addBox(SurfaceLabel label, const std::string& name, double x, double y, double length,
                double width, double height, double yaw_deg, double base_m = 0.0) {
        const Eigen::Vector3d a0 = horizontal(yaw_deg), a1 = horizontal(yaw_deg + 90.0);
        addOrientedBox(label, name, ground(x, y, base_m + height / 2), a0, a1, up_,
                       {length, width, height});
    }

    // A board whose top is tilted by tilt_deg about its width axis, its low edge on the ground and
    // the end at +length raised; centred above ground position (x, y).
    void addTiltedBoard(SurfaceLabel label, const std::string& name, double x, double y,
                        double length, double width, double thickness, double yaw_deg,
                        double tilt_deg) {
        const Eigen::Vector3d e1 = horizontal(yaw_deg), e2 = horizontal(yaw_deg + 90.0);
        const double s = std::sin(radians(tilt_deg)), c = std::cos(radians(tilt_deg));
        const Eigen::Vector3d a0 = c * e1 + s * up_;
        const Eigen::Vector3d a2 = -s * e1 + c * up_;
        // The lowest edge, local (-length/2, *, -thickness/2), touches the ground.
        const double centre_height = 0.5 * length * s + 0.5 * thickness * c;
        addOrientedBox(label, name, ground(x, y, centre_height), a0, e2, a2,
                       {length, width, thickness});
    }

    // A ramp: footprint length x width centred on ground (x, y), rising along yaw at slope_deg
    // from the ground at -length/2 to length * tan(slope) at +length/2, where a wall drops back.
    void addWedge(SurfaceLabel label, const std::string& name, double x, double y, double length,
                  double width, double slope_deg, double yaw_deg) {
        const Eigen::Vector3d e1 = horizontal(yaw_deg), e2 = horizontal(yaw_deg + 90.0);
        const double s = std::sin(radians(slope_deg)), c = std::cos(radians(slope_deg));
        const double top = length * std::tan(radians(slope_deg));
        const Eigen::Vector3d centre = ground(x, y);
        const Eigen::Vector3d top_normal = -s * e1 + c * up_;

        SceneObject o = object(label, "wedge", name);
        o.centre = centre;
        o.axes.col(0) = e1;
        o.axes.col(1) = e2;
        o.axes.col(2) = up_;
        o.size = {length, width, top};
        o.top_normal = top_normal;
        o.slope_deg = slope_deg;
        o.height_m = top;

        layout_.solids.push_back(solidOf(o));
        layout_.objects.push_back(o);
    }

    // Half of a barrel of radius r cut along its axis, lying on the cut face, centred on (x, y).
    void addHalfBarrel(const std::string& name, double x, double y, double length, double radius,
                       double yaw_deg) {
        const Eigen::Vector3d axis = horizontal(yaw_deg), across = horizontal(yaw_deg + 90.0);
        const Eigen::Vector3d origin = ground(x, y);
        SceneObject o = object(SurfaceLabel::Barrel, "half_cylinder", name);
        o.centre = origin;
        o.axes.col(0) = axis;
        o.axes.col(1) = across;
        o.axes.col(2) = up_;
        o.size = {length, 2 * radius, radius};
        o.top_normal = up_;
        o.slope_deg = 0.0;  // along the crest; the sides curve down to vertical
        o.height_m = radius;
        layout_.solids.push_back(solidOf(o));
        layout_.objects.push_back(o);
    }

    void addClearArea(const std::string& name, double x0, double y0, double x1, double y1) {
        layout_.clear_areas.push_back({name, {x0, y0}, {x1, y1}});
    }
    void addHole(double u, double v, double radius) { layout_.holes.push_back({u, v, radius}); }

    SceneLayout take() {
        for (const HoleRegion& h : spec_.holes) layout_.holes.push_back(h);
        layout_.up = up_;
        if (spec_.camera_pitch_deg > 0) pitchCamera(radians(spec_.camera_pitch_deg));
        return std::move(layout_);
    }

    // The ground position where the optical axis of the pitched camera meets the level ground
    // (straight ahead at 6 camera heights when it looks at the horizon or above).
    double aheadY() const {
        const double pitch = std::min(radians(spec_.camera_pitch_deg), std::atan(6.0));
        return -spec_.camera_height_m * std::tan(pitch);
    }

private:
    // Turning the camera up by `pitch` about its x axis turns the world the other way about the
    // camera centre: every solid, object and direction is rotated, nothing else changes (a plane's
    // offset n . x is the same for the turned n and x).
    void pitchCamera(double pitch) {
        const Eigen::Matrix3d r = Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitX()).toRotationMatrix();
        for (ConvexSolid& s : layout_.solids) s.rotate(r);
        for (SceneObject& o : layout_.objects) {
            o.centre = r * o.centre;
            o.axes = r * o.axes;
            o.top_normal = r * o.top_normal;
        }
        layout_.up = r * layout_.up;
        layout_.ground_normal = r * layout_.ground_normal;
    }

    SceneObject object(SurfaceLabel label, const std::string& shape, const std::string& name) const {
        SceneObject o;
        o.id = static_cast<int>(layout_.objects.size());
        o.label = label;
        o.shape = shape;
        o.name = name;
        return o;
    }

    void addOrientedBox(SurfaceLabel label, const std::string& name, const Eigen::Vector3d& centre,
                        const Eigen::Vector3d& a0, const Eigen::Vector3d& a1,
                        const Eigen::Vector3d& a2, const Eigen::Vector3d& size) {
        SceneObject o = object(label, "box", name);
        o.centre = centre;
        o.axes.col(0) = a0;
        o.axes.col(1) = a1;
        o.axes.col(2) = a2;
        o.size = size;
        o.top_normal = a2;
        o.slope_deg = degrees(std::acos(std::clamp(a2.dot(up_), -1.0, 1.0)));

        const Eigen::Vector3d half = 0.5 * size;
        double highest = -1e300;
        for (double u : {-1.0, 1.0})
            for (double v : {-1.0, 1.0})
                for (double w : {-1.0, 1.0}) {
                    const Eigen::Vector3d corner = centre + u * half[0] * a0 + v * half[1] * a1 + w * half[2] * a2;
                    highest = std::max(highest, spec_.camera_height_m + up_.dot(corner));
                }
        o.height_m = highest;
        layout_.solids.push_back(solidOf(o));
        layout_.objects.push_back(o);
    }

    const SynthSpec& spec_;
    Eigen::Vector3d up_;
    SceneLayout layout_;
};

void buildPallet(LayoutBuilder& b, const SynthSpec& spec) {
    b.addTiltedBoard(SurfaceLabel::Pallet, "pallet", spec.pallet_x_m, spec.pallet_y_m,
                     spec.pallet_length_m, spec.pallet_width_m, spec.pallet_thickness_m,
                     spec.pallet_yaw_deg, spec.tilt_deg);
}

// The obstacle field, laid out for the 3.2 x 2.4 m of ground that 640 x 480 sees from 2.44 m
// (lower cameras see its middle). Every obstacle keeps at least 0.15 m from the clear areas.
void buildObstacles(LayoutBuilder& b, const SynthSpec& spec) {
    b.addBox(SurfaceLabel::Box, "box 1", -1.05, -0.72, 0.45, 0.35, 0.30, 12.0);
    b.addBox(SurfaceLabel::Box, "box 2", 0.30, 0.85, 0.32, 0.30, 0.45, -20.0);
    b.addHalfBarrel("barrel 1", -0.95, 0.70, 0.85, 0.29, 0.0);
    b.addHalfBarrel("barrel 2", 1.20, 0.72, 0.85, 0.29, 90.0);
    b.addWedge(SurfaceLabel::Ramp, "ramp", 0.20, -0.78, 0.50, 0.45, 35.0, 0.0);
    b.addBox(SurfaceLabel::Step, "step", 1.50, -0.96, 1.40, 1.68, 0.15, 0.0);

    // Debris: bricks, stones and scrap scattered by the seed over a patch between the barrel and
    // box 2, none touching another.
    SynthRandom random(spec.seed, RandomStream::Layout);
    std::vector<Eigen::Vector3d> placed;  // x, y, radius
    for (int attempt = 0; placed.size() < 10 && attempt < 1000; ++attempt) {
        const double length = random.uniform(0.08, 0.20), width = random.uniform(0.06, 0.14);
        const double height = random.uniform(0.08, 0.14), yaw = random.uniform(0.0, 180.0);
        const double x = random.uniform(-0.35, -0.08), y = random.uniform(0.55, 1.10);
        const double radius = 0.5 * std::hypot(length, width);
        bool apart = true;
        for (const Eigen::Vector3d& p : placed)
            if (std::hypot(p.x() - x, p.y() - y) < p.z() + radius + 0.03) apart = false;
        if (!apart) continue;
        placed.emplace_back(x, y, radius);
        b.addBox(SurfaceLabel::Debris, "debris " + std::to_string(placed.size()), x, y, length, width,
                 height, yaw);
    }

    b.addClearArea("centre", -0.50, -0.32, 0.55, 0.25);
    b.addClearArea("left", -1.55, -0.35, -0.75, 0.25);
}

// A table (1.4 x 0.9 m top at 0.72 m on four legs) and a footbridge (a 2.4 x 1.0 m deck 1.1 m up
// on two walls) over open grass around where the camera looks, turned by the seed: ground is seen
// under both from an oblique camera, and a vehicle coming down there would meet the top.
void buildOverhang(LayoutBuilder& b, const SynthSpec& spec) {
    SynthRandom random(spec.seed, RandomStream::Layout);
    const double cy = b.aheadY();
    const double yaw = random.uniform(-30.0, 30.0);
    const Eigen::Vector3d along = LayoutBuilder::horizontal(yaw), across = LayoutBuilder::horizontal(yaw + 90.0);
    const Eigen::Vector2d table(random.uniform(-0.4, 0.0), cy + random.uniform(-0.3, 0.3));
    b.addBox(SurfaceLabel::Box, "table top", table.x(), table.y(), 1.4, 0.9, 0.04, yaw, 0.68);
    for (const double u : {-0.65, 0.65})
        for (const double v : {-0.4, 0.4}) {
            const Eigen::Vector3d leg = u * along + v * across;
            b.addBox(SurfaceLabel::Box, "table leg", table.x() + leg.x(), table.y() + leg.y(), 0.05, 0.05, 0.68, yaw);
        }
    const Eigen::Vector2d bridge(table.x() + 2.2, cy + random.uniform(-0.5, 0.5));
    b.addBox(SurfaceLabel::Box, "bridge deck", bridge.x(), bridge.y(), 1.0, 2.4, 0.12, yaw, 1.1);
    for (const double v : {-1.1, 1.1}) {
        const Eigen::Vector3d wall = v * across;
        b.addBox(SurfaceLabel::Box, "bridge wall", bridge.x() + wall.x(), bridge.y() + wall.y(), 1.0, 0.2, 1.1, yaw);
    }
    b.addClearArea("beside the table", table.x() - 2.2, table.y() - 0.9, table.x() - 1.2, table.y() + 0.9);
}

// A road 7 m wide running straight ahead (along -y) with 0.15 m kerbs, pavements beyond them and
// cars parked on it, placed by the seed: what a forward-looking camera over a street sees.
void buildRoad(LayoutBuilder& b, const SynthSpec& spec) {
    SynthRandom random(spec.seed, RandomStream::Layout);
    constexpr double kHalfWidth = 3.5, kLength = 40.0;
    for (const double side : {-1.0, 1.0}) {
        b.addBox(SurfaceLabel::Step, "kerb", side * (kHalfWidth + 0.075), -0.5 * kLength, 0.15, kLength, 0.15, 0.0);
        b.addBox(SurfaceLabel::Step, "pavement", side * (kHalfWidth + 1.65), -0.5 * kLength, 3.0, kLength, 0.15, 0.0);
    }
    // Cars: 4.3 x 1.8 x 1.45 m, parked along either kerb, one to three of them, and one ahead in the lane.
    const int parked = 1 + static_cast<int>(random.below(3));
    for (int k = 0; k < parked; ++k) {
        const double side = random.uniform() < 0.5 ? -1.0 : 1.0;
        const double y = -random.uniform(5.0, 16.0);
        b.addBox(SurfaceLabel::Box, "parked car", side * (kHalfWidth - 1.1), y, 1.8, 4.3, 1.45, 0.0);
    }
    b.addBox(SurfaceLabel::Box, "car ahead", random.uniform(-1.0, 1.0), -random.uniform(11.0, 18.0), 1.8, 4.3, 1.45,
             random.uniform(-5.0, 5.0));
    b.addClearArea("near lane", -1.5, -7.0, 1.5, -3.0);
}

void buildHoles(LayoutBuilder& b) {
    b.addHole(0.30, 0.35, 0.10);
    b.addHole(0.72, 0.30, 0.06);
    b.addHole(0.58, 0.72, 0.12);
    b.addHole(0.12, 0.82, 0.05);
}

}  // namespace

SceneLayout buildLayout(const SynthSpec& spec) {
    LayoutBuilder b(spec);
    b.addGround();
    switch (spec.scene) {
        case SynthSceneKind::Pallet: buildPallet(b, spec); break;
        case SynthSceneKind::Obstacles:
        case SynthSceneKind::Large: buildObstacles(b, spec); break;
        case SynthSceneKind::Holes: buildHoles(b); break;
        case SynthSceneKind::Overhang: buildOverhang(b, spec); break;
        case SynthSceneKind::Road: buildRoad(b, spec); break;
    }
    return b.take();
}

}  // namespace landsite::synth

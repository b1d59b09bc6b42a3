#include "landsite/synth/SurfaceTexture.h"

#include <algorithm>
#include <cmath>

namespace landsite::synth {
namespace {

Eigen::Vector3d baseColour(const SceneObject& object) {
    switch (object.label) {
        case SurfaceLabel::Ground: return {78, 112, 48};    // grass
        case SurfaceLabel::Pallet: return {168, 128, 82};   // pine
        case SurfaceLabel::Box: return {176, 146, 102};     // cardboard
        case SurfaceLabel::Barrel: return {122, 127, 133};  // steel
        case SurfaceLabel::Ramp: return {150, 146, 136};    // plywood / concrete
        case SurfaceLabel::Step: return {132, 124, 114};    // concrete
        case SurfaceLabel::Debris: {
            static constexpr double kPalette[3][3] = {{150, 70, 55}, {110, 95, 80}, {140, 110, 70}};
            const double* c = kPalette[object.id % 3];  // brick, rusty scrap, wood
            return {c[0], c[1], c[2]};
        }
        default: return {0, 0, 0};
    }
}

}  // namespace

double SurfaceTexture::shading(const Eigen::Vector3d& n) const {
    // Overcast light from above and a little to the left and top of the image.
    const Eigen::Vector3d toward_light = Eigen::Vector3d(-0.3, -0.4, -1.0).normalized();
    return 0.55 + 0.45 * std::max(0.0, n.dot(toward_light));
}

Eigen::Vector3d SurfaceTexture::material(const SceneObject& object, const Eigen::Vector3d& local) const {
    const Eigen::Vector3d base = baseColour(object);
    const double u = local.x(), v = local.y(), w = local.z();
    switch (object.label) {
        case SurfaceLabel::Ground: {
            // Tufts (about 12 cm), blades (about 1.5 cm) and bare soil where the tufts thin out.
            const double tuft = noise_.fractal(u * 8.0, v * 8.0, 1, 3);
            const double blade = noise_.fractal(u * 70.0, v * 70.0, 2, 2);
            Eigen::Vector3d grass(base.x() * (0.6 + 0.8 * tuft), base.y() * (0.55 + 0.9 * blade),
                                  base.z() * (0.6 + 0.8 * tuft));
            const Eigen::Vector3d soil(112, 88, 62);
            const double bare = std::clamp((0.38 - tuft) * 6.0, 0.0, 1.0);
            return grass * (1.0 - bare) + soil * (0.8 + 0.4 * blade) * bare;
        }
        case SurfaceLabel::Pallet: {
            // Deck boards 10 cm wide along the length with dark 1.5 cm gaps, grain along each board.
            const double across = v + 0.5 * object.size.y();
            const double in_board = std::fmod(across, 0.115);
            const double grain = 0.5 + 0.5 * std::sin((v * 260.0) + 7.0 * noise_.at(u * 4.0, v * 30.0, 3));
            const double knots = noise_.fractal(u * 25.0, v * 25.0, 4, 2);
            double f = 0.8 + 0.2 * grain + 0.25 * (knots - 0.5);
            if (in_board > 0.10) f *= 0.45;
            return base * f;
        }
        case SurfaceLabel::Box: {
            const double fibre = noise_.fractal3(u * 40.0, v * 40.0, w * 40.0, 3);
            double f = 0.8 + 0.4 * fibre;
            if (std::abs(v) < 0.025 && w > 0.0) f *= 0.75;  // tape along the top
            return base * f;
        }
        case SurfaceLabel::Barrel: {
            const double grime = noise_.fractal3(u * 20.0, v * 20.0, w * 20.0, 3);
            const double rust = noise_.at3(u * 60.0, v * 60.0, w * 60.0 + 5.0);
            Eigen::Vector3d c = base * (0.75 + 0.5 * grime);
            if (rust > 0.8) c = Eigen::Vector3d(150, 80, 40) * (0.8 + rust * 0.2);
            return c;
        }
        default: {
            const double grit = noise_.fractal3(u * 50.0, v * 50.0, w * 50.0 + 9.0, 3);
            return base * (0.75 + 0.5 * grit);
        }
    }
}

double SurfaceTexture::grain(const SceneObject& object, const Eigen::Vector3d& local) const {
    const Eigen::Vector3d q = local / grain_m_;
    // The ground is flat: 2D noise over its own coordinates is enough and twice as quick. Each
    // object reads the field at its own depth, so that two objects of one size differ.
    if (object.label == SurfaceLabel::Ground) return noise_.fractal(q.x(), q.y(), 101, 3);
    return noise_.fractal3(q.x(), q.y(), q.z() + 97.0 * object.id, 3);
}

Eigen::Vector3d SurfaceTexture::colour(const SceneObject& object, const Eigen::Vector3d& p,
                                       const Eigen::Vector3d& n) const {
    const Eigen::Vector3d local = object.axes.transpose() * (p - object.centre);
    Eigen::Vector3d rgb = material(object, local);
    // The grain darkens and brightens alike, keeping the material's colour on average.
    if (grain_m_ > 0.0) rgb *= 1.0 + 0.8 * (grain(object, local) - 0.5);
    return (rgb * shading(n)).cwiseMax(0.0).cwiseMin(255.0);
}

Eigen::Vector3d SurfaceTexture::plainColour(const SceneObject& object, const Eigen::Vector3d& n) const {
    return (baseColour(object) * shading(n)).cwiseMax(0.0).cwiseMin(255.0);
}

}  // namespace landsite::synth

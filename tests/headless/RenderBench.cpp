// landsite_render_bench [FRAMES [SAMPLES [MOST_POINTS]]]: frame times of the renderer on llvmpipe
// (or whatever EGL gives) for clouds of the thesis's size (214,971 points) and of 1 and 5 million
// points, made in memory; MOST_POINTS stops before the larger clouds.
// Prints one line per cloud and view; docs/performance.md ("Rendering") quotes the figures.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <random>

#include <epoxy/gl.h>

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/core/Timing.h"
#include "landsite/headless/OffscreenContext.h"
#include "landsite/render/Camera.h"
#include "landsite/render/Renderer.h"
#include "landsite/render/Shaders.h"

namespace {

using landsite::millisecondsSince;
using landsite::Scene;

// Rolling ground 3 m below a 640 x 480 camera (f = 500 px), `count` points spread evenly over the
// image (several a pixel for the large clouds), coloured like the image.
Scene makeScene(std::size_t count) {
    Scene scene;
    const int w = 640, h = 480;
    scene.image = landsite::Image(w, h);
    for (int i = 0; i < h; ++i)
        for (int j = 0; j < w; ++j) {
            const std::size_t k = scene.image.sampleIndex(i, j);
            const int v = 90 + static_cast<int>(60 * std::sin(i * 0.05) * std::cos(j * 0.04));
            scene.image.rgb[k] = static_cast<std::uint16_t>(v + 20);
            scene.image.rgb[k + 1] = static_cast<std::uint16_t>(v + 10);
            scene.image.rgb[k + 2] = static_cast<std::uint16_t>(v);
        }
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> uni(0.0, 1.0);
    scene.points.reserve(count);
    for (std::size_t n = 0; n < count; ++n) {
        const double px = uni(rng) * w, py = uni(rng) * h;
        const double u = (px - w / 2.0) / 500.0, v = (py - h / 2.0) / 500.0;
        const double z = 3.0 + 0.15 * std::sin(u * 9.0) + 0.1 * std::cos(v * 7.0) + 0.01 * uni(rng);
        landsite::Point p;
        p.x = static_cast<float>(u * z);
        p.y = static_cast<float>(v * z);
        p.z = static_cast<float>(z);
        p.i = static_cast<int>(py);
        p.j = static_cast<int>(px);
        const std::size_t k = scene.image.sampleIndex(p.i, p.j);
        p.r = scene.image.rgb[k];
        p.g = scene.image.rgb[k + 1];
        p.b = scene.image.rgb[k + 2];
        scene.points.push_back(p);
    }
    return scene;
}

// CPU time of the whole process (llvmpipe's rasteriser threads included), in ms: on a machine
// shared with other work it says what a frame costs better than the wall clock does.
double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
    const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
    const int samples = argc > 2 ? std::atoi(argv[2]) : 4;
    const std::size_t most = argc > 3 ? std::strtoull(argv[3], nullptr, 10) : 5000000;
    const int width = 1280, height = 960;
    try {
        landsite::OffscreenContext context(landsite::OffscreenOptions{width, height, samples});
        landsite::Renderer renderer(landsite::shaderDirOverride());
        std::printf("renderer: %s, %dx%d, %dx MSAA, %d frames each\n", context.glRenderer().c_str(), width,
                    height, samples, frames);
        for (std::size_t count : {std::size_t{214971}, std::size_t{1000000}, std::size_t{5000000}}) {
            if (count > most) break;
            const Scene scene = makeScene(count);
            landsite::AnalysisOptions options;
            const landsite::GridAnalysis analysis = landsite::analyzeScene(scene, options);
            auto t = std::chrono::steady_clock::now();
            renderer.setScene(scene, analysis);
            glFinish();
            const double upload = millisecondsSince(t);
            landsite::ViewState view;
            view.home = view.camera = landsite::fitCameraToScene(scene, float(width) / height);
            view.camera.pitch = -25.0f;
            view.camera.yaw = 20.0f;
            for (int c = 0; c < 10; ++c) view.selection.insert({12, 10 + c});
            struct Case {
                const char* name;
                landsite::ViewMode mode;
                bool planes;
                int max_points;
            };
            for (const Case& kase : {Case{"2d+overlay", landsite::ViewMode::View2D, true, 0},
                                     Case{"3d points", landsite::ViewMode::View3D, false, 0},
                                     Case{"3d points+planes", landsite::ViewMode::View3D, true, 0},
                                     Case{"3d budget 500k", landsite::ViewMode::View3D, true, 500000}}) {
                if (kase.max_points > 0 && count <= static_cast<std::size_t>(kase.max_points)) continue;
                view.mode = kase.mode;
                view.show_planes = kase.planes;
                view.max_points = kase.max_points;
                renderer.draw(view, width, height);  // warm-up: shader variants, buffers
                glFinish();
                double total = 0, worst = 0;
                const double cpu0 = processCpuMs();
                for (int f = 0; f < frames; ++f) {
                    t = std::chrono::steady_clock::now();
                    renderer.draw(view, width, height);
                    glFinish();
                    const double ms = millisecondsSince(t);
                    total += ms;
                    worst = std::max(worst, ms);
                }
                const double cpu = (processCpuMs() - cpu0) / frames;
                t = std::chrono::steady_clock::now();
                renderer.pick(view, width, height, width / 2, height / 2);
                const double pick = millisecondsSince(t);
                std::printf("%9zu points  %-17s mean %8.2f ms  max %8.2f ms  cpu %8.2f ms  pick %7.2f ms  "
                            "upload %7.1f ms\n",
                            count, kase.name, total / frames, worst, cpu, pick, upload);
            }
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "landsite_render_bench: %s\n", e.what());
        return 1;
    }
    return 0;
}

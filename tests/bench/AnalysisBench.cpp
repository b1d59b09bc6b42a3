// The thesis's informal speed test (Tables 2 and 3) for the analysis of chapter IV, and the grids
// beyond it that show the cost does not grow with the number of cells. Run from the build folder:
//   tests/bench/landsite_bench_analysis --benchmark_counters_tabular=true
//
// The thesis's data sets are not available, so each is stood in for by a generated cloud of the
// same point count: a 640 x 480 view, from 3 m, of ground sloping 5 degrees with three boxes on it,
// stereo-like noise on 1/z (1.8 mm of depth at 3 m), and exactly N pixels (chosen at random) with
// a point, in row-major order as a stereo matcher writes them. 214,971 points cover 70% of pixels.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/analysis/ElevationMap.h"
#include "landsite/analysis/FootprintMap.h"
#include "landsite/analysis/GridBinning.h"
#include "landsite/core/Units.h"
#include "landsite/synth/SyntheticScene.h"

namespace landsite {
namespace {

constexpr int kWidth = 640, kHeight = 480;
constexpr double kFocal = 500, kCx = 319.5, kCy = 239.5, kBaseline = 0.12;

struct Box {
    int x0, x1, y0, y1;  // pixels
    double height_m;
};
constexpr Box kBoxes[] = {{80, 190, 300, 400, 0.40}, {400, 470, 60, 150, 0.25}, {300, 330, 250, 420, 0.15}};

Scene makeScene(int point_count) {
    Scene scene;
    scene.timestamp = 1234567890;
    scene.image = Image(kWidth, kHeight);
    // Exactly point_count pixels, the first of a seeded shuffle, then back into row-major order.
    std::vector<int> pixels(kWidth * kHeight);
    std::iota(pixels.begin(), pixels.end(), 0);
    std::mt19937 rng(20090601u + point_count);
    for (int k = 0; k < point_count; ++k) {
        std::uniform_int_distribution<int> pick(k, static_cast<int>(pixels.size()) - 1);
        std::swap(pixels[k], pixels[pick(rng)]);
    }
    pixels.resize(point_count);
    std::sort(pixels.begin(), pixels.end());

    const double tilt = radians(5.0);
    const double nx = std::sin(tilt), nz = std::cos(tilt), h = 3.0 * nz;  // ground n . X = h
    std::normal_distribution<double> noise(0.0, 2e-4);                    // on 1/z, per metre
    scene.points.reserve(pixels.size());
    for (const int pixel : pixels) {
        const int i = pixel / kWidth, j = pixel % kWidth;
        const double u = (j - kCx) / kFocal, v = (i - kCy) / kFocal;
        double offset = h;
        for (const Box& b : kBoxes)
            if (j >= b.x0 && j < b.x1 && i >= b.y0 && i < b.y1) offset = h - b.height_m;
        const double z = 1.0 / ((nx * u + nz) / offset + noise(rng));
        Point p;
        p.x = static_cast<float>(u * z);
        p.y = static_cast<float>(v * z);
        p.z = static_cast<float>(z);
        p.r = p.g = p.b = 100;
        p.i = i;
        p.j = j;
        p.d = static_cast<std::int32_t>(std::lround(kFocal * kBaseline / z * 256));  // Triclops-like units
        scene.points.push_back(p);
    }
    return scene;
}

const Scene& sceneOf(int point_count) {
    static std::map<int, Scene> scenes;  // built once per size, outside the timed loop
    auto it = scenes.find(point_count);
    if (it == scenes.end()) it = scenes.emplace(point_count, makeScene(point_count)).first;
    return it->second;
}

// Analysis time in milliseconds from Tables 2 (15 x 15) and 3 (30 x 30), 2.66 GHz, one thread.
double thesisMilliseconds(int points, int grid) {
    const std::map<int, std::pair<double, double>> table = {
        {68110, {63, 235}}, {95994, {125, 438}}, {120612, {297, 985}}, {214971, {828, 3265}}};
    const auto it = table.find(points);
    if (it == table.end()) return 0;
    return grid == 15 ? it->second.first : grid == 30 ? it->second.second : 0;
}

// Args: point count, grid side, threads, fit method. A new result each time, as the CLI does.
void BM_AnalyzeScene(benchmark::State& state) {
    const int points = static_cast<int>(state.range(0)), grid = static_cast<int>(state.range(1));
    const Scene& scene = sceneOf(points);
    AnalysisOptions options;
    options.rows = options.cols = grid;
    options.threads = static_cast<int>(state.range(2));
    options.fit = static_cast<FitMethod>(state.range(3));
    int safe = 0;
    for (auto _ : state) {
        GridAnalysis analysis = analyzeScene(scene, options);
        safe = analysis.count(Verdict::Safe);
        benchmark::DoNotOptimize(analysis.cells.data());
    }
    state.SetLabel(toString(options.fit));
    state.counters["points"] = points;
    state.counters["cells"] = grid * grid;
    state.counters["safe"] = safe;
    state.counters["ns_per_point"] =
        benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsIterationInvariantRate |
                                                            benchmark::Counter::kInvert);
    if (const double thesis = thesisMilliseconds(points, grid); thesis > 0) state.counters["thesis_ms"] = thesis;
}

void tableArguments(benchmark::internal::Benchmark* b) {
    const int disparity = static_cast<int>(FitMethod::Disparity);
    for (const int threads : {1, 2})
        for (const int grid : {15, 30, 60, 120})
            for (const int points : {68110, 95994, 120612, 214971}) b->Args({points, grid, threads, disparity});
    // The other fits at the thesis's largest case.
    for (const int threads : {1, 2})
        for (const FitMethod fit : {FitMethod::Tls, FitMethod::Ols})
            for (const int grid : {30, 120}) b->Args({214971, grid, threads, static_cast<int>(fit)});
}
BENCHMARK(BM_AnalyzeScene)
    ->ArgNames({"points", "grid", "threads", "fit"})
    ->Apply(tableArguments)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Into one result reused from frame to frame, as a viewer does: no allocation once warm.
void BM_AnalyzeSceneReused(benchmark::State& state) {
    const int points = static_cast<int>(state.range(0)), grid = static_cast<int>(state.range(1));
    const Scene& scene = sceneOf(points);
    AnalysisOptions options;
    options.rows = options.cols = grid;
    options.threads = static_cast<int>(state.range(2));
    GridAnalysis analysis;
    for (auto _ : state) {
        analyzeScene(scene, options, analysis);
        benchmark::DoNotOptimize(analysis.cells.data());
    }
    state.counters["cells"] = grid * grid;
    if (const double thesis = thesisMilliseconds(points, grid); thesis > 0) state.counters["thesis_ms"] = thesis;
}
BENCHMARK(BM_AnalyzeSceneReused)
    ->ArgNames({"points", "grid", "threads"})
    ->ArgsProduct({{214971}, {15, 30, 60, 120}, {1, 2}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The counting sort alone.
void BM_GridBinning(benchmark::State& state) {
    const Scene& scene = sceneOf(static_cast<int>(state.range(0)));
    const int grid = static_cast<int>(state.range(1));
    for (auto _ : state) {
        GridBinning binning(scene, grid, grid);
        benchmark::DoNotOptimize(binning.cellSize(0, 0));
    }
}
BENCHMARK(BM_GridBinning)->ArgNames({"points", "grid"})->Args({214971, 30})->Args({214971, 120})->Unit(benchmark::kMillisecond);

// The landing decision's stages alone, on the ground frame, noise and map the whole analysis
// found: the elevation map's pass over the points, and the footprints over the map's cells.
struct MapStage {
    AnalysisOptions options;
    GridAnalysis analysis;
    DepthNoise noise;
    ElevationMapOptions map_options;
};

const MapStage& mapStageOf(int point_count) {
    static std::map<int, MapStage> stages;
    auto it = stages.find(point_count);
    if (it == stages.end()) {
        MapStage stage;
        stage.analysis = analyzeScene(sceneOf(point_count), stage.options);
        stage.noise = stage.analysis.elevation.noise;
        stage.map_options.resolution_m = stage.analysis.elevation.resolution_m;
        stage.map_options.max_height_m = stage.analysis.ground.camera_height_m;
        it = stages.emplace(point_count, std::move(stage)).first;
    }
    return it->second;
}

void BM_ElevationMap(benchmark::State& state) {
    const int points = static_cast<int>(state.range(0));
    const Scene& scene = sceneOf(points);
    const MapStage& stage = mapStageOf(points);
    ElevationMap map;
    for (auto _ : state) {
        buildElevationMap(scene, stage.analysis.ground, stage.noise, stage.map_options, map, stage.analysis.camera);
        benchmark::DoNotOptimize(map.mean_m.data());
    }
    state.counters["map_cells"] = static_cast<double>(map.size());
}
BENCHMARK(BM_ElevationMap)->ArgNames({"points"})->Arg(214971)->Unit(benchmark::kMillisecond);

void BM_Footprints(benchmark::State& state) {
    const MapStage& stage = mapStageOf(static_cast<int>(state.range(0)));
    FootprintMap footprints;
    for (auto _ : state) {
        evaluateFootprints(stage.analysis.elevation, stage.options, footprints);
        benchmark::DoNotOptimize(footprints.p_safe.data());
    }
    state.counters["map_cells"] = static_cast<double>(footprints.size());
}
BENCHMARK(BM_Footprints)->ArgNames({"points"})->Arg(214971)->Unit(benchmark::kMillisecond);

// A forward-looking camera over a road (the evaluation suite's road family: 1.6 m up, pitched 81
// degrees, B 0.54 m, depth to 20 m), analysed with the scene's true vertical. Its ground spans
// about 24 x 18 m, so the map has about 170,000 cells against the downward view's 5,600, most of
// them empty: what an oblique or forward view costs.
struct ForwardView {
    Scene scene;
    AnalysisOptions options;
};

const ForwardView& forwardView() {
    static const ForwardView view = [] {
        SynthSpec spec;
        spec.scene = SynthSceneKind::Road;
        spec.camera_height_m = 1.6;
        spec.camera_pitch_deg = 81.0;
        spec.baseline_m = 0.54;
        spec.max_depth_m = 20.0;
        SyntheticScene synthetic = makeScene(spec);
        ForwardView v;
        v.scene = std::move(synthetic.scene);
        v.options.up = synthetic.truth.up;
        v.options.threads = 1;
        return v;
    }();
    return view;
}

void BM_AnalyzeForwardView(benchmark::State& state) {
    const ForwardView& view = forwardView();
    std::size_t sites = 0, map_cells = 0;
    for (auto _ : state) {
        const GridAnalysis a = analyzeScene(view.scene, view.options);
        sites = a.sites.size();
        map_cells = a.elevation.size();
        benchmark::DoNotOptimize(a.footprints.p_safe.data());
    }
    state.counters["points"] = static_cast<double>(view.scene.points.size());
    state.counters["map_cells"] = static_cast<double>(map_cells);
    state.counters["sites"] = static_cast<double>(sites);
}
BENCHMARK(BM_AnalyzeForwardView)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FootprintsForwardView(benchmark::State& state) {
    const ForwardView& view = forwardView();
    static const GridAnalysis analysis = analyzeScene(view.scene, view.options);
    FootprintMap footprints;
    for (auto _ : state) {
        evaluateFootprints(analysis.elevation, view.options, footprints);
        benchmark::DoNotOptimize(footprints.p_safe.data());
    }
    state.counters["map_cells"] = static_cast<double>(footprints.size());
}
BENCHMARK(BM_FootprintsForwardView)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace landsite

// Frames per second of the capture path: a frame from the simulated rig (rendered once, different
// sensor noise each frame, so capture costs what a camera's copy would), rectification, matching,
// reprojection and the grid analysis, at 640x480 like the Bumblebee. Run:
//   build/tests/bench/landsite_bench_stereo --benchmark_counters_tabular=true
#include <time.h>

#include <chrono>
#include <filesystem>
#include <memory>

#include <benchmark/benchmark.h>

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/capture/ReplayFrameSource.h"
#include "landsite/capture/SimRigFrameSource.h"
#include "landsite/core/Timing.h"
#include "landsite/stereo/StereoPipeline.h"

namespace landsite {
namespace {

struct Variant {
    MatcherKind kind;
    SgbmMode mode;
    bool lr_check;
    double plain_texture = -1;  // the plain-area check (MatcherOptions): tuned, 0 off, or on at this level
};

StereoOptions optionsFor(const Variant& v) {
    StereoOptions o;
    o.matcher.kind = v.kind;
    o.matcher.sgbm_mode = v.mode;
    o.matcher.lr_tolerance = v.lr_check ? 1.0 : -1.0;
    o.matcher.plain_texture = v.plain_texture;
    return o;
}

// CPU time of the whole process, every thread: on a machine shared with other work it says what a
// frame costs better than the wall clock does.
double processCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

// Per-stage milliseconds as counters averaged over the iterations; fps as a rate.
void addCounters(benchmark::State& state, double capture, double rectify, double match, double reproject,
                 double analyse, double points, double cpu) {
    const double n = static_cast<double>(state.iterations());
    state.counters["cpu_ms"] = cpu / n;
    state.counters["capture_ms"] = capture / n;
    state.counters["rectify_ms"] = rectify / n;
    state.counters["match_ms"] = match / n;
    state.counters["reproject_ms"] = reproject / n;
    state.counters["analyse_ms"] = analyse / n;
    state.counters["points"] = points / n;
    state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
}

// Capture, stereo and analysis of one frame per iteration, with each stage's time as counters.
void timeFrames(benchmark::State& state, FrameSource& source, const StereoPipeline& pipeline) {
    const AnalysisOptions analysis;
    double capture = 0, rectify = 0, match = 0, reproject = 0, analyse = 0, points = 0;
    const double cpu_start = processCpuMs();
    for (auto _ : state) {
        auto t = std::chrono::steady_clock::now();
        const auto frame = source.next();
        capture += millisecondsSince(t);
        const StereoResult r = pipeline.process(frame->left, frame->right, frame->timestamp);
        t = std::chrono::steady_clock::now();
        const GridAnalysis a = analyzeScene(r.scene, analysis);
        analyse += millisecondsSince(t);
        benchmark::DoNotOptimize(a.cells.data());
        rectify += r.times.rectify_ms;
        match += r.times.match_ms;
        reproject += r.times.reproject_ms;
        points += static_cast<double>(r.scene.points.size());
    }
    addCounters(state, capture, rectify, match, reproject, analyse, points, processCpuMs() - cpu_start);
}

void captureStereoAnalysis(benchmark::State& state, Variant variant) {
    SimRigOptions sim;
    sim.repeat = true;
    SimRigFrameSource source(sim);
    (void)source.next();  // renders the scene once; every later frame only adds sensor noise
    const StereoPipeline pipeline(*source.calibration(), optionsFor(variant));
    timeFrames(state, source, pipeline);
}

BENCHMARK_CAPTURE(captureStereoAnalysis, bm, Variant{MatcherKind::Bm, SgbmMode::Hh, true})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(captureStereoAnalysis, bm_no_lr, Variant{MatcherKind::Bm, SgbmMode::Hh, false})->Unit(benchmark::kMillisecond)->UseRealTime();
// capture's default with the plain-area check that BM leaves off: what the check costs a frame.
BENCHMARK_CAPTURE(captureStereoAnalysis, bm_no_lr_plain, Variant{MatcherKind::Bm, SgbmMode::Hh, false, 1.5})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(captureStereoAnalysis, sgbm_hh, Variant{MatcherKind::Sgbm, SgbmMode::Hh, true})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(captureStereoAnalysis, sgbm_hh_no_plain, Variant{MatcherKind::Sgbm, SgbmMode::Hh, true, 0})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(captureStereoAnalysis, sgbm_3way, Variant{MatcherKind::Sgbm, SgbmMode::ThreeWay, true})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(captureStereoAnalysis, sgbm_3way_no_lr, Variant{MatcherKind::Sgbm, SgbmMode::ThreeWay, false})->Unit(benchmark::kMillisecond)->UseRealTime();

// A real outdoor pair, 1344x372 (KIT Karlsruhe), read from disk each frame as a replay would.
void karlsruheReplay(benchmark::State& state, Variant variant) {
    const std::filesystem::path folder = std::filesystem::path(LANDSITE_SOURCE_DIR) / ".." / "shared" / "data" / "karlsruhe";
    if (!std::filesystem::exists(folder)) {
        state.SkipWithError("no shared data");
        return;
    }
    ReplayFrameSource source(folder, /*loop=*/true);
    StereoOptions options = optionsFor(variant);
    options.max_depth = 40;  // a road scene
    options.matcher.num_disparities = 96;
    const StereoPipeline pipeline(*source.calibration(), options);
    timeFrames(state, source, pipeline);
}

BENCHMARK_CAPTURE(karlsruheReplay, bm, Variant{MatcherKind::Bm, SgbmMode::Hh, true})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(karlsruheReplay, sgbm_3way, Variant{MatcherKind::Sgbm, SgbmMode::ThreeWay, true})->Unit(benchmark::kMillisecond)->UseRealTime();

// The simulated rig's own cost: ray casting both views of a new height.
void simRigRender(benchmark::State& state) {
    double height = 2.44;
    for (auto _ : state) {
        SimRigOptions sim;
        sim.heights = {height};
        height += 0.001;
        SimRigFrameSource source(sim);
        benchmark::DoNotOptimize(source.next());
    }
}
BENCHMARK(simRigRender)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace landsite

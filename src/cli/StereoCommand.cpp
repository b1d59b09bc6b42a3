// landsite stereo LEFT RIGHT --calib FILE -o SCENE.ppm: one stereo pair on disk becomes a data set,
// as the thesis's Bumblebee turned a capture into a Cloud.
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>
#include <string>

#include "Commands.h"
#include "StereoFlags.h"
#include "landsite/core/Error.h"
#include "landsite/io/InputFile.h"
#include "landsite/io/DataSet.h"
#include "landsite/io/OutputSet.h"
#include "landsite/stereo/DisparityScores.h"
#include "landsite/stereo/ImageFile.h"
#include "landsite/stereo/Pfm.h"

namespace landsite::cli {
namespace {

struct StereoArgs {
    std::string left, right, calib, output, disparity, truth, mask;
    StereoFlags flags;
    bool force = false;
    bool quiet = false;
    bool allow_empty = false;
};

std::string sizeText(const cv::Mat& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

void printScores(const DisparityScores& s) {
    std::printf("ground truth: %d non-occluded pixels\n", s.evaluated);
    std::printf("  bad 0.5 px %5.1f%%   bad 1 px %5.1f%%   bad 2 px %5.1f%%   MAE %.2f px\n", 100 * s.bad_half,
                100 * s.bad_1, 100 * s.bad_2, s.mae);
    std::printf("  coverage %5.1f%%   within 5%% of true depth %5.1f%%   wrong points %4.1f%%\n", 100 * s.coverage,
                100 * s.depth_within_5, 100 * s.wrong_points);
}

void runStereo(const StereoArgs& a) {
    const StereoOptions options = a.flags.resolve();  // bad flags fail before any work
    if (a.output.empty() && a.disparity.empty() && a.truth.empty())
        throw OptionsError("nothing to do: give -o SCENE.ppm (or --disparity, --truth)");
    if (!a.truth.empty() && options.reference != ReferenceView::Left)
        throw OptionsError("--truth: Middlebury's disp0GT is the left view's; add --reference left");
    if (!a.mask.empty() && a.truth.empty()) throw OptionsError("--mask needs --truth");
    const NamedPath inputs[] = {{"left image", a.left}, {"right image", a.right}, {"--calib", a.calib},
                                {"--truth", a.truth}, {"--mask", a.mask}};
    const NamedPath outputs[] = {{"-o", a.output}, {"--disparity", a.disparity}};
    checkOutputsApart(inputs, outputs);
    checkOutputs(outputs, a.force);

    const StereoCalibration calibration = readStereoCalibration(a.calib);
    const cv::Mat left = readImageFile(a.left);
    const cv::Mat right = readImageFile(a.right);
    if (left.size() != right.size())
        throw InputError(a.left + " is " + sizeText(left) + " but " + a.right + " is " + sizeText(right));

    const StereoPipeline pipeline(calibration, options);
    const StereoResult result = pipeline.process(left, right, static_cast<std::int64_t>(std::time(nullptr)));
    // A thin cloud is refused before anything is written: it is a set-up gone wrong, and an
    // empty data set that looks like a success hides it.
    if (!a.allow_empty && !a.output.empty())
        if (const std::string why = thinCloudReason(result, pipeline.options()); !why.empty())
            throw InputError(why + " (--allow-empty writes it anyway)");

    {
        OutputSet files(a.force);  // the data set and the disparity together, or neither
        if (!a.output.empty()) files.add(a.output, formatDataSet(result.scene));
        if (!a.disparity.empty()) files.add(a.disparity, formatPfm(result.disparity));
        files.place();
    }

    if (!a.quiet) {
        const Scene& s = result.scene;
        float nearest = INFINITY, farthest = 0;
        for (const Point& p : s.points) {
            nearest = std::min(nearest, p.z);
            farthest = std::max(farthest, p.z);
        }
        std::printf("%zu points from a %dx%d %s image (%.1f%% of its pixels)", s.points.size(), s.width(), s.height(),
                    toString(options.reference), 100.0 * s.points.size() / std::max(1, s.width() * s.height()));
        if (!s.points.empty()) std::printf(", depth %.2f to %.2f m", nearest, farthest);
        std::printf("\n%s%s, %d disparities; rectify %.1f ms, match %.1f ms, reproject %.1f ms\n",
                    toString(options.matcher.kind),
                    options.matcher.kind == MatcherKind::Sgbm
                        ? (std::string(" (") + toString(options.matcher.sgbm_mode) + ")").c_str()
                        : "",
                    pipeline.options().matcher.num_disparities, result.times.rectify_ms, result.times.match_ms,
                    result.times.reproject_ms);
        if (!a.output.empty()) std::printf("wrote %s\n", a.output.c_str());
    }

    if (!a.truth.empty()) {
        const cv::Mat truth = readPfm(a.truth);
        cv::Mat mask;
        if (!a.mask.empty()) {
            mask = readGreyImageFile(a.mask);
        } else {
            mask = cv::Mat(truth.size(), CV_8U, cv::Scalar(255));  // every pixel with a finite truth
        }
        if (truth.channels() != 1) throw InputError(a.truth + ": ground truth must have one channel (Pf)");
        if (truth.size() != result.disparity.size())
            throw InputError(a.truth + " is " + sizeText(truth) + " but the images are " + sizeText(left));
        if (mask.size() != truth.size()) throw InputError(a.mask + " is " + sizeText(mask) + ", not " + sizeText(truth));
        printScores(scoreDisparity(result.disparity, truth, mask, pipeline.geometry(left.size())));
    }
}

}  // namespace

void addStereoCommand(CLI::App& app) {
    auto args = std::make_shared<StereoArgs>();
    CLI::App* cmd = app.add_subcommand("stereo", "turn a stereo pair into a data set (rectify, match, reproject)");
    cmd->add_option("left", args->left, "left image")->required();
    cmd->add_option("right", args->right, "right image")->required();
    cmd->add_option("--calib", args->calib,
                    "calibration: OpenCV YAML/XML (landsite calibrate, stereoCalibrate) or Middlebury calib.txt")
        ->required();
    cmd->add_option("-o,--output", args->output, "data set to write (.ppm with the points)");
    addStereoFlags(cmd, args->flags, StereoProfile::SinglePair);
    cmd->add_option("--disparity", args->disparity, "also write the reference view's disparity (PFM, pixels)");
    cmd->add_option("--truth", args->truth, "score against a ground-truth disparity of the left view (PFM)");
    cmd->add_option("--mask", args->mask, "with --truth: the non-occlusion mask (255 = scored)");
    cmd->add_flag("--force", args->force, "replace output files that exist");
    cmd->add_flag("--allow-empty", args->allow_empty,
                  "write the data set even when it holds fewer points than 1 % of the image's pixels");
    cmd->add_flag("-q,--quiet", args->quiet, "no summary on stdout");
    cmd->callback([args] { runStereo(*args); });
}

}  // namespace landsite::cli

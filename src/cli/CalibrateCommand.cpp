// landsite calibrate: a stereo calibration from chessboard pairs, written as the YAML that
// `stereo` and `capture` read (OpenCV's stereo_calib sample, as a command).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "AnalysisFlags.h"
#include "Commands.h"
#include "landsite/capture/ReplayFrameSource.h"
#include "landsite/core/Error.h"
#include "landsite/io/InputFile.h"
#include "landsite/io/OutputSet.h"
#include "landsite/stereo/ChessboardCalibration.h"
#include "landsite/stereo/ImageFile.h"

namespace landsite::cli {
namespace {

namespace fs = std::filesystem;

struct CalibrateArgs {
    std::vector<std::string> inputs;
    std::string output;
    std::string board = "9x6";
    double square = 0.025;
    bool force = false;
};

// An OpenCV image list (stereo_calib.xml): names in pairs, left then right, relative to the file.
std::vector<std::pair<fs::path, fs::path>> readImageList(const fs::path& list) {
    requireRegularFile(list, "an image list");
    cv::FileStorage fs;
    try {
        fs.open(list.string(), cv::FileStorage::READ);
    } catch (const cv::Exception&) {
    }
    if (!fs.isOpened()) throw InputError(list.string() + ": not an OpenCV image list (XML/YAML)");
    const cv::FileNode node = fs.getFirstTopLevelNode();
    if (node.type() != cv::FileNode::SEQ)
        throw InputError(list.string() + ": its first entry should be the list of image names");
    std::vector<fs::path> names;
    for (const cv::FileNode& n : node) names.push_back(list.parent_path() / static_cast<std::string>(n));
    if (names.size() % 2 != 0) throw InputError(list.string() + ": lists an odd number of images (pairs: left, right)");
    std::vector<std::pair<fs::path, fs::path>> pairs;
    for (std::size_t k = 0; k < names.size(); k += 2) pairs.emplace_back(names[k], names[k + 1]);
    return pairs;
}

std::vector<std::pair<fs::path, fs::path>> pairsFrom(const std::vector<std::string>& inputs) {
    if (inputs.size() == 1 && fs::is_directory(inputs[0])) {
        std::vector<std::pair<fs::path, fs::path>> pairs;
        for (const ReplayItem& item : listReplayItems(inputs[0]))
            if (item.dataset.empty()) pairs.emplace_back(item.left, item.right);
        return pairs;
    }
    if (inputs.size() == 1) return readImageList(inputs[0]);
    if (inputs.size() % 2 != 0)
        throw OptionsError("give a folder, an image list, or images in pairs (left right left right ...)");
    std::vector<std::pair<fs::path, fs::path>> pairs;
    for (std::size_t k = 0; k < inputs.size(); k += 2) pairs.emplace_back(inputs[k], inputs[k + 1]);
    return pairs;
}

void runCalibrate(const CalibrateArgs& a) {
    ChessboardOptions options;
    std::tie(options.board.width, options.board.height) = parseGrid(a.board, "--board");
    options.square = a.square;
    options.check();
    std::vector<NamedPath> inputs;
    for (const std::string& in : a.inputs) inputs.push_back({"input", in});
    const NamedPath outputs[] = {{"-o", a.output}};
    checkOutputsApart(inputs, outputs);
    checkOutputs(outputs, a.force);

    std::vector<ChessboardPair> pairs;
    for (const auto& [left, right] : pairsFrom(a.inputs))
        pairs.push_back({readImageFile(left), readImageFile(right),
                         left.filename().string() + " + " + right.filename().string()});
    const ChessboardCalibration result = calibrateFromChessboards(pairs, options);
    writeStereoCalibration(result.calibration, a.output, a.force);

    const StereoCalibration& c = result.calibration;
    std::printf("board %dx%d inner corners, squares of %g m: found in %zu of %zu pairs\n", options.board.width,
                options.board.height, options.square, result.used.size(), pairs.size());
    for (const std::string& s : result.skipped) std::printf("  skipped %s (board not found in both views)\n", s.c_str());
    std::printf("RMS reprojection error: %.3f px stereo (left %.3f, right %.3f)\n", result.rms, result.left_rms,
                result.right_rms);
    std::printf("rectified epipolar error: mean %.3f px, largest %.3f px\n", result.epipolar_mean, result.epipolar_max);
    std::printf("f %.1f px, baseline %.4f m; wrote %s\n", c.geometry().f, c.geometry().baseline, a.output.c_str());
}

}  // namespace

void addCalibrateCommand(CLI::App& app) {
    auto args = std::make_shared<CalibrateArgs>();
    CLI::App* cmd = app.add_subcommand("calibrate", "stereo calibration from chessboard pairs (writes the YAML stereo reads)");
    cmd->add_option("inputs", args->inputs,
                    "a folder of pairs (left*/right*, ...), an OpenCV image list (stereo_calib.xml), or LEFT RIGHT ...")
        ->required();
    cmd->add_option("-o,--output", args->output, "calibration file to write (.yml)")->required();
    cmd->add_option("--board", args->board, "inner corners of the chessboard, COLSxROWS")->capture_default_str();
    cmd->add_option("--square", args->square, "side of a chessboard square, metres (sets the unit of depth)")
        ->capture_default_str();
    cmd->add_flag("--force", args->force, "replace the output file if it exists");
    cmd->callback([args] { runCalibrate(*args); });
}

}  // namespace landsite::cli

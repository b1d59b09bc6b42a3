// landsite convert IN OUT: a scene from one format to another (the thesis's data set, PCD, PLY),
// written as every output is: in full or not at all, never over a file without --force.
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "Commands.h"
#include "landsite/core/Error.h"
#include "landsite/io/DataSet.h"
#include "landsite/io/OutputSet.h"
#include "landsite/io/PointCloudFile.h"

namespace landsite::cli {
namespace {

struct ConvertArgs {
    std::string input, output, format;
    bool force = false;
};

// The output's format: --to, else its extension.
CloudFormat outputFormat(const ConvertArgs& a) {
    std::string kind = a.format;
    if (kind.empty()) {
        kind = std::filesystem::path(a.output).extension().string();
        if (!kind.empty()) kind.erase(0, 1);
    }
    std::transform(kind.begin(), kind.end(), kind.begin(), [](unsigned char c) { return std::tolower(c); });
    if (kind == "ppm" || kind == "dataset") return CloudFormat::DataSet;
    if (kind == "pcd") return CloudFormat::Pcd;
    if (kind == "ply") return CloudFormat::Ply;
    throw OptionsError("the output's format: give --to ppm|pcd|ply or a name ending .ppm, .pcd or .ply, not '" +
                       a.output + "'");
}

void runConvert(const ConvertArgs& a) {
    const CloudFormat format = outputFormat(a);
    {
        const NamedPath inputs[] = {{"input", a.input}};
        const NamedPath outputs[] = {{"output", a.output}};
        checkOutputsApart(inputs, outputs);
        checkOutputs(outputs, a.force);
    }
    const Scene scene = readScene(a.input);
    OutputSet file(a.force);
    file.add(a.output, format == CloudFormat::DataSet ? formatDataSet(scene)
                       : format == CloudFormat::Pcd   ? formatPcd(scene)
                                                      : formatPly(scene));
    file.place();
    std::printf("%s: %zu points, %dx%d image, as %s\n", a.output.c_str(), scene.points.size(), scene.width(),
                scene.height(), toString(format));
}

}  // namespace

void addConvertCommand(CLI::App& app) {
    auto args = std::make_shared<ConvertArgs>();
    CLI::App* cmd = app.add_subcommand("convert", "a scene from one format to another: the thesis's data set, PCD, PLY");
    cmd->add_option("input", args->input, "data set (.ppm), PCD or PLY; the format is read from the content")->required();
    cmd->add_option("output", args->output, "the file to write (.ppm, .pcd or .ply)")->required();
    cmd->add_option("--to", args->format, "ppm, pcd or ply; default: the output's extension");
    cmd->add_flag("--force", args->force, "replace the output file if it exists");
    cmd->callback([args] { runConvert(*args); });
}

}  // namespace landsite::cli

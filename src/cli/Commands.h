#pragma once
// Each subcommand of the landsite executable lives in its own file and registers itself here.
#include <CLI/CLI.hpp>

namespace landsite::cli {

void addAnalyzeCommand(CLI::App& app);
void addSynthCommand(CLI::App& app);
void addViewCommand(CLI::App& app);
void addRenderCommand(CLI::App& app);
void addStereoCommand(CLI::App& app);
void addCalibrateCommand(CLI::App& app);
void addCaptureCommand(CLI::App& app);
void addDevicesCommand(CLI::App& app);
void addEvaluateCommand(CLI::App& app);
void addConvertCommand(CLI::App& app);

}  // namespace landsite::cli

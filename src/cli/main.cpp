// landsite: one executable, one subcommand per job, in the manner of COLMAP and PDAL.
#include <cstdio>
#include <exception>

#include "Commands.h"
#include "landsite/core/Error.h"

int main(int argc, char** argv) {
    CLI::App app{"landsite: where a VTOL drone can land, from a stereo point cloud"};
    app.set_version_flag("--version", LANDSITE_VERSION);
    app.require_subcommand(1);
    landsite::cli::addAnalyzeCommand(app);
    landsite::cli::addSynthCommand(app);
    landsite::cli::addViewCommand(app);
    landsite::cli::addRenderCommand(app);
    landsite::cli::addStereoCommand(app);
    landsite::cli::addCalibrateCommand(app);
    landsite::cli::addCaptureCommand(app);
    landsite::cli::addDevicesCommand(app);
    landsite::cli::addEvaluateCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const landsite::Error& e) {
        std::fprintf(stderr, "landsite: error: %s\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "landsite: internal error: %s\n", e.what());
        return 2;
    }
    return 0;
}

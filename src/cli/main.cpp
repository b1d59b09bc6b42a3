// landsite: one executable, one subcommand per job, in the manner of COLMAP and PDAL.
#include <cstdio>
#include <exception>
#include <new>

#include <opencv2/core.hpp>

#include "Commands.h"
#include "landsite/core/Error.h"

int main(int argc, char** argv) {
    CLI::App app{"landsite: where a VTOL drone can land, from a stereo point cloud", "landsite"};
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
    landsite::cli::addConvertCommand(app);
    if (argc == 1) {  // nothing asked: what can be asked
        std::fputs(app.help().c_str(), stdout);
        return 1;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        // --help and --version are not errors: CLI11 prints them. Every other argument error is one
        // line with the prefix and exit status 1, like every other error.
        if (e.get_exit_code() == 0) return app.exit(e);
        std::fprintf(stderr, "landsite: error: %s (landsite COMMAND --help lists the options)\n", e.what());
        return 1;
    } catch (const landsite::Error& e) {
        std::fprintf(stderr, "landsite: error: %s\n", e.what());
        return 1;
    } catch (const cv::Exception& e) {
        // Known bad inputs are refused before OpenCV sees them; what is left is ours to fix, but
        // the user still gets one line, not OpenCV's multi-line assertion with its source path.
        std::fprintf(stderr, "landsite: internal error: OpenCV's %s: %s\n", e.func.c_str(), e.err.c_str());
        return 2;
    } catch (const std::bad_alloc&) {
        // Large requests are weighed before the work (core/MemoryBudget.h); this is what is left.
        std::fprintf(stderr, "landsite: error: out of memory (ask for a smaller grid or scene, or free memory)\n");
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "landsite: internal error: %s\n", e.what());
        return 2;
    }
    return 0;
}

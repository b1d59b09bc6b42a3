#include "landsite/app/ViewerOptions.h"

#include <string>

#include "landsite/core/Error.h"
#include "landsite/io/InputFile.h"

namespace landsite::app {

void ViewerOptions::check() const {
    namespace fs = std::filesystem;
    if (width < 320 || height < 240 || width > 16384 || height > 16384)
        throw OptionsError("--size: " + std::to_string(width) + "x" + std::to_string(height) +
                           " is outside 320x240 .. 16384x16384");
    if (!scene.empty()) requireRegularFile(scene, "a scene file");
    if (!fs::is_directory(output_dir))
        throw OptionsError("--output-dir: " + output_dir.string() + " is not a folder");
    if (exit_after_frames < 0)
        throw OptionsError("--exit-after-frames: must be 0 (run until closed) or more");
    if (!report_state.empty() && fs::exists(report_state))
        throw OptionsError("--report-state: " + report_state.string() +
                           " exists; name a new file (the viewer never overwrites one)");
    if (max_points && *max_points < 0)
        throw OptionsError("--max-points: must be 0 (every point) or more");
    AnalysisOptions analysis_checked = analysis;  // check() normalises, so on a copy
    analysis_checked.check();
}

}  // namespace landsite::app

#pragma once
// The picture of Figure 25: the reference image with the safe cells boxed in blue and the top
// landing sites marked, as a plain image the CLI writes as PNG or as the thesis's Overlay.ppm.
#include <filesystem>

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/core/Image.h"
#include "landsite/core/Scene.h"

namespace landsite {

struct OverlayStyle {
    int top_sites = 3;  // how many ranked sites get a marker
    bool box_safe = true;
};

// An 8-bit copy of the scene's image with the analysis drawn on it.
Image makeOverlay(const Scene& scene, const GridAnalysis& analysis, const OverlayStyle& style = {});

// Writes an 8-bit image as PNG (OpenCV) through a temporary file and a rename.
void writePng(const Image& image, const std::filesystem::path& path, bool overwrite);

// Writes an image as a plain binary PPM (the thesis's Overlay.ppm) through a temp file + rename.
void writePpm(const Image& image, const std::filesystem::path& path, bool overwrite);

}  // namespace landsite

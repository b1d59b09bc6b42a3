#pragma once
// The picture of Figure 25: the reference image with the safe cells boxed in blue and the top
// landing sites marked, as a plain image the CLI writes as PNG or as the thesis's Overlay.ppm.
#include <filesystem>
#include <string>

#include "landsite/analysis/GridAnalysis.h"
#include "landsite/core/Image.h"
#include "landsite/core/Scene.h"

namespace landsite {

struct OverlayStyle {
    int top_sites = 3;  // how many ranked sites get a marker
    bool box_safe = true;
};

// An 8-bit copy of the scene's image with the analysis drawn on it.
Rgb8Image makeOverlay(const Scene& scene, const GridAnalysis& analysis, const OverlayStyle& style = {});

// An 8-bit image as PNG bytes, and as a plain binary PPM (the thesis's Overlay.ppm). Throw
// InputError naming `name` for an empty image.
std::string overlayPng(const Rgb8Image& image, const std::string& name);
std::string overlayPpm(const Rgb8Image& image, const std::string& name);

}  // namespace landsite

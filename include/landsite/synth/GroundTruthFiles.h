#pragma once
// The files `landsite synth` writes next to a data set, formatted in memory so that the caller
// writes them atomically.
#include <string>

#include <nlohmann/json.hpp>

#include "landsite/synth/GroundTruth.h"

namespace landsite {

// "<out>.truth.json": schema "landsite.synth-truth/1" with the camera, the noise model, the
// vertical, the label legend, the objects and the clear areas; no per-pixel data.
nlohmann::json truthToJson(const GroundTruth& truth);

// "<out>.labels.pgm": binary PGM (P5) of the per-pixel labels, maxval 8, sample = SurfaceLabel.
std::string formatLabelPgm(const GroundTruth& truth);

}  // namespace landsite

#include "landsite/render/ViewState.h"

namespace landsite {

const char* toString(ViewMode mode) {
    switch (mode) {
        case ViewMode::View2D: return "2d";
        case ViewMode::View3D: return "3d";
    }
    return "?";
}

const char* toString(ColorMode mode) {
    switch (mode) {
        case ColorMode::Slope: return "slope";
        case ColorMode::Neighbor: return "neighbor";
        case ColorMode::Threshold: return "threshold";
        case ColorMode::Kurtosis: return "kurtosis";
        case ColorMode::TopPicks: return "picks";
        case ColorMode::Elevation: return "elevation";
        case ColorMode::PSafe: return "psafe";
        case ColorMode::Unseen: return "unseen";
    }
    return "?";
}

bool isMapLayer(ColorMode mode) {
    return mode == ColorMode::Elevation || mode == ColorMode::PSafe || mode == ColorMode::Unseen;
}

}  // namespace landsite

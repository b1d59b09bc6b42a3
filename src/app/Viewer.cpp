#include "landsite/app/Viewer.h"

#include <cstdlib>
#include <string>

#include "ViewerWindow.h"
#include "landsite/core/Error.h"

namespace landsite::app {

std::string missingDisplayReason() {
    const char* x11 = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    if ((x11 && *x11) || (wayland && *wayland)) return {};
    return "no display: DISPLAY and WAYLAND_DISPLAY are not set";
}

void runViewer(const ViewerOptions& options) {
    options.check();
    if (const std::string why = missingDisplayReason(); !why.empty())
        throw Error(why + "; " + kNoWindowHint);
    ViewerWindow window(options);
    window.run();
}

}  // namespace landsite::app

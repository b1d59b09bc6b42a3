// The viewer where there is no display: a clear error that points to `landsite render`.
#include "landsite/app/Viewer.h"

#include <cstdlib>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "landsite/core/Error.h"

namespace landsite::app {
namespace {

// Sets (or unsets) an environment variable for one test and puts it back.
class ScopedEnv {
public:
    ScopedEnv(const char* name, const char* value) : name_(name) {
        if (const char* old = std::getenv(name)) old_ = old;
        if (value)
            ::setenv(name, value, 1);
        else
            ::unsetenv(name);
    }
    ~ScopedEnv() {
        if (old_)
            ::setenv(name_.c_str(), old_->c_str(), 1);
        else
            ::unsetenv(name_.c_str());
    }

private:
    std::string name_;
    std::optional<std::string> old_;
};

TEST(Viewer, WithoutADisplayItSaysSoAndPointsToRender) {
    ScopedEnv x11("DISPLAY", nullptr);
    ScopedEnv wayland("WAYLAND_DISPLAY", "");
    EXPECT_EQ(missingDisplayReason(), "no display: DISPLAY and WAYLAND_DISPLAY are not set");
    try {
        runViewer(ViewerOptions{});
        FAIL() << "runViewer opened a window without a display";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("no display"), std::string::npos) << message;
        EXPECT_NE(message.find("landsite render"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
    }
}

TEST(Viewer, ADisplayNameIsEnough) {
    ScopedEnv x11("DISPLAY", ":99");
    EXPECT_EQ(missingDisplayReason(), "");
}

}  // namespace
}  // namespace landsite::app

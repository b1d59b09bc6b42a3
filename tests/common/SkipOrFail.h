#pragma once
// A test that needs a tool this machine may lack (Xvfb, xdotool, EGL) skips with the reason, and
// ctest lists it as skipped (SKIP_REGULAR_EXPRESSION in the top CMakeLists.txt), never as passed.
// Where the tools must be there, CI sets LANDSITE_REQUIRE_TEST_TOOLS=1 and the test fails instead.
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace landsite::test {

inline bool testToolsRequired() {
    const char* v = std::getenv("LANDSITE_REQUIRE_TEST_TOOLS");
    return v && *v && std::strcmp(v, "0") != 0;
}

}  // namespace landsite::test

// LANDSITE_SKIP_OR_FAIL("no EGL on this machine: " << e.what());
#define LANDSITE_SKIP_OR_FAIL(why)                                                    \
    do {                                                                              \
        std::ostringstream landsite_why_;                                             \
        landsite_why_ << why;                                                         \
        if (::landsite::test::testToolsRequired())                                    \
            FAIL() << landsite_why_.str() << " (LANDSITE_REQUIRE_TEST_TOOLS is set)"; \
        else                                                                          \
            GTEST_SKIP() << landsite_why_.str();                                      \
    } while (0)

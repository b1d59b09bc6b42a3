#pragma once
// What an options check says: the message of the OptionsError `f` throws, for tests that assert
// the flag it names. No error at all is a test failure (and an empty message).
#include <string>

#include <gtest/gtest.h>

#include "landsite/core/Error.h"

namespace landsite::test {

template <class F>
std::string optionsErrorOf(F&& f) {
    try {
        f();
    } catch (const OptionsError& e) {
        return e.what();
    }
    ADD_FAILURE() << "no OptionsError";
    return "";
}

// True when `message` begins with `flag`, the way every check's message names its flag first.
inline bool namesFlagFirst(const std::string& message, const std::string& flag) { return message.rfind(flag, 0) == 0; }

}  // namespace landsite::test

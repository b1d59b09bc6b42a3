#pragma once
// What every parser's fuzzer asks of a refusal: the project's rule for bad input is one line that
// names the input, printable, never a crash or a message of the library underneath.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "landsite/core/Error.h"

namespace landsite::fuzz {

[[noreturn]] inline void failCheck(const std::string& what) {
    std::fprintf(stderr, "fuzz check failed: %s\n", what.c_str());
    std::abort();
}

inline void requireOneLineNaming(const InputError& error, const std::string& name) {
    const std::string message = error.what();
    if (message.rfind(name, 0) != 0) failCheck("the message does not start with '" + name + "': " + message);
    for (const char c : message)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
            failCheck("the message holds a control character (byte " +
                      std::to_string(static_cast<unsigned char>(c)) + "): " + message);
}

}  // namespace landsite::fuzz

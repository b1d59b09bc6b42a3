#pragma once
// Errors a user can act on. Thrown by the library, caught once by the command line or the viewer,
// which prints what() on one line and exits non-zero (or shows it and keeps the current scene).
#include <stdexcept>
#include <string>

namespace landsite {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The input (a file, a flag, a frame) is wrong; the message names the input and what is wrong.
class InputError : public Error {
public:
    using Error::Error;
};

// An options struct's check() found a value outside its documented range.
class OptionsError : public Error {
public:
    using Error::Error;
};

}  // namespace landsite

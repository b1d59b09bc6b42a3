#pragma once
#include "landsite/core/Error.h"

namespace landsite {

// A camera is missing, cannot be opened (permissions), or stopped delivering frames (unplugged).
// The message says what to do; the caller reports it and keeps running.
class DeviceError : public Error {
public:
    using Error::Error;
};

}  // namespace landsite

#pragma once
// Large requests are weighed before the work: a 1000x1000 grid or a 30000-pixel calibration that
// cannot fit is refused with a one-line reason, not met with std::bad_alloc half way through.
#include <cstddef>
#include <optional>
#include <string>

namespace landsite {

// What this process may still allocate: the smaller of the machine's available memory
// (MemAvailable in /proc/meminfo) and what the address-space limit (ulimit -v) leaves above the
// process's present size. nullopt when neither is known.
std::optional<std::size_t> allocatableBytes();

// "0.33 GB", "12 MB": a size for a person.
std::string formatBytes(std::size_t bytes);

// Throws InputError "<what> needs about 3.1 GB of memory, but 1.2 GB is available" when `bytes`
// is more than allocatableBytes().
void requireMemory(std::size_t bytes, const std::string& what);

}  // namespace landsite

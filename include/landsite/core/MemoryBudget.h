#pragma once
// Large requests are weighed before the work: a 1000x1000 grid or a 30000-pixel calibration that
// cannot fit is refused with a one-line reason, not met with std::bad_alloc half way through.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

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

// Asks the kernel to back the 2 MiB-aligned part of [data, data + bytes) with transparent huge
// pages, before the memory is first touched: on a VM whose page faults are dear, 8 MB of fresh
// memory first touched in 4 KiB pages took 8 ms, in huge pages 2.7 ms. Linux with THP in
// "madvise" (or "always") mode; elsewhere, or for less than one aligned huge page, nothing.
void adviseHugePages(void* data, std::size_t bytes);

// Room for `count` elements in `v`, in fresh memory advised huge pages before it is touched; a
// vector that already has the room is left as it is (its memory is touched already).
template <class T>
void reserveInHugePages(std::vector<T>& v, std::size_t count) {
    if (v.capacity() >= count) return;
    v = std::vector<T>();
    v.reserve(count);
    adviseHugePages(v.data(), count * sizeof(T));
}

}  // namespace landsite

#include "landsite/core/MemoryBudget.h"

#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <thread>

#include "landsite/core/Error.h"

namespace landsite {
namespace {

std::optional<std::size_t> memAvailable() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    std::size_t kilobytes = 0;
    std::string unit;
    while (in >> key >> kilobytes >> unit)
        if (key == "MemAvailable:") return kilobytes * 1024;
    return std::nullopt;
}

// The process's virtual size, which the address-space limit counts.
std::optional<std::size_t> virtualSize() {
    std::ifstream in("/proc/self/statm");
    std::size_t pages = 0;
    if (!(in >> pages)) return std::nullopt;
    return pages * static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
}

}  // namespace

std::optional<std::size_t> allocatableBytes() {
    std::optional<std::size_t> room = memAvailable();
    rlimit limit{};
    if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY) {
        // The limit counts address space, not memory: each worker thread's malloc arena reserves
        // 64 MB of it up front.
        const std::size_t arenas = (std::size_t{64} << 20) * std::max(1u, std::thread::hardware_concurrency());
        const std::size_t used = virtualSize().value_or(0) + arenas;
        const std::size_t cap = static_cast<std::size_t>(limit.rlim_cur);
        const std::size_t left = cap > used ? cap - used : 0;
        room = room ? std::min(*room, left) : left;
    }
    return room;
}

std::string formatBytes(std::size_t bytes) {
    char text[32];
    if (bytes >= (std::size_t{1} << 30)) {
        std::snprintf(text, sizeof text, "%.1f GB", static_cast<double>(bytes) / (1 << 30));
    } else {
        std::snprintf(text, sizeof text, "%zu MB", (bytes + (1 << 20) - 1) >> 20);
    }
    return text;
}

void requireMemory(std::size_t bytes, const std::string& what) {
    const std::optional<std::size_t> room = allocatableBytes();
    if (room && bytes > *room)
        throw InputError(what + " needs about " + formatBytes(bytes) + " of memory, but " + formatBytes(*room) +
                         " is available");
}

void adviseHugePages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
    const std::uintptr_t begin = reinterpret_cast<std::uintptr_t>(data);
    const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
    const std::uintptr_t last = (begin + bytes) & ~(kHugePage - 1);
    // Advice only: where the kernel has no huge pages to give, the memory is as it was.
    if (data && last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
#else
    (void)data;
    (void)bytes;
#endif
}

}  // namespace landsite

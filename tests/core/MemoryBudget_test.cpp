// Memory the process may use, and the huge-page advice for large fresh buffers.
#include "landsite/core/MemoryBudget.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace landsite {
namespace {

// The kernel's THP mode, the bracketed word of /sys/kernel/mm/transparent_hugepage/enabled.
std::string hugePageMode() {
    std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string word;
    while (in >> word)
        if (word.size() > 2 && word.front() == '[') return word.substr(1, word.size() - 2);
    return "";
}

// Kilobytes of anonymous huge pages in the mapping that holds `address` (/proc/self/smaps).
long hugePageKilobytesAt(const void* address) {
    std::ifstream in("/proc/self/smaps");
    const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(address);
    std::string line;
    bool inside = false;
    while (std::getline(in, line)) {
        std::uintptr_t lo = 0, hi = 0;
        char dash = 0;
        std::istringstream head(line);
        if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
            inside = lo <= a && a < hi;
            continue;
        }
        if (inside && line.rfind("AnonHugePages:", 0) == 0) return std::stol(line.substr(14));
    }
    return -1;
}

// Huge-page kilobytes of a fresh 8 MiB mapping of its own, first touched after `advise` ran on it.
template <class Advise>
long hugeKilobytesOfFreshBuffer(Advise advise) {
    constexpr std::size_t kBytes = 8u << 20;
    void* raw = mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (raw == MAP_FAILED) return -1;
    char* bytes = static_cast<char*>(raw);
    advise(bytes, kBytes);
    for (std::size_t k = 0; k < kBytes; k += 4096) bytes[k] = 1;
    const long huge = hugePageKilobytesAt(bytes + kBytes / 2);
    munmap(raw, kBytes);
    return huge;
}

TEST(AdviseHugePages, AdvisedFreshMemoryIsBackedByHugePages) {
    const std::string mode = hugePageMode();
    if (mode != "madvise" && mode != "always") GTEST_SKIP() << "transparent huge pages are '" << mode << "' here";
    // The control: the kernel's own advice on a whole aligned range. Where even that gets no huge
    // page (memory too fragmented), there is nothing to test.
    const long control = hugeKilobytesOfFreshBuffer([](char* bytes, std::size_t n) {
        const std::uintptr_t a = reinterpret_cast<std::uintptr_t>(bytes), huge = std::uintptr_t{2} << 20;
        const std::uintptr_t first = (a + huge - 1) & ~(huge - 1), last = (a + n) & ~(huge - 1);
        madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
    });
    if (control <= 0) GTEST_SKIP() << "the kernel gave no huge page even when asked directly";
    const long huge = hugeKilobytesOfFreshBuffer([](char* bytes, std::size_t n) { adviseHugePages(bytes, n); });
    // At least the aligned 6 MiB inside 8 MiB.
    EXPECT_GE(huge, 6 * 1024) << "the kernel's own advice gave " << control << " kB";
}

TEST(AdviseHugePages, LeavesSmallUnalignedAndNullRangesAlone) {
    adviseHugePages(nullptr, 0);
    adviseHugePages(nullptr, 16u << 20);
    std::string small(1000, 'x');
    adviseHugePages(small.data(), small.size());  // under one aligned huge page: nothing to advise
    EXPECT_EQ(small, std::string(1000, 'x'));
    char* buffer = static_cast<char*>(std::malloc(5u << 20));
    ASSERT_NE(buffer, nullptr);
    adviseHugePages(buffer + 3, (5u << 20) - 3);
    for (std::size_t k = 0; k < (5u << 20); ++k) buffer[k] = static_cast<char>(k);
    for (std::size_t k = 0; k < (5u << 20); k += 4093) ASSERT_EQ(buffer[k], static_cast<char>(k));
    std::free(buffer);
}

}  // namespace
}  // namespace landsite

#pragma once
// The stage times that reports and progress lines print, all in milliseconds of a steady clock
// (the wall clock may step while a command runs).
#include <chrono>

namespace landsite {

inline double millisecondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace landsite

#pragma once
// Random numbers that a seed reproduces on every platform: std::mt19937_64's output is fixed by
// the standard, its distributions are not, so the few we need are written here.
#include <cmath>
#include <cstdint>
#include <random>

#include "landsite/core/Units.h"
#include "landsite/synth/ValueNoise.h"

namespace landsite::synth {

// One independent stream per purpose (layout, noise, dropout, ...), so that changing how much
// one part draws never changes what another part gets.
enum class RandomStream : std::uint64_t { Layout = 1, Noise = 2, Dropout = 3, Texture = 4, Image = 5 };

class SynthRandom {
public:
    SynthRandom(std::uint64_t seed, RandomStream stream)
        : engine_(splitMix64(seed ^ splitMix64(static_cast<std::uint64_t>(stream)))) {}

    double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
    double uniform(double a, double b) { return a + (b - a) * uniform(); }
    // Uniform in [0, n), exactly (rejection of the biased top of the range).
    std::uint64_t below(std::uint64_t n) {
        const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
        std::uint64_t x;
        do {
            x = engine_();
        } while (x >= limit);
        return x % n;
    }
    // Standard normal, Box-Muller (both values of a pair are used).
    double normal() {
        if (has_spare_) {
            has_spare_ = false;
            return spare_;
        }
        double u;
        do {
            u = uniform();
        } while (u <= 0.0);
        const double v = uniform();
        const double r = std::sqrt(-2.0 * std::log(u));
        spare_ = r * std::sin(2.0 * kPi * v);
        has_spare_ = true;
        return r * std::cos(2.0 * kPi * v);
    }

private:
    std::mt19937_64 engine_;
    bool has_spare_ = false;
    double spare_ = 0.0;
};

}  // namespace landsite::synth

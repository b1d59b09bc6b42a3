#pragma once
// Smooth value noise, a pure function of a seed and a position: the one noise of synth's surface
// texture and of the sim rig's images, so that a surface's pattern stays put whichever eye or pixel
// looks at it (the two views of a stereo pair agree as a real scene's would).
#include <cmath>
#include <cstdint>

namespace landsite::synth {

// A 64-bit mix (Steele, Lea and Flood's SplitMix64): seeds the random streams and hashes the
// noise's lattice points.
inline std::uint64_t splitMix64(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

// Smooth value noise in 2D or 3D, a pure function of the seed and the position, for textures that
// stay put on a surface whichever pixel looks at it.
class ValueNoise {
public:
    explicit ValueNoise(std::uint64_t seed) : seed_(splitMix64(seed ^ 0x5eed5eed5eedull)) {}

    double lattice(std::int64_t x, std::int64_t y, std::int64_t z) const {
        const std::uint64_t h = splitMix64(seed_ ^ (static_cast<std::uint64_t>(x) * 0x9e3779b97f4a7c15ull) ^
                                           (static_cast<std::uint64_t>(y) * 0xc2b2ae3d27d4eb4full) ^
                                           (static_cast<std::uint64_t>(z) * 0x165667b19e3779f9ull));
        return static_cast<double>(h >> 11) * 0x1.0p-53;
    }
    // In [0, 1), features about one unit across; `layer` picks an independent 2D field.
    double at(double x, double y, std::int64_t layer = 0) const {
        const double fx = std::floor(x), fy = std::floor(y);
        const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
        const double tx = smooth(x - fx), ty = smooth(y - fy);
        return lerp(lerp(lattice(ix, iy, layer), lattice(ix + 1, iy, layer), tx),
                    lerp(lattice(ix, iy + 1, layer), lattice(ix + 1, iy + 1, layer), tx), ty);
    }
    double at3(double x, double y, double z) const {
        const double fz = std::floor(z);
        const auto iz = static_cast<std::int64_t>(fz);
        return lerp(at(x, y, iz), at(x, y, iz + 1), smooth(z - fz));
    }
    // Sum of `octaves` layers, each twice as fine and half as strong; in [0, 1).
    double fractal(double x, double y, std::int64_t layer = 0, int octaves = 3) const {
        double sum = 0, weight = 1, total = 0, scale = 1;
        for (int k = 0; k < octaves; ++k) {
            sum += weight * at(x * scale + 17.0 * k, y * scale - 31.0 * k, layer * 1000 + 7 * k);
            total += weight;
            weight *= 0.5;
            scale *= 2.0;
        }
        return sum / total;
    }
    double fractal3(double x, double y, double z, int octaves = 3) const {
        double sum = 0, weight = 1, total = 0, scale = 1;
        for (int k = 0; k < octaves; ++k) {
            sum += weight * at3(x * scale + 17.0 * k, y * scale - 31.0 * k, z * scale + 7.0 * k);
            total += weight;
            weight *= 0.5;
            scale *= 2.0;
        }
        return sum / total;
    }

private:
    static double smooth(double t) { return t * t * (3.0 - 2.0 * t); }
    static double lerp(double a, double b, double t) { return a + (b - a) * t; }
    std::uint64_t seed_;
};

}  // namespace landsite::synth

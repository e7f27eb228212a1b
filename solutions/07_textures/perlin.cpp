// Lab 7 part 2 — improved Perlin noise, fBm, marble (3D Procedural Noise).
// The ONE source of solution and skeleton (tools/skelgen.py writes
// labs/07_textures/perlin.cpp from it). Contracts: labs/07_textures/perlin.hpp.
#include "07_textures/perlin.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include "rasterlab/error.hpp"

namespace rasterlab::lab7 {

// Given (not a task).
Permutation make_permutation(std::uint32_t seed) {
    std::array<std::uint8_t, 256> q{};
    for (int i = 0; i < 256; ++i) q[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(i);
    std::mt19937 g(seed);
    for (int i = 255; i > 0; --i) {
        const int j = static_cast<int>(g() % static_cast<std::uint32_t>(i + 1));
        std::swap(q[static_cast<std::size_t>(i)], q[static_cast<std::size_t>(j)]);
    }
    Permutation p;
    for (int i = 0; i < 512; ++i) p.p[static_cast<std::size_t>(i)] = q[static_cast<std::size_t>(i & 255)];
    return p;
}

double fade(double t) {
    // BEGIN SOLUTION
    return t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T26): 6t⁵ − 15t⁴ + 10t³.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: fade");
}

double perlin_noise(const glm::dvec3& p, const Permutation& perm) {
    // BEGIN SOLUTION
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return 0.0;
    const double fx = std::floor(p.x), fy = std::floor(p.y), fz = std::floor(p.z);
    // floor(p) & 255 for any (also negative or huge) p: fmod into [0, 256) first.
    const auto cell = [](double f) {
        double m = std::fmod(f, 256.0);
        if (m < 0) m += 256.0;
        return static_cast<int>(m) & 255;
    };
    const int X = cell(fx), Y = cell(fy), Z = cell(fz);
    const double x = p.x - fx, y = p.y - fy, z = p.z - fz;
    const double u = fade(x), v = fade(y), w = fade(z);
    const auto grad = [](int h, double gx, double gy, double gz) {
        h &= 15;
        const double a = h < 8 ? gx : gy;
        const double b = h < 4 ? gy : (h == 12 || h == 14 ? gx : gz);
        return ((h & 1) ? -a : a) + ((h & 2) ? -b : b);
    };
    const auto lerp = [](double t, double a, double b) { return a + t * (b - a); };
    const auto& P = perm.p;
    const auto at = [&](int i) { return static_cast<int>(P[static_cast<std::size_t>(i)]); };
    const int A = at(X) + Y, AA = at(A) + Z, AB = at(A + 1) + Z;
    const int B = at(X + 1) + Y, BA = at(B) + Z, BB = at(B + 1) + Z;
    return lerp(w,
                lerp(v, lerp(u, grad(at(AA), x, y, z), grad(at(BA), x - 1, y, z)),
                     lerp(u, grad(at(AB), x, y - 1, z), grad(at(BB), x - 1, y - 1, z))),
                lerp(v, lerp(u, grad(at(AA + 1), x, y, z - 1), grad(at(BA + 1), x - 1, y, z - 1)),
                     lerp(u, grad(at(AB + 1), x, y - 1, z - 1), grad(at(BB + 1), x - 1, y - 1, z - 1))));
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T27): hash the 8 corners, gradient·offset at each, blend with fade(x), fade(y), fade(z).
    // STUDENT: throw rasterlab::NotImplemented("lab 7: perlin_noise");
}

double fbm(const glm::dvec3& p, const Permutation& perm, int octaves, double lacunarity, double gain) {
    // BEGIN SOLUTION
    double sum = 0.0, amp = 1.0, freq = 1.0;
    for (int i = 0; i < octaves; ++i) {
        sum += amp * perlin_noise(freq * p, perm);
        amp *= gain;
        freq *= lacunarity;
    }
    return sum;
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T28): Σ gain^i · noise(lacunarity^i · p).
    // STUDENT: throw rasterlab::NotImplemented("lab 7: fbm");
}

glm::vec3 marble(const glm::dvec3& p, const Permutation& perm, double frequency, double turbulence, int octaves) {
    // BEGIN SOLUTION
    const double s = 0.5 * (1.0 + std::sin(frequency * p.x + turbulence * fbm(p, perm, octaves)));
    const glm::vec3 vein(0.18f, 0.16f, 0.20f), base(0.92f, 0.90f, 0.86f);
    return glm::mix(vein, base, static_cast<float>(std::sqrt(std::max(0.0, s))));
    // END SOLUTION
    // STUDENT: // TODO(Lab7.T29): stripes sin(f·x + turbulence·fbm), mapped to vein → base.
    // STUDENT: throw rasterlab::NotImplemented("lab 7: marble");
}

}  // namespace rasterlab::lab7

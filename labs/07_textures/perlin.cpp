// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/07_textures/perlin.cpp instead, never this file.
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
    // TODO(Lab7.T26): 6t⁵ − 15t⁴ + 10t³.
    throw rasterlab::NotImplemented("lab 7: fade");
}

double perlin_noise(const glm::dvec3& p, const Permutation& perm) {
    // TODO(Lab7.T27): hash the 8 corners, gradient·offset at each, blend with fade(x), fade(y), fade(z).
    throw rasterlab::NotImplemented("lab 7: perlin_noise");
}

double fbm(const glm::dvec3& p, const Permutation& perm, int octaves, double lacunarity, double gain) {
    // TODO(Lab7.T28): Σ gain^i · noise(lacunarity^i · p).
    throw rasterlab::NotImplemented("lab 7: fbm");
}

glm::vec3 marble(const glm::dvec3& p, const Permutation& perm, double frequency, double turbulence, int octaves) {
    // TODO(Lab7.T29): stripes sin(f·x + turbulence·fbm), mapped to vein → base.
    throw rasterlab::NotImplemented("lab 7: marble");
}

}  // namespace rasterlab::lab7

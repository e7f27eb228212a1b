#pragma once
// Helpers shared by the lab 7 tests (public and hidden): small textures built
// from formulas, so every expected value is computed from the formula, never
// from the code under test.
#include <cmath>
#include <functional>
#include <random>

#include <glm/glm.hpp>

#include "support/catch.hpp"
#include "07_textures/anisotropic.hpp"
#include "07_textures/envmap.hpp"
#include "07_textures/filters.hpp"

// Lab 7's enums that tests compare print by name in failure messages.
CATCH_REGISTER_ENUM(rasterlab::lab7::EnvironmentMap::Kind, rasterlab::lab7::EnvironmentMap::Kind::latlong,
                    rasterlab::lab7::EnvironmentMap::Kind::cube)

namespace lab7test {

using namespace rasterlab;
using namespace rasterlab::lab7;

// A W × H 4-channel texture with texel (i, j) = f(i, j) in every colour channel, alpha 1.
inline ImageF texture(int w, int h, const std::function<double(int, int)>& f) {
    ImageF t(w, h, 4, 1.0f);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const float v = static_cast<float>(f(i, j));
            float* p = t.pixel(i, j);
            p[0] = p[1] = p[2] = v;
        }
    return t;
}

// Random texels in [0, 1), each channel independent (alpha too).
inline ImageF random_texture(int w, int h, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    ImageF t(w, h, 4);
    for (float& v : t.storage()) v = u(rng);
    return t;
}

inline bool finite(const Texel& t) {
    return std::isfinite(t.x) && std::isfinite(t.y) && std::isfinite(t.z) && std::isfinite(t.w);
}

// max over channels |a − b|
inline double diff(const Texel& a, const glm::dvec4& b) {
    double m = 0;
    for (int c = 0; c < 4; ++c) m = std::max(m, std::abs(static_cast<double>(a[c]) - b[c]));
    return m;
}
inline double diff(const Texel& a, const Texel& b) { return diff(a, glm::dvec4(b)); }

// uv of the centre of texel (i, j) of a W × H texture.
inline glm::dvec2 centre(int i, int j, int w, int h) { return {(i + 0.5) / w, (j + 0.5) / h}; }

// The filters of the method table (filters.hpp) that belong to the anisotropic
// tasks T10–T14: ripmap (T10–T11), sat (T12–T13), ewa (T14). A course may make
// those tasks bonus, so a test of T1–T9 that walks the table skips these, and a
// test tagged with an anisotropic task walks them with the same checks.
inline bool anisotropic(const FilterMethod& f) {
    return f.kind == FilterKind::ripmap || f.kind == FilterKind::sat || f.kind == FilterKind::ewa;
}

// A wrap mode's name, for the INFO of a loop over the modes.
inline const char* wrap_name(Wrap m) {
    switch (m) {
        case Wrap::repeat: return "repeat";
        case Wrap::clamp_to_edge: return "clamp_to_edge";
        case Wrap::mirrored_repeat: return "mirrored_repeat";
    }
    return "?";
}

}  // namespace lab7test

#pragma once
// rasterlab_render's --env FILE: an environment map (Lab 7 part 2, envmap.hpp)
// as the background. Not a lab file.
//
// The frame is drawn over a transparent clear colour (0, 0, 0, 0); after the
// resolve each pixel holds (colour, coverage a) with the colour already
// premultiplied by a (the resolve averages covered samples with the clear
// colour 0). The environment is then composited under it:
//     out = c + (1 − a) · to_display(env(ray through the pixel centre))
// which is exactly the resolve of samples over the environment when the
// environment is constant over the pixel (it is looked up once per pixel, at
// the centre: a background lookup at one level, bilinear, no mip chain).
// FXAA runs before this compositing (on the transparent frame).
#include <cstddef>
#include <string>

#include <glm/glm.hpp>

#include "06_shading/shading.hpp"
#include "07_textures/envmap.hpp"
#include "rasterlab/image.hpp"

namespace rasterlab::apps {

// Composites env under `image` (RGBA, row 0 = bottom) seen through vp = projection · view.
// Returns the number of environment lookups (pixels not fully covered).
inline long long composite_environment(ImageF& image, const lab7::EnvironmentMap& env, const glm::dmat4& vp,
                                       lab6::ToneMap tone) {
    if (image.channels() != 4) return 0;
    const glm::dmat4 inv = glm::inverse(vp);
    const int w = image.width(), h = image.height();
    long long lookups = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float* p = image.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * 4;
            const float a = p[3];
            if (a >= 1.0f) continue;
            // As lab7::view_ray, with the inverse hoisted out of the loop.
            const double nx = 2.0 * (x + 0.5) / w - 1.0, ny = 2.0 * (y + 0.5) / h - 1.0;
            const glm::dvec4 n = inv * glm::dvec4(nx, ny, 1.0, 1.0), f = inv * glm::dvec4(nx, ny, -1.0, 1.0);
            const glm::dvec3 ray = glm::dvec3(f) / f.w - glm::dvec3(n) / n.w;
            const glm::vec3 e = lab6::to_display(glm::vec3(env.sample(ray)), tone);
            for (int c = 0; c < 3; ++c) p[c] += (1.0f - a) * e[c];
            p[3] = 1.0f;
            ++lookups;
        }
    return lookups;
}

}  // namespace rasterlab::apps

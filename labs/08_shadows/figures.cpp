// Lab 8 figures: the bias artefacts (shadow acne without bias, the slope-scaled
// bias, peter-panning with too much), and PCF kernel sizes on a coarse map.
// They run the labs of the current build, so a student's figures show their code.
#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "04_antialiasing/sampling.hpp"
#include "08_shadows/shadow_scene.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/label.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::lab8;

// The fraction of ground pixels darker than the lit value's half (shadowed).
double dark_fraction(const ImageF& img) {
    long dark = 0, n = 0;
    for (int y = 0; y < img.height() / 3; ++y)  // the near ground, below the objects
        for (int x = 0; x < img.width(); ++x) {
            ++n;
            dark += img.pixel(x, y)[0] < 0.12f;
        }
    return n ? static_cast<double>(dark) / n : 0.0;
}

}  // namespace

RASTERLAB_FIGURE(bias_artefacts, 8,
                 "深度偏移 (depth bias), directional light, 1024² map: no bias (shadow acne, 自遮挡: the lit ground "
                 "stripes itself), slope-scaled bias c + s·tan θ (clean), and a bias 40x too large "
                 "(peter-panning: the card's shadow starts away from its foot), left to right") {
    const demo::Scene8 s = demo::make_scene(Light::Type::directional);
    const demo::RenderResult a = demo::render(s, 1024, {0.0f, 0.0f, 0.0f}, 1);
    const demo::RenderResult b = demo::render(s, 1024, {0.0002f, 0.0015f, 0.02f}, 1);
    const demo::RenderResult c = demo::render(s, 1024, {0.06f, 0.0f, 0.06f}, 1);
    write_png(ctx.png(), labelled_row({a.image, b.image, c.image},
                                      {"no bias: shadow acne", "slope-scaled bias c + s tan(theta)", "bias 40x too large: peter-panning"}));
    ctx.notes.push_back(fmt::format("dark share of the near ground: no bias {:.3f}, slope-scaled {:.3f}, too large {:.3f}",
                                    dark_fraction(a.image), dark_fraction(b.image), dark_fraction(c.image)));
}

RASTERLAB_FIGURE(pcf_sizes, 8,
                 "Percentage-closer filtering on a coarse 256² map, k = 1, 3, 5, 7 (crops of the box's shadow edge, "
                 "4x; slope bias grown with the kernel, pcf_bias): the edge is averaged over k texels, the same width everywhere — not a penumbra (半影), which "
                 "would widen away from the caster") {
    const demo::Scene8 s = demo::make_scene(Light::Type::directional);
    std::vector<ImageF> p;
    std::vector<std::string> names;
    for (int k : {1, 3, 5, 7}) {
        const demo::RenderResult r = demo::render(s, 256, pcf_bias({0.0005f, 0.004f, 0.03f}, k), k);
        p.push_back(lab4::enlarge(lab4::crop(r.image, 150, 40, 80, 60), 4));  // a crop, 4x (nearest)
        names.push_back(fmt::format("PCF k = {}", k));
    }
    write_png(ctx.png(), labelled_row(p, names));
}

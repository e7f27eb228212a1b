// Lab 7 figures: magnification (nearest / bilinear / bicubic), perspective-
// correct vs screen-space uv, minification aliasing and the mipmap, the mip
// chain of a photo, and overblur at a grazing angle vs anisotropic filters.
// They run the labs of the current build, so a student's figures show their code.
#include <algorithm>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "07_textures/study.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/label.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::lab7;
namespace st = rasterlab::lab7::study;

// The texture sampled directly on a size × size grid of pixel centres over uv [u0, u1]².
ImageF magnify(const ImageF& tex, FilterKind kind, double u0, double u1, double v0, double v1, int size) {
    ImageF out(size, size, 4);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const glm::dvec2 uv(u0 + (u1 - u0) * (x + 0.5) / size, v0 + (v1 - v0) * (y + 0.5) / size);
            const WrapMode clamp{Wrap::clamp_to_edge, Wrap::clamp_to_edge};
            const Texel t = kind == FilterKind::nearest    ? sample_nearest(tex, uv, clamp)
                            : kind == FilterKind::bilinear ? sample_bilinear(tex, uv, clamp)
                                                           : sample_bicubic(tex, uv, clamp);
            for (int c = 0; c < 4; ++c) out.pixel(x, y)[c] = std::clamp(t[c], 0.0f, 1.0f);
        }
    return out;
}

ImageF render(const st::Scene7& s, std::string_view filter, Interpolation mode = Interpolation::perspective) {
    const FilteredTexture t(s.texture, find_filter(filter), s.wrap);
    st::FilterRenderer r(0);
    RunReport report;
    return r.render(s, t, report, mode);
}

}  // namespace

RASTERLAB_FIGURE(magnification, 7,
                 "Texture magnification (纹理放大): a 12x12-texel patch of the photo shown 24x enlarged with "
                 "nearest, bilinear (双线性插值) and Catmull-Rom bicubic (双向三次插值) lookups, left to right") {
    const st::Scene7 s = st::photo_plane(8, 8);
    const double W = s.texture.width(), H = s.texture.height();
    const double u0 = 140 / W, u1 = 152 / W, v0 = 96 / H, v1 = 108 / H;
    std::vector<ImageF> p;
    for (FilterKind k : {FilterKind::nearest, FilterKind::bilinear, FilterKind::bicubic})
        p.push_back(magnify(s.texture, k, u0, u1, v0, v1, 288));
    write_png(ctx.png(), labelled_row(p, {"nearest", "bilinear", "bicubic (Catmull-Rom)"}));
    ctx.notes.push_back(s.texture_source);
}

RASTERLAB_FIGURE(perspective_vs_screen_uv, 7,
                 "重心坐标在投影变换后不一定一样: a checkered quad (two triangles) with uv interpolated in screen space "
                 "(left; the lines bend at the diagonal) and perspective-correct, attr/w and 1/w (right)") {
    // One 4 x 4 quad (two triangles) seen obliquely, wholly in view (no clipping).
    st::Scene7 s = st::checker_plane(320, 240);
    s.mesh = make_plane(2.0f, 1, 1.0f);
    s.mvp = st::camera({0.0f, 1.2f, 2.6f}, {0.0f, 0.0f, 0.0f}, 50.0f, 320, 240, 20.0f);
    write_png(ctx.png(), labelled_row({render(s, "trilinear", Interpolation::screen), render(s, "trilinear")},
                                      {"uv interpolated in screen space", "perspective-correct (attr/w, 1/w)"}));
}

RASTERLAB_FIGURE(minification_mipmap, 7,
                 "Texture minification (纹理缩小): the checker plane to the horizon with nearest and bilinear "
                 "point queries (moiré, 摩尔纹), then trilinear mipmapping, then the 16x16-supersampled reference") {
    const st::Scene7 s = st::checker_plane(320, 240);
    const st::Reference ref = st::reference(s);
    write_png(ctx.png(), labelled_row({render(s, "nearest"), render(s, "bilinear"), render(s, "trilinear"), ref.image},
                                      {"nearest", "bilinear", "trilinear mipmap", "reference (16x16 supersampled)"}));
}

RASTERLAB_FIGURE(mip_chain, 7,
                 "The mip chain of the 300x200 photo (each level halves each side with the 2x2 box, odd sides "
                 "with area weights): levels 0..8 side by side, 1/3 extra storage") {
    const st::Scene7 s = st::photo_plane(8, 8);
    const MipChain chain = build_mipmap(s.texture);
    // Levels 0-3 each named (0 and 1 with their size); levels 4 and smaller (18x12
    // and below) are too narrow for a label each, so they share one.
    std::vector<ImageF> panels;
    std::vector<std::string> labels;
    for (int k = 0; k < chain.count(); ++k) {
        const ImageF& l = chain.levels[static_cast<std::size_t>(k)];
        if (k < 4 || chain.count() <= 5) {
            panels.push_back(l);
            labels.push_back(k < 2 ? fmt::format("level {}\n{}x{}", k, l.width(), l.height()) : std::to_string(k));
        }
    }
    if (chain.count() > 5) {
        const std::vector<ImageF> rest(chain.levels.begin() + 4, chain.levels.end());
        panels.push_back(hstack(rest, 4));
        labels.push_back(fmt::format("4-{}", chain.count() - 1));
    }
    write_png(ctx.png(), labelled_row(panels, labels, 4));
    ctx.notes.push_back(fmt::format("{} levels, {} texels = 1 + {:.4f} x level 0", chain.count(), chain.texels(),
                                    static_cast<double>(chain.texels()) / (s.texture.width() * s.texture.height()) - 1));
}

RASTERLAB_FIGURE(overblur_anisotropic, 7,
                 "Overblur: the photo plane at a grazing angle with trilinear (square footprints: the distance "
                 "blurs), ripmap, summed-area table and EWA (各向异性过滤), and the reference, left to right") {
    const st::Scene7 s = st::photo_plane(240, 180);
    const st::Reference ref = st::reference(s);
    write_png(ctx.png(),
              labelled_row({render(s, "trilinear"), render(s, "ripmap"), render(s, "sat"), render(s, "ewa"), ref.image},
                           {"trilinear", "ripmap", "summed-area table", "EWA", "reference"}));
    ctx.notes.push_back(s.texture_source);
}

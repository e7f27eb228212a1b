#pragma once
// Lab 4's method table: every antialiasing method, once. The figures, the
// demo, rasterlab_render --aa and the tests all walk this list, so a method
// added here is measured everywhere.
//
//   name        kind  samples/pixel  shading                 extra
//   none        —     1 (centre)     per pixel               —
//   ssaa4       SSAA  4  2×2 grid    per sample              (4 shades/pixel)
//   ssaa16      SSAA  16 4×4 grid    per sample
//   ssaa-rgss4  SSAA  4  rotated     per sample
//   msaa4       MSAA  4  standard    per pixel + resolve     coverage per sample
//   fxaa        FXAA  1              per pixel               post-process (default preset)
//   taa8        TAA   1 per frame    per pixel               8 jittered frames, running mean
// and, for the study only, taa1 … taa32 (taa_frames(n)).
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "04_antialiasing/antialiasing.hpp"
#include "04_antialiasing/sample_draw.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab::lab4 {

enum class MethodKind { none, ssaa, msaa, fxaa, taa };
enum class PatternId { centre, grid2, grid4, rgss4, msaa4 };

struct Method {
    std::string_view name;
    MethodKind kind = MethodKind::none;
    PatternId pattern = PatternId::centre;
    int frames = 1;  // TAA: frames accumulated
    std::string_view summary;
};

inline constexpr Method kMethods[] = {
    {"none", MethodKind::none, PatternId::centre, 1, "one sample at the pixel centre"},
    {"ssaa4", MethodKind::ssaa, PatternId::grid2, 1, "SSAA 2x2 ordered grid, shaded per sample"},
    {"ssaa16", MethodKind::ssaa, PatternId::grid4, 1, "SSAA 4x4 ordered grid, shaded per sample"},
    {"ssaa-rgss4", MethodKind::ssaa, PatternId::rgss4, 1, "SSAA 4-sample rotated grid, shaded per sample"},
    {"msaa4", MethodKind::msaa, PatternId::msaa4, 1, "MSAA 4x: coverage per sample, shaded once per pixel, resolve"},
    {"fxaa", MethodKind::fxaa, PatternId::centre, 1, "FXAA post-process on the 1-sample image (default preset)"},
    {"taa8", MethodKind::taa, PatternId::centre, 8, "TAA: 8 Halton(2,3)-jittered frames, running mean"},
};

inline std::span<const Method> methods() { return kMethods; }

// TAA with n frames (the study's taa1, taa2, … taa32).
inline Method taa_frames(int n) {
    static const char* const names[] = {"taa1", "taa2", "taa4", "taa8", "taa16", "taa32"};
    const int ns[] = {1, 2, 4, 8, 16, 32};
    for (int i = 0; i < 6; ++i)
        if (ns[i] == n) return {names[i], MethodKind::taa, PatternId::centre, n, "TAA, n jittered frames"};
    throw InputError("taa_frames", fmt::format("{} frames is not one of 1, 2, 4, 8, 16, 32", n));
}

// The method called `name`, or an InputError naming `where` that lists the known names.
inline Method find_method(std::string_view name, const std::string& where = "--aa") {
    std::string known;
    for (const Method& m : methods()) {
        if (m.name == name) return m;
        known += (known.empty() ? "" : ", ") + std::string(m.name);
    }
    throw InputError(where, fmt::format("'{}' is not an antialiasing method (known: {})", name, known));
}

inline SamplePattern pattern_of(const Method& m) {
    switch (m.pattern) {
        case PatternId::grid2: return ordered_grid(2);
        case PatternId::grid4: return ordered_grid(4);
        case PatternId::rgss4: return rotated_grid_4();
        case PatternId::msaa4: return msaa4_pattern();
        default: return SamplePattern{};
    }
}

inline int samples_of(const Method& m) {
    switch (m.pattern) {
        case PatternId::grid2:
        case PatternId::rgss4:
        case PatternId::msaa4: return 4;
        case PatternId::grid4: return 16;
        default: return 1;
    }
}

// Renders draws with one method into a width × height RGBA image. Keeps the
// renderer, framebuffer and history between calls (a stream of frames
// allocates nothing after the first). Depth is the sample renderer's depth
// policy (Lab 5 passes its z-buffer; the renderer clears it every frame).
template <class Shader = FlatShader, class Depth = NoDepth>
class MethodRenderer {
public:
    explicit MethodRenderer(int threads = 0) : renderer_(threads) {}
    int threads() const noexcept { return renderer_.threads(); }
    SampleRenderer<Depth, Shader>& renderer() noexcept { return renderer_; }
    const SampleRenderer<Depth, Shader>& renderer() const noexcept { return renderer_; }

    // The picture; stages and counters go to `report` (TAA: summed over its frames).
    const ImageF& render(const Method& m, std::span<const DrawCall> draws, int width, int height,
                         const glm::vec4& background, CullMode cull, RunReport& report,
                         const FxaaSettings& fxaa_settings = FxaaSettings{}, const Shader& shader = Shader{}) {
        if (fb_.width() != width || fb_.height() != height) fb_ = Framebuffer(width, height);
        SampleOptions o;
        o.cull = cull;
        o.pattern = pattern_of(m);
        o.rate = m.kind == MethodKind::ssaa ? ShadingRate::per_sample : ShadingRate::per_pixel;
        if (m.kind != MethodKind::taa) {
            {
                ScopedStage stage(report, "clear");
                fb_.clear(background);
            }
            renderer_.render(draws, o, fb_, report, shader);
            if (m.kind != MethodKind::fxaa) return fb_.color();
            ScopedStage stage(report, "fxaa");
            out_ = fxaa(fb_.color(), fxaa_settings);
            return out_;
        }
        for (int f = 0; f < m.frames; ++f) {
            o.pattern = SamplePattern{};
            o.pattern.offset[0] = taa_jitter(f);
            {
                ScopedStage stage(report, "clear");
                fb_.clear(background);
            }
            renderer_.render(draws, o, fb_, report, shader);
            ScopedStage stage(report, "taa accumulate");
            if (f == 0 && (out_.width() != width || out_.height() != height || out_.channels() != 4))
                out_ = ImageF(width, height, 4);  // the history's storage (frame 0 is copied into it)
            taa_accumulate(out_, fb_.color(), f);
        }
        return out_;
    }

private:
    SampleRenderer<Depth, Shader> renderer_;
    Framebuffer fb_;
    ImageF out_;
};

}  // namespace rasterlab::lab4

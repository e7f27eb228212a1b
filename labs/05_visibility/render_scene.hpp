#pragma once
// How rasterlab_render draws a planned frame (given; read it, do not edit it).
//
// The render plan (common/src/pipeline.cpp, scene_depth_need) decides whether
// the scene needs a depth buffer; this header picks the renderer accordingly,
// so a scene that needs none never allocates one:
//   depth needed     → lab5::MethodRenderer<ZBuffer>: Lab 4's method (1 sample,
//                      SSAA, MSAA with depth per sample, FXAA, TAA) with Lab 5's
//                      z-buffer;
//   no depth, --aa none → Lab 3's FlatRenderer (submission order);
//   no depth, a method  → lab4::MethodRenderer<> (NoDepth).
// The counter "depth buffer allocations" in the report is how many times a
// depth buffer was (re)allocated: 0 on the paths without one.
#include <memory>
#include <span>

#include "03_rasterization/draw.hpp"
#include "04_antialiasing/methods.hpp"
#include "05_visibility/renderer.hpp"
#include "rasterlab/pipeline.hpp"

namespace rasterlab::lab5 {

// Lab 4's lab4::MethodRenderer with a depth policy (the same passes: clear,
// render, then FXAA or TAA accumulation), so every method depth-tests.
template <class Depth = ZBuffer, class Shader = lab4::FlatShader>
class MethodRenderer {
public:
    explicit MethodRenderer(int threads = 0) : renderer_(threads) {}
    lab4::SampleRenderer<Depth, Shader>& renderer() noexcept { return renderer_; }

    const ImageF& render(const lab4::Method& m, std::span<const lab3::DrawCall> draws, int width, int height,
                         const glm::vec4& background, CullMode cull, RunReport& report,
                         const lab4::FxaaSettings& fxaa_settings = lab4::FxaaSettings{}, const Shader& shader = Shader{}) {
        if (fb_.width() != width || fb_.height() != height) fb_ = Framebuffer(width, height);
        lab4::SampleOptions o;
        o.cull = cull;
        o.pattern = lab4::pattern_of(m);
        o.rate = m.kind == lab4::MethodKind::ssaa ? lab4::ShadingRate::per_sample : lab4::ShadingRate::per_pixel;
        const int frames = m.kind == lab4::MethodKind::taa ? m.frames : 1;
        for (int f = 0; f < frames; ++f) {
            if (m.kind == lab4::MethodKind::taa) {
                o.pattern = lab4::SamplePattern{};
                o.pattern.offset[0] = lab4::taa_jitter(f);
            }
            {
                ScopedStage stage(report, "clear");
                fb_.clear(background);
            }
            renderer_.render(draws, o, fb_, report, shader);  // clears the depth buffer too
            if (m.kind == lab4::MethodKind::taa) {
                ScopedStage stage(report, "taa accumulate");
                if (f == 0 && (out_.width() != width || out_.height() != height || out_.channels() != 4))
                    out_ = ImageF(width, height, 4);
                lab4::taa_accumulate(out_, fb_.color(), f);
            }
        }
        if (m.kind == lab4::MethodKind::taa) return out_;
        if (m.kind != lab4::MethodKind::fxaa) return fb_.color();
        ScopedStage stage(report, "fxaa");
        out_ = lab4::fxaa(fb_.color(), fxaa_settings);
        return out_;
    }

private:
    lab4::SampleRenderer<Depth, Shader> renderer_;
    Framebuffer fb_;
    ImageF out_;
};

// Draws one frame as the plan says and returns the picture (valid until the
// next call on the same renderers).
class PlannedRenderer {
public:
    explicit PlannedRenderer(int threads = 0) : threads_(threads) {}

    const ImageF& render(const RenderPlan& plan, const lab4::Method& m, std::span<const lab3::DrawCall> draws,
                         const glm::vec4& background, RunReport& report) {
        int allocations = 0;
        const ImageF* image = nullptr;
        if (plan.depth) {
            if (!depth_) depth_ = std::make_unique<MethodRenderer<ZBuffer>>(threads_);
            image = &depth_->render(m, draws, plan.width, plan.height, background, plan.cull, report);
            allocations = depth_->renderer().depth().allocations();
        } else if (m.kind == lab4::MethodKind::none) {
            if (!flat_) flat_ = std::make_unique<lab3::FlatRenderer>(threads_);
            if (fb_.width() != plan.width || fb_.height() != plan.height) fb_ = Framebuffer(plan.width, plan.height);
            {
                ScopedStage stage(report, "clear");
                fb_.clear(background);
            }
            flat_->render(draws, plan.cull, fb_, report);
            image = &fb_.color();
        } else {
            if (!methods_) methods_ = std::make_unique<lab4::MethodRenderer<>>(threads_);
            image = &methods_->render(m, draws, plan.width, plan.height, background, plan.cull, report);
        }
        report.add_count("depth buffer allocations", allocations);
        return *image;
    }

private:
    int threads_;
    std::unique_ptr<MethodRenderer<ZBuffer>> depth_;
    std::unique_ptr<lab3::FlatRenderer> flat_;
    std::unique_ptr<lab4::MethodRenderer<>> methods_;
    Framebuffer fb_;
};

}  // namespace rasterlab::lab5

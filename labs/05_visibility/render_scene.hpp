#pragma once
// How rasterlab_render draws a planned frame (given; read it, do not edit it).
//
// The render plan (engine/src/render_plan.cpp, scene_depth_need) decides whether
// the scene needs a depth buffer; this header picks the renderer accordingly,
// so a scene that needs none never allocates one:
//   depth needed     → lab5::MethodRenderer<engine::ZBuffer>: Lab 4's method (1 sample,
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
#include "rasterlab/engine/render_plan.hpp"
#include "rasterlab/engine/counters.hpp"

namespace rasterlab::lab5 {

// Lab 4's lab4::MethodRenderer with a depth policy (the same passes: clear,
// render, then FXAA or TAA accumulation), so every method depth-tests.
template <class Depth = engine::ZBuffer, class Shader = lab4::FlatShader>
using MethodRenderer = lab4::MethodRenderer<Shader, Depth>;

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
            if (!depth_) depth_ = std::make_unique<MethodRenderer<engine::ZBuffer>>(threads_);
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
        report.add_count(counters::depth_buffer_allocations, allocations);
        return *image;
    }

private:
    int threads_;
    std::unique_ptr<MethodRenderer<engine::ZBuffer>> depth_;
    std::unique_ptr<lab3::FlatRenderer> flat_;
    std::unique_ptr<lab4::MethodRenderer<>> methods_;
    Framebuffer fb_;
};

}  // namespace rasterlab::lab5

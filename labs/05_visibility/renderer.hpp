#pragma once
// Lab 5's renderer (read it; you do not edit it): Lab 4's sample renderer with
// the z-buffer of this lab as its depth policy.
//
//   lab5::DepthRenderer<Shader> = lab4::SampleRenderer<engine::ZBuffer, Shader>
//
// Per frame: Lab 3's front end (clip, snap, setup, binning); engine::ZBuffer::begin_frame
// clears one float per sample to the far plane (1.0); depth_plane (Lab5.T2) per
// emitted triangle, in parallel; then per tile, per triangle in submission
// order, per sample: coverage → depth_test_tile (Lab5.T3) → shading of what is
// left (the EARLY depth test: a fragment that fails is never shaded). With one
// sample per pixel there is no sample buffer; with MSAA each sample has its own
// depth ("结合msaa的话z-buffer需要对每个采样点记录深度") and the colour samples
// are resolved per tile (Lab 4).
//
// The early depth test's saving is counted on request
// (renderer.depth().count_rejected(true)): record_early_depth() adds the
// counters "fragments rejected by the depth test (not shaded: early depth
// test)" and "shader invocations with a late depth test" (with S = 1: the
// invocations plus the rejected fragments — what shading before testing costs).
#include "04_antialiasing/sample_draw.hpp"
#include "05_visibility/visibility.hpp"
#include "rasterlab/engine/zbuffer.hpp"
#include "rasterlab/report.hpp"
#include "rasterlab/engine/counters.hpp"

namespace rasterlab::lab5 {

template <class Shader = lab4::FlatShader>
using DepthRenderer = lab4::SampleRenderer<engine::ZBuffer, Shader>;

// Copies the depth test's rejection count of the last frame(s) into `report`
// (requires count_rejected(true) before rendering; resets the count).
template <class Renderer>
void record_early_depth(Renderer& r, RunReport& report) {
    const long long rejected = r.depth().rejected();
    report.add_count(counters::fragments_rejected_early, rejected);
    report.add_count(counters::shader_invocations_late_depth, report.count(counters::shader_invocations) + rejected);
    r.depth().reset_rejected();
}

}  // namespace rasterlab::lab5

// The method table on the lab's scenes: each method's error against the exact
// area coverage (computed here with OpenCV's convex intersection, not with
// your pixel_coverage) stays under a bound; TAA converges; and a 0-point
// diagnostic prints the study's table (errors only: tests never time).
// FXAA (Lab4.T4, which a course may make a bonus task) has tests of its own
// here (lab4.aa.fxaa.*): no other test needs your fxaa.
#include "support/catch.hpp"

#include <iostream>

#include "04_antialiasing/study.hpp"
#include "aa_util.hpp"

using namespace aatest;

TEST_CASE("lab4.aa.methods.study_table", "[lab04][task:T3][points:0]") {
    // Diagnostic: the errors of every method but FXAA on every scene (no timing);
    // FXAA's rows are lab4.aa.fxaa.study_table.
    std::vector<Method> ms;
    for (const Method& m : methods())
        if (m.kind != MethodKind::fxaa) ms.push_back(m);
    for (int n : {1, 2, 4, 16, 32}) ms.push_back(taa_frames(n));
    const std::vector<StudyRow> rows = run_study(study_scenes(1), ms, 2, 0);
    std::cout << study_table(rows);
    CHECK(rows.size() == 3 * ms.size());
}

TEST_CASE("lab4.aa.fxaa.study_table", "[lab04][task:T4][points:0]") {
    // Diagnostic: FXAA's rows of the study's table, beside one sample per pixel
    // (the picture FXAA post-processes), on every scene (no timing).
    const std::vector<Method> ms{find_method("none"), find_method("fxaa")};
    const std::vector<StudyRow> rows = run_study(study_scenes(1), ms, 2, 0);
    std::cout << study_table(rows);
    CHECK(rows.size() == 3 * ms.size());
}
namespace {
struct Bound {
    const char* method;
    double rmse[3];  // starburst, text, objects (study_scenes(1)); measured × ~1.2
};
// Measured with the reference solution (the table of docs/labs/appendix/04-antialiasing-studies.md),
// rounded up by about 20 %: a correct implementation meets them with room.
constexpr Bound kBounds[] = {
    {"none", {0.135, 0.135, 0.0115}},
    {"ssaa4", {0.047, 0.046, 0.0045}},
    {"ssaa16", {0.017, 0.017, 0.0017}},
    {"ssaa-rgss4", {0.050, 0.048, 0.0039}},
    {"msaa4", {0.050, 0.049, 0.0035}},
    // FXAA: the contract leaves its luma weights, direction estimate, search
    // steps and sub-pixel curve free (T4), so its bounds are the reference's
    // RMSE (0.0632, 0.0968, 0.0042) × 1.4, not × 1.2: a variant with Rec. 709
    // luma, a Sobel direction and one-pixel steps measured 0.0604, 0.0849,
    // 0.0047 (up to 12 % above the reference). On text the bound lies above
    // `none`'s 0.111, so there the ranking check of lab4.aa.fxaa.error_bounds
    // (FXAA beats one sample per pixel) is the one that binds.
    {"fxaa", {0.089, 0.136, 0.0059}},
    {"taa8", {0.038, 0.037, 0.0030}},
};

bool is_fxaa(const Bound& b) { return find_method(b.method).kind == MethodKind::fxaa; }
}  // namespace

TEST_CASE("lab4.aa.methods.error_bounds", "[lab04][task:T3][points:3]") {
    // Every method of kBounds but FXAA (its bounds and its ranking against `none`
    // are lab4.aa.fxaa.error_bounds).
    const std::vector<AaScene> scenes = study_scenes(1);
    std::vector<Reference> refs;
    for (const AaScene& s : scenes) refs.push_back(opencv_scene_reference(s));
    std::vector<const Bound*> bounds;  // none, ssaa4, ssaa16, … in kBounds' order
    for (const Bound& b : kBounds)
        if (!is_fxaa(b)) bounds.push_back(&b);
    std::vector<std::vector<double>> rmse(scenes.size());
    for (const Bound* b : bounds) {
        const Method m = find_method(b->method);
        for (std::size_t k = 0; k < scenes.size(); ++k) {
            const ErrorStats e = scene_error(m, scenes[k], refs[k]);
            INFO(b->method << " on " << scenes[k].name << ": RMSE " << e.rmse << ", max " << e.max_abs);
            CHECK(e.rmse < b->rmse[k]);
            rmse[k].push_back(e.rmse);
        }
    }
    // Every method beats one sample per pixel; 16 samples beat 4.
    for (std::size_t k = 0; k < scenes.size(); ++k) {
        INFO(scenes[k].name);
        for (std::size_t i = 1; i < rmse[k].size(); ++i) {
            INFO(bounds[i]->method << " against " << bounds[0]->method);
            CHECK(rmse[k][i] < rmse[k][0]);
        }
        CHECK(rmse[k][2] < 0.5 * rmse[k][1]);
    }
    // SSAA 4x4's worst pixel: within 1/4 of the contrast on the solids.
    CHECK(scene_error(find_method("ssaa16"), scenes[2], refs[2]).max_abs < 0.07);
}

TEST_CASE("lab4.aa.fxaa.error_bounds", "[lab04][task:T4][points:1]") {
    // FXAA's part of lab4.aa.methods.error_bounds: under its bound (kBounds) on
    // every scene, and better than one sample per pixel.
    const std::vector<AaScene> scenes = study_scenes(1);
    const Bound* fx = nullptr;
    for (const Bound& b : kBounds)
        if (is_fxaa(b)) fx = &b;
    REQUIRE(fx != nullptr);
    REQUIRE(std::string_view(kBounds[0].method) == "none");
    for (std::size_t k = 0; k < scenes.size(); ++k) {
        const Reference ref = opencv_scene_reference(scenes[k]);
        const ErrorStats e = scene_error(find_method(fx->method), scenes[k], ref);
        const ErrorStats none = scene_error(find_method(kBounds[0].method), scenes[k], ref);
        INFO(fx->method << " on " << scenes[k].name << ": RMSE " << e.rmse << ", max " << e.max_abs << "; "
                        << kBounds[0].method << ": RMSE " << none.rmse);
        CHECK(e.rmse < fx->rmse[k]);
        CHECK(e.rmse < none.rmse);
    }
}

TEST_CASE("lab4.aa.taa.error_falls_with_frames", "[lab04][task:T5][points:2]") {
    // TAA = the samples of MSAA spread over time: the running mean of N
    // jittered frames is the N-sample average at the jitter positions, and its
    // error against the exact coverage falls as frames accumulate.
    const std::vector<AaScene> scenes = study_scenes(1);
    for (const AaScene& s : scenes) {
        INFO(s.name);
        const Reference ref = opencv_scene_reference(s);
        double last = 1e9;
        for (int n : {1, 2, 4, 8, 16, 32}) {
            const ErrorStats e = scene_error(taa_frames(n), s, ref);
            INFO(n << " frames: RMSE " << e.rmse);
            CHECK(e.rmse < last);
            last = e.rmse;
        }
        CHECK(last < 0.25 * scene_error(taa_frames(1), s, ref).rmse);
    }
    // 8 frames against one render with the 8 jitter offsets as its samples.
    const AaScene& s = scenes[0];
    const std::vector<lab3::DrawCall> draws = s.draws();
    const ImageF taa = render_method(taa_frames(8), draws, s.width, s.height, s.background, s.cull);
    SamplePattern p;
    p.count = 8;
    for (int f = 0; f < 8; ++f) p.offset[static_cast<std::size_t>(f)] = taa_jitter(f);
    SampleRenderer<> r(1);
    Framebuffer fb(s.width, s.height);
    fb.clear(s.background);
    SampleOptions o;
    o.pattern = p;
    o.cull = s.cull;
    RunReport report;
    r.render(draws, o, fb, report);
    CHECK(error_against(taa, fb.color()).max_abs < 1e-5);
}

// Lab4.T6 pixel_coverage, and the exact-coverage reference built on it
// (labs/04_antialiasing/reference.hpp). References: hand-computed areas and
// OpenCV's cv::intersectConvexConvex.
#include "support/catch.hpp"

#include <random>

#include "aa_util.hpp"

using namespace aatest;
using V = glm::dvec2;

TEST_CASE("lab4.aa.reference.pixel_coverage", "[lab04][task:T6][points:3]") {
    const std::array<V, 3> big{V(0, 0), V(10, 0), V(0, 10)};
    CHECK(pixel_coverage(big, 2, 3) == 1.0);                 // inside
    CHECK(pixel_coverage(big, 4, 4) == 1.0);                 // touches the hypotenuse at a corner
    CHECK(pixel_coverage(big, 11, 2) == 0.0);                // outside
    CHECK(pixel_coverage(big, -1, 0) == 0.0);
    CHECK(pixel_coverage(big, 4, 5) == Approx(0.5).margin(1e-12));  // the diagonal halves it
    CHECK(pixel_coverage(big, 9, 0) == Approx(0.5).margin(1e-12));
    CHECK(pixel_coverage(big, 9, 1) == 0.0);                 // only the corner (9, 1)
    // The other winding gives the same areas.
    const std::array<V, 3> cw{V(0, 0), V(0, 10), V(10, 0)};
    CHECK(pixel_coverage(cw, 4, 5) == Approx(0.5).margin(1e-12));
    CHECK(pixel_coverage(cw, 2, 3) == 1.0);
    // Inside one pixel: its own area.
    CHECK(pixel_coverage({V(0.25, 0.25), V(0.75, 0.25), V(0.25, 0.75)}, 0, 0) == Approx(0.125).margin(1e-15));
    // A vertical half: x in [3.5, 20] over pixel (3, 7) → 0.5; a quarter step.
    CHECK(pixel_coverage({V(3.5, -10), V(20, -10), V(3.5, 30)}, 3, 7) == Approx(0.5).margin(1e-12));
    // Zero area → 0.
    CHECK(pixel_coverage({V(0, 0), V(5, 5), V(10, 10)}, 2, 2) == 0.0);
    // Random triangles against OpenCV's convex intersection.
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(-3.0, 7.0);
    int wrong = 0;
    for (int i = 0; i < 300; ++i) {
        std::array<V, 3> t;
        for (V& v : t) v = V(std::round(u(rng) * 256) / 256, std::round(u(rng) * 256) / 256);
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) wrong += std::abs(pixel_coverage(t, x, y) - opencv_coverage(t, x, y)) > 2e-5;
    }
    CHECK(wrong == 0);
}

TEST_CASE("lab4.aa.reference.overlap_assumption", "[lab04][task:T6][points:1][extreme]") {
    // The reference adds the triangles' coverages (exact when they do not
    // overlap). Every lab scene meets that: no pixel is covered more than once.
    for (const AaScene& s : {starburst_scene(96, 96, 24), text_scene(96, 48), objects_scene(128, 72)}) {
        INFO(s.name);
        ThreadPool pool(1);
        lab3::FrontEnd fe;
        lab3::FrontEndOptions o;
        o.cull = s.cull;
    o.box_margin = kMaxSampleOffset;  // keep triangles that cover no pixel centre
        RunReport report;
        const std::vector<lab3::DrawCall> draws = s.draws();
        fe.run(pool, draws, s.width, s.height, o, report);
        const Reference mine = exact_coverage_reference(fe, s.background);
        const Reference cv = opencv_reference(fe, s.background);
        CHECK(mine.max_coverage_sum <= 1.0 + 1e-9);
        CHECK(mine.max_coverage_sum > 0.99);  // something fully covers a pixel
        CHECK(error_against(mine.image, cv.image).max_abs < 1e-4);
    }
    // An overlapping pair is caught: the sum exceeds 1 where they overlap.
    FlatDraws d;
    const int w = 16, h = 16;
    d.add({{px(1, 1), px(12, 1), px(1, 12)}, {px(2, 2), px(14, 2), px(2, 14)}}, {1, 1, 1, 1}, w, h);
    ThreadPool pool(1);
    lab3::FrontEnd fe;
    RunReport report;
    lab3::FrontEndOptions o;
    o.cull = CullMode::none;
    fe.run(pool, d.draws, w, h, o, report);
    CHECK(exact_coverage_reference(fe, {0, 0, 0, 1}).max_coverage_sum == Approx(2.0).margin(1e-9));
}

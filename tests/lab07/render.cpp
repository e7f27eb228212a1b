// Lab 7 through the renderer: every filter of the method table on a plane to
// the horizon and a grazing plane (no NaN, defined colours), thread
// independence, and a 0-point diagnostic with each filter's error against the
// 16×16-supersampled reference (labs/07_textures/study.hpp). The filters of
// T3–T9 and the anisotropic ones (T10–T14, which a course may make bonus) are
// checked in separate test cases with the same checks.
#include "support/catch.hpp"

#include <cmath>

#include "07_textures/study.hpp"
#include "lab07_util.hpp"
#include "rasterlab/engine/counters.hpp"

using namespace lab7test;
namespace st = rasterlab::lab7::study;

namespace {
bool all_finite(const ImageF& img) {
    for (float v : img.storage())
        if (!std::isfinite(v)) return false;
    return true;
}

// Camera 0.03 units above a 100-unit plane (the near plane at 0.05 still lets
// the ground fill the lower half): near the horizon ρ reaches ~10⁴ texels and
// the footprint is extremely anisotropic. Every filter of the table with
// anisotropic(f) == aniso.
void check_grazing_finite(bool aniso) {
    st::Scene7 s = st::checker_plane(96, 64);
    s.mvp = st::camera({0.0f, 0.03f, 0.0f}, {0.0f, 0.03f, -4.0f}, 60.0f, 96, 64, 200.0f);
    st::FilterRenderer r(1);
    for (const FilterMethod& f : filters()) {
        if (anisotropic(f) != aniso) continue;
        INFO(f.name);
        const FilteredTexture t(s.texture, f);
        RunReport report;
        const ImageF& img = r.render(s, t, report);
        CHECK(all_finite(img));
        CHECK(report.count(counters::fragments) > 1000);
        // Every texel colour is in [0, 1]; bicubic may ring by up to 0.28 of the range.
        for (float v : img.storage()) {
            INFO("pixel (" << (&v - img.storage().data()) / img.channels() % img.width() << ", "
                           << (&v - img.storage().data()) / img.channels() / img.width() << "), channel "
                           << (&v - img.storage().data()) % img.channels());
            CHECK(v >= -0.29f);
            CHECK(v <= 1.29f);
            if (v < -0.29f || v > 1.29f) break;
        }
    }
}
}  // namespace

TEST_CASE("lab7.render.grazing_all_filters_finite", "[lab07][task:T9][points:1][extreme]") {
    // The filters of T3–T9 (nearest, bilinear, bicubic, mip-nearest, trilinear);
    // the anisotropic ones: lab7.render.grazing_anisotropic_finite.
    check_grazing_finite(false);
}

TEST_CASE("lab7.render.grazing_anisotropic_finite", "[lab07][task:T14][points:1][extreme]") {
    // The same checks for the anisotropic filters (ripmap, sat, ewa: T10–T14).
    check_grazing_finite(true);
}

TEST_CASE("lab7.render.threads_bit_identical", "[lab07][task:T9][points:1]") {
    const st::Scene7 s = st::checker_plane(130, 70);
    const FilteredTexture t(s.texture, find_filter("trilinear"));
    st::FilterRenderer one(1), two(2);
    RunReport r1, r2;
    const ImageF a = one.render(s, t, r1);
    const ImageF b = two.render(s, t, r2);
    CHECK(a == b);
}

TEST_CASE("lab7.render.screen_space_is_wrong", "[lab07][task:T1][points:1]") {
    // The same plane with screen-space uv: the checker lines bend along the
    // triangle diagonals; many pixels change (perspective interpolation matters).
    const st::Scene7 s = st::checker_plane(96, 64);
    // Trilinear: a filter that does not alias, so the difference is the uv's, not
    // moiré (not ewa: T14 may be bonus). Screen-space is ~4.5× worse here.
    const FilteredTexture t(s.texture, find_filter("trilinear"));
    st::FilterRenderer r(1);
    RunReport rep;
    const ImageF persp = r.render(s, t, rep, Interpolation::perspective);
    const ImageF screen = r.render(s, t, rep, Interpolation::screen);
    const st::Reference ref = st::reference(s, 1);
    long long n = 0;
    const double e_persp = st::texture_rmse(persp, ref, &n), e_screen = st::texture_rmse(screen, ref);
    INFO("RMSE vs reference over " << n << " pixels: perspective " << e_persp << ", screen-space " << e_screen);
    CHECK(e_screen > 2 * e_persp);
}

TEST_CASE("lab7.render.filter_errors", "[lab07][task:T9][points:0][diagnostic]") {
    // Small version of the study: RMSE of each filter of T3–T9 vs the 256-sample
    // reference (the anisotropic filters: lab7.render.filter_errors_anisotropic).
    const st::Scene7 s = st::checker_plane(80, 60);
    const st::Reference ref = st::reference(s, 1);
    st::FilterRenderer r(1);
    double nearest = 0, trilinear = 0;
    for (const FilterMethod& f : filters()) {
        if (anisotropic(f)) continue;
        const FilteredTexture t(s.texture, f);
        RunReport rep;
        const double e = st::texture_rmse(r.render(s, t, rep), ref);
        WARN(f.name << ": RMSE " << e);
        if (f.name == "nearest") nearest = e;
        if (f.name == "trilinear") trilinear = e;
    }
    CHECK(trilinear < nearest);
}

TEST_CASE("lab7.render.filter_errors_anisotropic", "[lab07][task:T14][points:0][diagnostic]") {
    // The same for the anisotropic filters (T10–T14), with trilinear (T9) as the
    // error to beat.
    const st::Scene7 s = st::checker_plane(80, 60);
    const st::Reference ref = st::reference(s, 1);
    st::FilterRenderer r(1);
    double trilinear = 0, ewa = 0;
    for (const FilterMethod& f : filters()) {
        if (!anisotropic(f) && f.name != "trilinear") continue;
        const FilteredTexture t(s.texture, f);
        RunReport rep;
        const double e = st::texture_rmse(r.render(s, t, rep), ref);
        WARN(f.name << ": RMSE " << e);
        if (f.name == "trilinear") trilinear = e;
        if (f.name == "ewa") ewa = e;
    }
    CHECK(ewa < trilinear);
}

// Lab 2 — ill-conditioned cameras [extreme]: a huge far/near ratio, nearly
// closed and nearly flat fields of view, extreme aspect ratios. Stated
// behaviour: the matrices are finite (never NaN), the frustum's corners still
// land on the NDC cube's corners within 1e-5, and the identities with GLM hold.
// What is lost is depth RESOLUTION, which the first test measures and reports.
#include "support/catch.hpp"

#include <cmath>

#include "02_viewing/viewing.hpp"
#include "lab02_util.hpp"

using namespace rasterlab::lab2;
using namespace lab2test;

namespace {

// All the checks one camera must pass; fovy and aspect as passed (float).
void check_camera(float fovy, float aspect, float n, float f) {
    INFO("fovy " << fovy << ", aspect " << aspect << ", n " << n << ", f " << f);
    const Frustum fr = frustum_from_fovy(fovy, aspect, n);
    const double t = -double(n) * std::tan(double(fovy) / 2), r = double(aspect) * t;
    CHECK(std::isfinite(fr.t));
    CHECK(double(fr.t) == Approx(t).epsilon(1e-6));
    CHECK(double(fr.r) == Approx(r).epsilon(1e-6));
    const glm::mat4 p = m_persp(fovy, aspect, n, f);
    const glm::mat4 c = m_clip(fovy, aspect, n, f);
    REQUIRE(all_finite(p));
    REQUIRE(all_finite(c));
    const glm::dmat4 gl = glm::perspectiveRH_NO(double(fovy), double(aspect), -double(n), -double(f));
    CHECK(close(p, diag(-1, -1, 1, -1) * gl));
    CHECK(close(c, flip_z() * gl));
    for (const Corner& k : frustum_corners(-r, r, -t, t, n, f)) {
        INFO("corner (" << k.point.x << ", " << k.point.y << ", " << k.point.z << ")");
        CHECK(max_abs_diff(project(p, k.point), k.ndc) <= 1e-5);
        CHECK(max_abs_diff(project(c, k.point), k.ndc) <= 1e-5);
    }
}

// NDC z of the point (0, 0, z), computed in FLOAT as a float pipeline would.
float ndc_z_float(const glm::mat4& m, float z) {
    const glm::vec4 h = m * glm::vec4(0, 0, z, 1);
    return h.z / h.w;
}

}  // namespace

TEST_CASE("lab2.extreme.near_far_ratio", "[lab02][task:T7][points:3][extreme]") {
    // near 1e-4, far 1e7: f/n = 1e11.
    const float n = -1e-4f, f = -1e7f;
    check_camera(float(pi / 3), 16.0f / 9.0f, n, f);
    // The resolution loss. With f ≫ |n|, NDC z ≈ −1 + 2|n|/d at distance d, and
    // float32 values just above −1 are 2^-24 ≈ 6e-8 apart, so two depths closer
    // than Δd ≈ 2^-24 · d² / (2|n|) (≈ 3e-4 · d² here) get the same NDC z.
    const glm::mat4 m = m_clip(float(pi / 3), 16.0f / 9.0f, n, f);
    for (double d : {1.0, 100.0, 1e4})  // reported with the results, not asserted
        WARN("near 1e-4, far 1e7: at distance " << d << " adjacent float32 NDC z values are ~"
                                                << std::ldexp(1.0, -24) * d * d / 2e-4 << " apart in view space");
    // Still resolved near the camera: 1 and 1.01 differ in NDC z (by ~2e-6, 30 ulp) …
    CHECK(ndc_z_float(m, -1.0f) > ndc_z_float(m, -1.01f));
    // … but 1e5 and 1e6 (10 times further!) are at most one float ulp of −1 apart:
    // indistinguishable in a float32 depth buffer. This is the stated limitation.
    const float a = ndc_z_float(m, -1e5f), b = ndc_z_float(m, -1e6f);
    INFO("NDC z at 1e5: " << a << ", at 1e6: " << b);
    CHECK(std::abs(double(a) - double(b)) <= std::ldexp(1.0, -23));
    CHECK(std::abs(double(a) + 1.0) <= std::ldexp(1.0, -23));
}

TEST_CASE("lab2.extreme.fovy", "[lab02][task:T7][points:2][extreme]") {
    check_camera(1e-3f, 1.0f, -0.1f, -100.0f);                     // a telescope
    check_camera(float(179.0 * pi / 180.0), 1.0f, -0.1f, -100.0f);  // almost a half-space: t = 114.6·|n|
}

TEST_CASE("lab2.extreme.aspect", "[lab02][task:T7][points:2][extreme]") {
    check_camera(float(pi / 4), 1e-3f, -0.1f, -100.0f);
    check_camera(float(pi / 4), 1e3f, -0.1f, -100.0f);
}

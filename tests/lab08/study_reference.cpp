// Lab 8's study (labs/08_shadows/study.hpp): the ray-cast reference against an
// analytic shadow, and shadow-map error against it — the error falls with the
// map's resolution, and the RMSE of PCF keeps to the bounds its definition
// gives. Not timed (the timing is the figure's: labs/08_shadows/figures_study.cpp).
#include "support/catch.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "study_util.hpp"

using namespace lab8study;

TEST_CASE("lab8.study.reference_matches_analytic_square", "[lab08][task:T9][points:3]") {
    for (const glm::vec3 dir : {glm::vec3(-0.4f, -1.0f, -0.3f), glm::vec3(0.9f, -0.6f, 0.4f)}) {
        INFO("light direction (" << dir.x << ", " << dir.y << ", " << dir.z << ")");
        const st::StudyScene s = st::square_scene(160, 120, dir);
        const Bvh bvh(st::world_triangles(s));
        REQUIRE(bvh.triangles() == 4);
        const glm::dvec3 l = -glm::normalize(glm::dvec3(s.light.direction));
        const double eps = 1e-6;
        // A grid of ground points, and of points on the square (nothing above them: lit).
        int shadowed = 0, lit = 0;
        for (int i = 0; i <= 150; ++i)
            for (int j = 0; j <= 150; ++j) {
                INFO("ground point " << i << ", " << j << ": x " << -3.75 + 0.05 * i << ", z " << -3.75 + 0.05 * j);
                const glm::dvec3 Q(-3.75 + 0.05 * i, 0.0, -3.75 + 0.05 * j);
                const double m = directional_margin(Q, l, 1.0);
                if (std::abs(m) < 1e-6) continue;
                const bool vis = st::ray_visible(bvh, s.light, Q, {0, 1, 0}, eps);
                REQUIRE(vis == (m < 0));
                ++(vis ? lit : shadowed);
                if (i % 10 == 0 && j % 10 == 0) {
                    const glm::dvec3 T(-0.5 + i / 150.0, 1.0, -0.5 + j / 150.0);
                    REQUIRE(st::ray_visible(bvh, s.light, T, {0, 1, 0}, eps));
                }
            }
        CHECK(shadowed > 300);  // the square's shadow: 1/64 of the ground or more
        CHECK(lit > 15000);
        // Through the eye: every shaded ground pixel agrees with the analytic shadow.
        const st::EyePoints e = st::eye_points(s, bvh);
        const std::vector<float> ref = st::reference_visibility(s, bvh, e);
        int ground = 0, ground_shadowed = 0;
        for (std::size_t i = 0; i < ref.size(); ++i) {
            INFO("pixel (" << i % e.width << ", " << i / e.width << ")");
            if (!e.shaded[i] || std::abs(e.p[i].y) > 1e-9) continue;
            const double m = directional_margin(e.p[i], l, 1.0);
            if (std::abs(m) < 1e-6) continue;
            REQUIRE(ref[i] == (m < 0 ? 1.0f : 0.0f));
            ++ground;
            ground_shadowed += m > 0 ? 1 : 0;
        }
        CHECK(ground > 10000);
        CHECK(ground_shadowed > 100);
    }
}

namespace {
std::vector<double> pcf1_errors(const st::StudyScene& s, const std::vector<int>& res) {
    st::Lab8ShadowMaps m(1);
    std::vector<double> e;
    for (const st::StudyRow& r : st::run_study(s, m, res, {1}, 0)) e.push_back(r.err.wrong_fraction);
    return e;
}
}  // namespace

TEST_CASE("lab8.study.error_decreases_with_resolution", "[lab08][task:T9][points:3]") {
    // PCF 1 (the notes' hard shadow): the fraction of shaded pixels with the
    // wrong visibility falls as the map gets finer (「shadow mapping › 问题」:
    // "Quality depends on shadow map resolution").
    const std::vector<int> res = {256, 512, 1024, 2048};
    for (const st::StudyScene& s : {st::square_scene(160, 120), st::bench_scene(240, 135)}) {
        INFO(s.name);
        const std::vector<double> e = pcf1_errors(s, res);
        std::ostringstream table;  // the whole error table, shown with any failure below
        for (std::size_t i = 0; i < e.size(); ++i) table << (i ? ", " : "") << res[i] << "^2: " << 100 * e[i] << " %";
        INFO("wrong fraction by resolution: " << table.str());
        CHECK(e[0] > 0.0);         // a coarse map IS wrong somewhere
        CHECK(e[0] < 0.01);        // … but only near shadow edges (< 1 % of the pixels)
        for (std::size_t i = 1; i < e.size(); ++i) {
            INFO(res[i] << "^2 against " << res[i - 1] << "^2");
            CHECK(e[i] <= e[i - 1]);
        }
        CHECK(e.back() <= e.front() / 3.0);
    }
}

TEST_CASE("lab8.study.pcf_rmse_bounds", "[lab08][task:T9][points:2]") {
    // With d = v − v_ref ∈ [−1, 1] per shaded pixel (N of them):
    //   0.25·#{|d| ≥ ½} / N ≤ RMSE² ≤ #{d ≠ 0} / N,
    // and for PCF 1 (v ∈ {0, 1}) RMSE² is exactly the wrong fraction.
    const st::StudyScene s = st::square_scene(160, 120);
    const Bvh bvh(st::world_triangles(s));
    const st::EyePoints e = st::eye_points(s, bvh);
    const std::vector<float> ref = st::reference_visibility(s, bvh, e);
    REQUIRE(e.shaded_count > 10000);
    st::Lab8ShadowMaps m(1);
    std::vector<double> rmse512, rmse2048;
    std::vector<long long> fractional512;
    for (int res : {512, 2048}) {
        m.build(s, res);
        for (int k : {1, 3, 5, 7}) {
            INFO(res << "^2, PCF " << k);
            const std::vector<float> v = st::method_visibility(m, e, k);
            const st::Errors err = st::compare(e, ref, v);
            long long differ = 0, half = 0, fractional = 0;
            for (std::size_t i = 0; i < v.size(); ++i) {
                INFO("pixel (" << i % e.width << ", " << i / e.width << ")");
                if (!e.shaded[i]) continue;
                REQUIRE(std::isfinite(v[i]));
                REQUIRE(v[i] >= 0.0f);
                REQUIRE(v[i] <= 1.0f);
                // PCF values are multiples of 1/k².
                REQUIRE(std::abs(v[i] * k * k - std::round(v[i] * k * k)) < 1e-4);
                const double d = std::abs(static_cast<double>(v[i]) - ref[i]);
                differ += d > 0 ? 1 : 0;
                half += d >= 0.5 ? 1 : 0;
                fractional += v[i] > 0.0f && v[i] < 1.0f ? 1 : 0;
            }
            const double N = static_cast<double>(err.shaded);
            REQUIRE(err.shaded == e.shaded_count);
            CHECK(err.rmse * err.rmse <= differ / N + 1e-12);
            CHECK(err.rmse * err.rmse >= 0.25 * half / N - 1e-12);
            CHECK(err.wrong <= half);
            if (k == 1) {
                CHECK(fractional == 0);
                CHECK(err.rmse * err.rmse == Approx(err.wrong_fraction).margin(1e-12));
                CHECK(err.false_light + err.false_shadow == err.wrong);
            }
            (res == 512 ? rmse512 : rmse2048).push_back(err.rmse);
            if (res == 512) fractional512.push_back(fractional);
        }
    }
    for (std::size_t i = 0; i < 4; ++i) {
        INFO("PCF " << (i * 2 + 1));
        CHECK(rmse2048[i] < rmse512[i]);  // a finer map helps every kernel
        CHECK(rmse2048[i] < 0.05);
    }
    // A wider kernel softens a wider band around the shadow's edge.
    CHECK(fractional512[1] > 0);
    CHECK(fractional512[2] > fractional512[1]);
    CHECK(fractional512[3] > fractional512[2]);
}

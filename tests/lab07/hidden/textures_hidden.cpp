// Lab 7 hidden tests: bilinear and the odd-size box against OpenCV, EWA
// against a brute-force Gaussian over every texel, random SAT boxes, λ on a
// plane through the renderer's glue, and every filter on extreme inputs.
#include "support/catch.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "07_textures/texture_shader.hpp"
#include "rasterlab/cv_bridge.hpp"
#include "../lab07_util.hpp"

using namespace lab7test;

namespace {
cv::Mat rgb_mat(const ImageF& t) {  // channels 0..2 of an RGBA texture as CV_32FC3, row j = our row j
    cv::Mat m;
    cv::cvtColor(rasterlab::mat_view(t), m, cv::COLOR_RGBA2RGB);  // drops alpha, keeps the order
    return m;
}
}  // namespace

TEST_CASE("lab7.hidden.bilinear_vs_opencv", "[lab07][task:T4][hidden][points:2]") {
    // cv::getRectSubPix (1×1 patch, replicated border = clamp-to-edge) is bilinear
    // with OpenCV's pixel centres at integers: our (u·W − ½, v·H − ½).
    const ImageF tex = random_texture(13, 9, 31);
    const cv::Mat m = rgb_mat(tex);
    const WrapMode clamp{Wrap::clamp_to_edge, Wrap::clamp_to_edge};
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> u(0.02, 0.98);
    double worst = 0;
    for (int k = 0; k < 300; ++k) {
        const glm::dvec2 uv(u(rng), u(rng));
        cv::Mat patch;
        cv::getRectSubPix(m, cv::Size(1, 1),
                          cv::Point2f(static_cast<float>(uv.x * 13 - 0.5), static_cast<float>(uv.y * 9 - 0.5)), patch,
                          CV_32F);
        const cv::Vec3f e = patch.at<cv::Vec3f>(0, 0);
        const Texel t = sample_bilinear(tex, uv, clamp);
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(static_cast<double>(t[c]) - e[c]));
    }
    INFO("worst |ours − OpenCV| " << worst);
    CHECK(worst < 2e-5);  // OpenCV's float position
}

TEST_CASE("lab7.hidden.halve_vs_opencv_area", "[lab07][task:T6][hidden][points:2][extreme]") {
    // cv::resize INTER_AREA to ⌊W/2⌋ is the exact area-weighted box, for odd W too.
    for (const int w : {2, 3, 5, 7, 9, 16, 31}) {
        INFO("W = " << w);
        const ImageF tex = random_texture(w, 3, static_cast<unsigned>(w));
        const ImageF ours = halve_axis(tex, 0);
        cv::Mat out;
        cv::resize(rgb_mat(tex), out, cv::Size(std::max(1, w / 2), 3), 0, 0, cv::INTER_AREA);
        REQUIRE(ours.width() == out.cols);
        double worst = 0;
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < out.cols; ++i)
                for (int c = 0; c < 3; ++c)
                    worst = std::max(worst, std::abs(static_cast<double>(ours.at(i, j, c)) - out.at<cv::Vec3f>(j, i)[c]));
        INFO("W = " << w << ": worst " << worst);
        CHECK(worst < 1e-5);
    }
}

TEST_CASE("lab7.hidden.trilinear_continuity", "[lab07][task:T9][hidden][points:1]") {
    // Trilinear is continuous in λ across level boundaries; the nearest level jumps.
    const MipChain chain = build_mipmap(random_texture(64, 64, 7));
    const glm::dvec2 uv(0.3141, 0.2718);
    double worst_tri = 0, worst_near = 0;
    for (double l = 0.0; l < 5.0; l += 0.001) {
        worst_tri = std::max(worst_tri, diff(sample_trilinear(chain, uv, l + 0.001), sample_trilinear(chain, uv, l)));
        worst_near = std::max(worst_near, diff(sample_mip_nearest(chain, uv, l + 0.001), sample_mip_nearest(chain, uv, l)));
    }
    INFO("largest step per 0.001 of λ: trilinear " << worst_tri << ", mip-nearest " << worst_near);
    CHECK(worst_tri < 2e-3);
    CHECK(worst_near > 10 * worst_tri);
}

TEST_CASE("lab7.hidden.sat_random_boxes", "[lab07][task:T13][hidden][points:2]") {
    const ImageF tex = random_texture(7, 4, 77);
    const SummedAreaTable sat = build_sat(tex);
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> pos(-20, 20), len(0.01, 15);
    auto wrap_ref = [](long long i, int n, Wrap m) {
        if (m == Wrap::clamp_to_edge) return static_cast<int>(std::min<long long>(std::max<long long>(i, 0), n - 1));
        if (m == Wrap::repeat) return static_cast<int>(((i % n) + n) % n);
        const long long p = 2LL * n, r = ((i % p) + p) % p;
        return static_cast<int>(r < n ? r : p - 1 - r);
    };
    for (int k = 0; k < 300; ++k) {
        INFO("box " << k << ", wrap " << wrap_name(static_cast<Wrap>(k % 3)));
        const Wrap m = static_cast<Wrap>(k % 3);
        const double s0 = pos(rng), s1 = s0 + len(rng), t0 = pos(rng), t1 = t0 + len(rng);
        double sum = 0;
        for (long long j = static_cast<long long>(std::floor(t0)); j < std::ceil(t1); ++j)
            for (long long i = static_cast<long long>(std::floor(s0)); i < std::ceil(s1); ++i) {
                const double ox = std::min<double>(s1, i + 1) - std::max<double>(s0, i);
                const double oy = std::min<double>(t1, j + 1) - std::max<double>(t0, j);
                sum += ox * oy * tex.at(wrap_ref(i, 7, m), wrap_ref(j, 4, m), 2);
            }
        CHECK(sat_box_average(sat, s0, s1, t0, t1, {m, m})[2] == Approx(sum / ((s1 - s0) * (t1 - t0))).margin(1e-9));
    }
}

TEST_CASE("lab7.hidden.lod_on_a_plane", "[lab07][task:T7][hidden][points:1]") {
    // A fronto-parallel square at view depth w: uv changes by 1/(f·k) per pixel
    // ∝ w, so λ grows by exactly 1 each time the distance doubles.
    auto lambda_at = [](double w) {
        const double f = 100.0, k = 2.0;  // focal length (px), square side (world units)
        lab3::TriangleVertices t;
        const glm::dvec2 c(50, 50);
        const double half = f * (k / 2) / w;  // half side on screen
        t.v[0] = {c.x - half, c.y - half, 0, 1 / w};
        t.v[1] = {c.x + half, c.y - half, 0, 1 / w};
        t.v[2] = {c.x - half, c.y + half, 0, 1 / w};
        const UvSample s = uv_at(t, {glm::dvec2(0, 0), glm::dvec2(1, 0), glm::dvec2(0, 1)}, c - glm::dvec2(half / 2));
        return mip_level(s.d, 256, 256);
    };
    CHECK(lambda_at(2.0) - lambda_at(1.0) == Approx(1.0).margin(1e-9));
    CHECK(lambda_at(16.0) - lambda_at(1.0) == Approx(4.0).margin(1e-9));
    // At w = 1: the square is 200 px for 256 texels: λ = log2(256/200).
    CHECK(lambda_at(1.0) == Approx(std::log2(256.0 / 200.0)).margin(1e-9));
}

TEST_CASE("lab7.hidden.ewa_vs_bruteforce", "[lab07][task:T14][hidden][points:1]") {
    // Footprints with minor semi-axis < 1 texel and anisotropy ≤ 8 stay on level 0
    // unclamped: EWA must equal Σ exp(−2Q)·T / Σ exp(−2Q) over all texels with
    // Q = xᵀ(JJᵀ + I)⁻¹x ≤ 1, computed here over the whole (repeated) texture.
    // Tolerance (T14): 1e-5 — these ellipses hold at most ~45 texels (21 seen),
    // and float sums of them err by under 2·45·2⁻²⁴ ≈ 5.4e-6. A texel with |Q − 1| ≤ 1e-9
    // is on the edge up to rounding: either answer counts, so every subset of
    // those (rarely more than one) is tried.
    const ImageF tex = random_texture(24, 24, 55);
    const MipChain chain = build_mipmap(tex);
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> ang(0, 6.283185307179586), major(0.5, 5.0), pos(0, 1);
    for (int k = 0; k < 100; ++k) {
        const double a = ang(rng), s1 = major(rng), s2 = std::max(s1 / 8, 0.05) + (0.95 - std::max(s1 / 8, 0.05)) * pos(rng) * 0.5;
        const glm::dvec2 ea(std::cos(a), std::sin(a)), eb(-ea.y, ea.x);
        const glm::dvec2 A = s1 * ea, B = s2 * eb;  // texels per pixel
        const UvDerivatives d{A / 24.0, B / 24.0};
        const glm::dvec2 uv(pos(rng), pos(rng));
        const double S00 = A.x * A.x + B.x * B.x + 1, S01 = A.x * A.y + B.x * B.y, S11 = A.y * A.y + B.y * B.y + 1;
        const double det = S00 * S11 - S01 * S01;
        glm::dvec4 sum(0.0);
        double ws = 0;
        std::vector<std::pair<double, glm::dvec4>> edge;  // (weight, texel) of the texels on the edge
        const glm::dvec2 c = uv * 24.0;
        for (int j = -30; j < 54; ++j)
            for (int i = -30; i < 54; ++i) {
                const double x = i + 0.5 - c.x, y = j + 0.5 - c.y;
                const double Q = (S11 * x * x - 2 * S01 * x * y + S00 * y * y) / det;
                if (Q > 1 + 1e-9) continue;
                const double w = std::exp(-2.0 * std::min(Q, 1.0));
                const glm::dvec4 t(fetch(tex, ((i % 24) + 24) % 24, ((j % 24) + 24) % 24));
                if (Q >= 1 - 1e-9) {
                    edge.emplace_back(w, t);
                    continue;
                }
                sum += w * t;
                ws += w;
            }
        INFO("k " << k << " major " << s1 << " minor " << s2 << ", texels on the edge " << edge.size());
        REQUIRE(edge.size() <= 8);
        const Texel got = sample_ewa(chain, uv, d);
        double best = 1e9;
        for (unsigned subset = 0; subset < (1u << edge.size()); ++subset) {
            glm::dvec4 s = sum;
            double w = ws;
            for (std::size_t e = 0; e < edge.size(); ++e)
                if (subset >> e & 1u) {
                    s += edge[e].first * edge[e].second;
                    w += edge[e].first;
                }
            best = std::min(best, diff(got, s / w));
        }
        CHECK(best < 1e-5);
    }
}

namespace {
// Every filter of the table with anisotropic(f) == aniso, every wrap mode, on
// 1×1, 1×9 and 9×1 textures and a normal one, with NaN / inf / 1e6 uv and
// zero / huge / NaN / grazing derivatives: finite, and within the texels'
// range (bicubic: ± its worst-case ringing, 0.28125 of the range, textures.hpp T5b).
void check_extreme_filters(bool aniso) {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const glm::dvec2 uvs[] = {{0.5, 0.5}, {nan, 0.2}, {inf, -inf}, {1e6 + 0.3, -1e6}, {-0.0, 1.0}};
    const UvDerivatives ds[] = {{}, {{1e9, 0}, {0, 1e9}}, {{nan, 0}, {0, 0}}, {{1e-3, 0}, {0, 10.0}}, {{inf, inf}, {0, 0}},
                                {{1e-12, 1e-12}, {-1e-12, 1e-12}}};
    for (const auto& size : {std::pair{1, 1}, std::pair{1, 9}, std::pair{9, 1}, std::pair{16, 12}}) {
        const ImageF tex = random_texture(size.first, size.second, 99);
        for (const FilterMethod& f : filters()) {
            if (anisotropic(f) != aniso) continue;
            for (Wrap m : {Wrap::repeat, Wrap::mirrored_repeat, Wrap::clamp_to_edge}) {
                const FilteredTexture t(tex, f, {m, m});
                for (const glm::dvec2& uv : uvs)
                    for (const UvDerivatives& d : ds) {
                        const Texel v = t.sample(uv, d);
                        INFO(f.name << " " << size.first << "x" << size.second << " wrap " << wrap_name(m) << " uv "
                                     << uv.x << "," << uv.y << " derivatives ds[" << (&d - ds) << "]");
                        REQUIRE(finite(v));
                        const float slack = f.kind == FilterKind::bicubic ? 0.28126f : 1e-5f;
                        for (int c = 0; c < 4; ++c) {
                            INFO("channel " << c);
                            CHECK(v[c] >= -slack);
                            CHECK(v[c] <= 1.0f + slack);
                        }
                    }
            }
        }
    }
}
}  // namespace

TEST_CASE("lab7.hidden.extreme_all_filters", "[lab07][task:T9][hidden][points:2][extreme]") {
    // The filters of T3–T9 on extreme inputs (check_extreme_filters); the
    // anisotropic ones: lab7.hidden.extreme_anisotropic_filters.
    check_extreme_filters(false);
}

TEST_CASE("lab7.hidden.extreme_anisotropic_filters", "[lab07][task:T14][hidden][points:1][extreme]") {
    // The same for the anisotropic filters (ripmap, sat, ewa: T10–T14).
    check_extreme_filters(true);
}

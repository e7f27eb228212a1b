// Lab 8 study, hidden: the [extreme] cases of the reference and the
// comparison — grazing light (no acne in the reference), a light inside the
// view frustum, a 1×1 shadow map — and the BVH against brute force on the
// benchmark scene's own rays.
#include "support/catch.hpp"

#include <cmath>
#include <random>
#include <vector>

#include "../study_util.hpp"

using namespace lab8study;

TEST_CASE("lab8.study.hidden.grazing_reference_no_acne", "[lab08][task:T9][points:1][hidden][extreme]") {
    // Nothing occludes a lone plane or a lone convex sphere: every shaded pixel
    // must be visible in the reference, however grazing the light (89.5° from
    // the plane's normal; the sphere's terminator is grazing by construction).
    st::StudyScene plane;
    plane.name = "plane";
    plane.width = 96;
    plane.height = 72;
    plane.meshes.push_back(st::mesh_of(make_plane(4.0f, 16)));  // 512 coplanar triangles
    plane.camera = {{0.0, 4.0, 4.0}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 50.0, 0.1, 100.0};
    plane.light.type = Light::Type::directional;
    const double a = glm::radians(89.5);
    plane.light.direction = glm::vec3(glm::dvec3(-std::sin(a), -std::cos(a), 0.0));
    st::StudyScene sphere = plane;
    sphere.name = "sphere";
    sphere.width = 160;
    sphere.height = 120;
    sphere.meshes = {st::mesh_of(make_uv_sphere(64, 32, 1.0f))};
    sphere.camera = {{0.0, 1.0, 4.0}, {0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, 45.0, 0.1, 100.0};
    sphere.light.type = Light::Type::point;
    sphere.light.position = {3.0f, 2.0f, 1.0f};
    for (const st::StudyScene* s : {&plane, &sphere}) {
        INFO(s->name);
        const Bvh bvh(st::world_triangles(*s));
        const st::EyePoints e = st::eye_points(*s, bvh);
        REQUIRE(e.shaded_count > 1000);
        const std::vector<float> ref = st::reference_visibility(*s, bvh, e);
        long long dark = 0;
        for (std::size_t i = 0; i < ref.size(); ++i)
            if (e.shaded[i] && ref[i] != 1.0f) ++dark;
        CHECK(dark == 0);
    }
}

TEST_CASE("lab8.study.hidden.light_inside_view", "[lab08][task:T9][points:1][hidden][extreme]") {
    // A point light above the square, inside the camera's view: the reference
    // agrees with the analytic shadow of a point light, and the cube shadow map
    // (six faces, the light seen by the eye) is wrong on under 1 % of the pixels.
    st::StudyScene s = st::square_scene(160, 120);
    s.light.type = Light::Type::point;
    s.light.position = {0.3f, 2.5f, 0.2f};
    const glm::dvec3 Lp(s.light.position);
    {
        // The light projects inside the image.
        const glm::dvec4 c = st::camera_view_proj(s) * glm::dvec4(Lp, 1.0);
        REQUIRE(c.w > 0);
        REQUIRE(std::abs(c.x / c.w) < 1.0);
        REQUIRE(std::abs(c.y / c.w) < 1.0);
    }
    const Bvh bvh(st::world_triangles(s));
    const st::EyePoints e = st::eye_points(s, bvh);
    const std::vector<float> ref = st::reference_visibility(s, bvh, e);
    int ground = 0, shadowed = 0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
        INFO("pixel (" << i % e.width << ", " << i / e.width << ")");
        if (!e.shaded[i] || std::abs(e.p[i].y) > 1e-9) continue;
        const double m = point_margin(e.p[i], Lp, 1.0);
        if (std::abs(m) < 1e-6) continue;
        REQUIRE(ref[i] == (m < 0 ? 1.0f : 0.0f));
        ++ground;
        shadowed += m > 0 ? 1 : 0;
    }
    CHECK(ground > 10000);
    CHECK(shadowed > 500);
    st::Lab8ShadowMaps m(1);
    const std::vector<st::StudyRow> rows = st::run_study(s, m, {1024}, {1, 5}, 0);
    for (const st::StudyRow& r : rows) {
        INFO("PCF " << r.pcf << ": " << 100 * r.err.wrong_fraction << " %, RMSE " << r.err.rmse);
        CHECK(r.err.finite);
        CHECK(r.err.wrong_fraction < 0.01);
        CHECK(r.err.rmse < 0.1);
    }
}

TEST_CASE("lab8.study.hidden.one_texel_map", "[lab08][task:T9][points:1][hidden][extreme]") {
    // A 1×1 map of the square scene with no bias. Its one texel centre looks
    // along the light through the centre of the scene's box c = (0, ½, 0) (the
    // box is symmetric about c, so is its fitted window) and meets the square at
    // X = c + (½ / l.y)·l, inside the square: the texel holds the square's depth.
    // For an orthographic light depth is linear in ζ(P) = P·d (d the way the
    // light travels), so a shaded point is dark iff ζ(P) > ζ(X): on the
    // ground AND on the square itself (half the square shadows itself: acne of
    // one huge texel). The comparison must report exactly that.
    const st::StudyScene s = st::square_scene(160, 120);
    const glm::dvec3 d = glm::normalize(glm::dvec3(s.light.direction)), l = -d;
    const glm::dvec3 X = glm::dvec3(0.0, 0.5, 0.0) + (0.5 / l.y) * l;
    REQUIRE(std::max(std::abs(X.x), std::abs(X.z)) < 0.45);
    const double zx = glm::dot(X, d);
    const Bvh bvh(st::world_triangles(s));
    const st::EyePoints e = st::eye_points(s, bvh);
    const std::vector<float> ref = st::reference_visibility(s, bvh, e);
    st::Lab8ShadowMaps m(1, st::StudyBias{0.0f, 0.0f, 0.0f});
    m.build(s, 1);
    REQUIRE(m.shadow().maps.size() == 1);
    REQUIRE(m.shadow().maps[0].width == 1);
    const std::vector<float> v = st::method_visibility(m, e, 1);
    long long predicted_wrong = 0, checked = 0, dark = 0, lit = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        INFO("pixel (" << i % e.width << ", " << i / e.width << ")");
        if (!e.shaded[i]) continue;
        const double dz = glm::dot(e.p[i], d) - zx;
        // Near the dividing line: the front end snaps vertices to 1/256 of a texel,
        // and a 1×1 map's texel is the whole ~11-unit window: the stored plane may
        // sit ~0.04 units off sideways, ~0.02 along the light (tan θ ≈ 0.5).
        if (std::abs(dz) < 0.03) continue;
        const float expect = dz > 0 ? 0.0f : 1.0f;
        REQUIRE(v[i] == expect);
        ++checked;
        ++(expect == 0.0f ? dark : lit);
        predicted_wrong += expect != ref[i] ? 1 : 0;
    }
    CHECK(dark > 1000);
    CHECK(lit > 1000);
    const st::Errors err = st::compare(e, ref, v);
    CHECK(err.finite);
    CHECK(err.wrong >= predicted_wrong);
    CHECK(err.wrong <= predicted_wrong + (err.shaded - checked));
    CHECK(err.false_light + err.false_shadow == err.wrong);
}

TEST_CASE("lab8.study.hidden.bvh_bench_scene_matches_brute", "[lab08][task:T9][points:1][hidden]") {
    // The benchmark scene (73,728 triangles, 512 of zero area): primary and
    // shadow rays of random pixels give the same answers with the BVH and by
    // brute force.
    const st::StudyScene s = st::bench_scene(192, 108);
    const std::vector<Triangle> tris = st::world_triangles(s);
    REQUIRE(tris.size() == 73728);
    const Bvh bvh(tris);
    CHECK(bvh.triangles() == tris.size());
    const glm::dmat4 inv = glm::inverse(st::camera_view_proj(s));
    std::mt19937 rng(88);
    std::uniform_int_distribution<int> X(0, s.width - 1), Y(0, s.height - 1);
    int hits = 0, dark = 0;
    for (int k = 0; k < 150; ++k) {
        const int x = X(rng), y = Y(rng);
        INFO("random pixel " << k << ": (" << x << ", " << y << ")");
        const glm::dvec4 f = inv * glm::dvec4(2.0 * (x + 0.5) / s.width - 1.0, 2.0 * (y + 0.5) / s.height - 1.0, 1.0, 1.0);
        const Ray r{s.camera.eye, glm::dvec3(f) / f.w - s.camera.eye};
        const RayHit hb = closest_hit_brute(tris, r, 0.0, 1.0);
        const RayHit hv = bvh.closest(r, 0.0, 1.0);
        REQUIRE(hv.hit == hb.hit);
        if (!hb.hit) continue;
        REQUIRE(hv.t == hb.t);
        ++hits;
        const glm::dvec3 P = r.origin + hb.t * r.dir;
        const Ray sr{P + glm::dvec3(0, 1e-6, 0), glm::dvec3(s.light.position) - P};
        const bool ob = occluded_brute(tris, sr, 0.0, 1.0);
        REQUIRE(bvh.occluded(sr, 0.0, 1.0) == ob);
        dark += ob ? 1 : 0;
    }
    CHECK(hits > 100);
    CHECK(dark > 0);
}

TEST_CASE("lab8.study.hidden.outside_the_map_is_lit", "[lab08][task:T9][points:1][hidden][extreme]") {
    // A narrow spot light (outer cone 12°) straight down from (0, 3, 0) over the
    // square: its map's square frustum reaches |x|, |z| ≤ 3·tan 12° ≈ 0.64 on the
    // ground, but the square's shadow reaches 0.75. The stated rule: a point
    // outside the light's frustum is lit (v = 1), so the ring of true shadow
    // outside the frustum is counted as false light; inside, the map is right.
    // The frustum test here is the geometry's (up = +z for a vertical light:
    // the view's axes are world x and z), not the code's.
    st::StudyScene s = st::square_scene(320, 240);
    s.light.type = Light::Type::spot;
    s.light.position = {0.0f, 3.0f, 0.0f};
    s.light.direction = {0.0f, -1.0f, 0.0f};
    s.light.outer_cone = static_cast<float>(glm::radians(12.0));
    const double tan_c = std::tan(static_cast<double>(s.light.outer_cone));
    const Bvh bvh(st::world_triangles(s));
    const st::EyePoints e = st::eye_points(s, bvh);
    const std::vector<float> ref = st::reference_visibility(s, bvh, e);
    st::Lab8ShadowMaps m(1);
    m.build(s, 1024);
    const std::vector<float> v = st::method_visibility(m, e, 1);
    long long outside = 0, outside_dark = 0, inside = 0, inside_wrong = 0;
    for (std::size_t i = 0; i < v.size(); ++i) {
        INFO("pixel (" << i % e.width << ", " << i / e.width << ")");
        if (!e.shaded[i]) continue;
        const glm::dvec3& P = e.p[i];
        const double a = std::max(std::abs(P.x), std::abs(P.z)) / (3.0 - P.y);
        if (std::abs(a - tan_c) < 1e-3) continue;  // on the frustum's side (within the map's padding)
        if (a > tan_c) {
            ++outside;
            REQUIRE(v[i] == 1.0f);
            outside_dark += ref[i] == 0.0f ? 1 : 0;
        } else {
            ++inside;
            inside_wrong += v[i] != ref[i] ? 1 : 0;
        }
    }
    REQUIRE(outside > 1000);
    REQUIRE(inside > 1000);
    CHECK(outside_dark > 20);  // the ring of shadow the map cannot see
    CHECK(inside_wrong < inside / 100);
    const st::Errors err = st::compare(e, ref, v);
    CHECK(err.false_light >= outside_dark);
}

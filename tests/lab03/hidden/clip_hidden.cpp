// Hidden Lab 3 tests: clipping in a real projection, end to end.
#include "support/catch.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include "../lab03_util.hpp"

using namespace lab3test;

namespace {
// Clips, projects, snaps and fans a world-space mesh the way draw.hpp does.
std::vector<Tri> project(const std::vector<glm::dvec3>& pts, const std::vector<std::array<int, 3>>& tris,
                         const glm::dmat4& mvp, int w, int h, int* clipped) {
    std::vector<Tri> out;
    const double g = guard_band(w, h);
    for (const auto& t : tris) {
        INFO("triangle (" << t[0] << ", " << t[1] << ", " << t[2] << ")");
        const Vec4 a = mvp * glm::dvec4(pts[static_cast<std::size_t>(t[0])], 1.0);
        const Vec4 b = mvp * glm::dvec4(pts[static_cast<std::size_t>(t[1])], 1.0);
        const Vec4 c = mvp * glm::dvec4(pts[static_cast<std::size_t>(t[2])], 1.0);
        const ClipPolygon p = clip_triangle(a, b, c, g);
        if (p.count != 3 || p.v[0].clip != a) ++*clipped;
        std::array<FixedVec2, kMaxClipVertices> s{};
        for (int k = 0; k < p.count; ++k) {
            INFO("clipped vertex " << k << " of " << p.count);
            const Vec4& v = p.v[static_cast<std::size_t>(k)].clip;
            REQUIRE(v.w > 0);
            const ScreenVertex sv = to_screen(v, w, h);
            s[static_cast<std::size_t>(k)] = snap(Vec2(sv.x, sv.y));
        }
        for (int k = 1; k + 1 < p.count; ++k) out.push_back({s[0], s[static_cast<std::size_t>(k)], s[static_cast<std::size_t>(k + 1)]});
    }
    return out;
}
}  // namespace

TEST_CASE("lab3.clip.watertight_through_near_plane", "[lab03][task:T1][points:3][hidden][extreme]") {
    // A floor grid that extends behind the camera, seen from just above it: many
    // triangles cross the near plane (and w = 0). The clipped mesh must not
    // overlap itself anywhere, and must cover the whole lower part of the image.
    const int w = 160, h = 120, n = 20;
    std::vector<glm::dvec3> pts;
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) pts.emplace_back(-50.0 + 100.0 * i / n, 0.0, -50.0 + 100.0 * j / n);
    std::vector<std::array<int, 3>> tris;
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
            tris.push_back({a, c, d});  // counter-clockwise seen from above (+y)
            tris.push_back({a, d, b});
        }
    const glm::dmat4 view = glm::lookAt(glm::dvec3(0.3, 0.5, 0.2), glm::dvec3(0.3, 0.2, -3.0), glm::dvec3(0, 1, 0));
    const glm::dmat4 proj = glm::perspective(glm::radians(60.0), double(w) / h, 0.1, 30.0);
    int clipped = 0;
    const std::vector<Tri> screen = project(pts, tris, proj * view, w, h, &clipped);
    CHECK(clipped > 0);
    const std::vector<int> c = coverage_counts(screen, w, h, CullMode::back);
    REQUIRE(!c.empty());
    int over = 0;
    std::ostringstream first_over, first_hole;
    for (std::size_t k = 0; k < c.size(); ++k)
        if (c[k] > 1 && ++over <= 3) first_over << "pixel (" << k % w << ", " << k / w << ") covered " << c[k] << " times; ";
    INFO("the floor through the near plane: " << first_over.str());
    CHECK(over == 0);
    // The bottom rows see only floor (the floor reaches past the view on every side).
    int holes = 0;
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < w; ++x)
            if (c[static_cast<std::size_t>(y) * w + x] != 1 && ++holes <= 3)
                first_hole << "pixel (" << x << ", " << y << ") covered " << c[static_cast<std::size_t>(y) * w + x]
                           << " times; ";
    INFO("the bottom 20 rows: " << first_hole.str());
    CHECK(holes == 0);
}

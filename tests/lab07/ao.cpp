// Lab7.T30–T33 — ambient occlusion. Expected values: hand-placed rays, and the
// cosine-weighted visibility of half-spaces: 1 for an open plane, 0 under an
// infinite roof, ½ at the foot of an infinite wall (the wall hides exactly the
// half of the hemisphere facing it, and the cosine weight is symmetric).
#include "support/catch.hpp"

#include <cmath>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "07_textures/ao.hpp"
#include "07_textures/bump.hpp"
#include "rasterlab/procedural.hpp"

using namespace rasterlab;
using namespace rasterlab::lab7;

namespace {

const double inf = std::numeric_limits<double>::infinity();

// A big quad (two triangles) through c spanned by ±a, ±b.
void quad(Occluders& o, glm::dvec3 c, glm::dvec3 a, glm::dvec3 b) {
    const glm::dvec3 p[4] = {c - a - b, c + a - b, c + a + b, c - a + b};
    for (int k : {0, 1, 2, 0, 2, 3}) o.p.push_back(p[k]);
}

}  // namespace

TEST_CASE("lab7.ao.hemisphere_and_rays", "[lab07][task:T30][points:0.5]") {
    // cosine_hemisphere (T30); ray_triangle (T31) is lab7.ao.ray_triangle.
    double mean_cos = 0;
    const int m = 64;
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < m; ++i) {
            INFO("cosine_hemisphere((" << i << " + 0.5) / " << m << ", (" << j << " + 0.5) / " << m << ")");
            const glm::dvec3 w = cosine_hemisphere((i + 0.5) / m, (j + 0.5) / m);
            CHECK(glm::length(w) == Approx(1.0).epsilon(1e-12));
            CHECK(w.z >= 0.0);
            mean_cos += w.z;
        }
    CHECK(mean_cos / (m * m) == Approx(2.0 / 3.0).margin(1e-3));  // E[cos θ] under pdf cos θ/π
}

TEST_CASE("lab7.ao.ray_triangle", "[lab07][task:T31][points:0.5]") {
    const glm::dvec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    CHECK(ray_triangle({0.25, 0.25, 2}, {0, 0, -1}, a, b, c) == Approx(2.0));
    CHECK(ray_triangle({0.25, 0.25, -2}, {0, 0, 1}, a, b, c) == Approx(2.0));  // back side counts
    CHECK(ray_triangle({0.6, 0.6, 2}, {0, 0, -1}, a, b, c) < 0);              // outside the hypotenuse
    CHECK(ray_triangle({-0.1, 0.5, 2}, {0, 0, -1}, a, b, c) < 0);
    CHECK(ray_triangle({0.5, -0.1, 2}, {0, 0, -1}, a, b, c) < 0);
    CHECK(ray_triangle({0.25, 0.25, 2}, {0, 0, 1}, a, b, c) < 0);   // behind the origin
    CHECK(ray_triangle({0.25, 0.25, 2}, {1, 0, 0}, a, b, c) < 0);   // parallel
}

TEST_CASE("lab7.ao.analytic", "[lab07][task:T32][points:2]") {
    const glm::dvec3 p(0, 0, 0), n(0, 1, 0);
    const double R = 1e6;
    Occluders none;
    CHECK(ambient_occlusion(p, n, none, 16, inf) == 1.0);
    Occluders roof;
    quad(roof, {0, 1, 0}, {R, 0, 0}, {0, 0, R});
    CHECK(ambient_occlusion(p, n, roof, 16, inf) == Approx(0.0).margin(1e-3));
    CHECK(ambient_occlusion(p, n, roof, 16, 0.5) == 1.0);  // the roof is beyond max_distance
    Occluders wall;
    quad(wall, {0.3, 0, 0}, {0, R, 0}, {0, 0, R});
    // ½ exactly in the limit; strata-centre sampling: error ≤ 1/m per axis. Bound 2/m.
    const int m = 32;
    CHECK(ambient_occlusion(p, n, wall, m, inf) == Approx(0.5).margin(2.0 / m));
    CHECK(ambient_occlusion(p, n, none, 0, inf) == 1.0);
}

TEST_CASE("lab7.ao.bake", "[lab07][task:T33][points:1]") {
    Mesh plane = make_plane(1.0f, 2, 0.5f);
    Primitive& pr = plane.primitives[0];
    for (glm::vec2& uv : pr.uvs) uv += glm::vec2(0.5f);  // uv = (x, z)/2 + ½ ∈ [0, 1]²
    Occluders none;
    const ImageF open = bake_ao(pr.positions, pr.normals, pr.uvs, pr.indices, none, 8, 8, 4, inf);
    for (float v : open.storage()) {
        INFO("texel (" << (&v - open.storage().data()) / open.channels() % open.width() << ", "
                       << (&v - open.storage().data()) / open.channels() / open.width() << "), channel "
                       << (&v - open.storage().data()) % open.channels());
        CHECK(v == 1.0f);
    }
    // A box standing on the plane: each texel holds ambient_occlusion at its centre's point.
    Occluders box;
    const Mesh cube = make_cube(0.5f);
    add_occluders(box, cube.primitives[0].positions, cube.primitives[0].indices,
                  glm::translate(glm::dmat4(1.0), glm::dvec3(0.0, 0.25, 0.0)));
    const int W = 8, m = 6;
    const ImageF ao = bake_ao(pr.positions, pr.normals, pr.uvs, pr.indices, box, W, W, m, 1.0);
    for (int j = 0; j < W; ++j)
        for (int i = 0; i < W; ++i) {
            const glm::dvec3 q(2.0 * (i + 0.5) / W - 1.0, 0.0, 2.0 * (j + 0.5) / W - 1.0);
            INFO("texel " << i << "," << j);
            CHECK(ao.pixel(i, j)[0] == Approx(ambient_occlusion(q, {0, 1, 0}, box, m, 1.0)).margin(1e-6));
        }
    CHECK(ao.pixel(3, 3)[0] < 0.5f);  // under the box (its bottom face is the roof)
    CHECK(ao.pixel(0, 0)[0] > ao.pixel(2, 3)[0]);  // the corner is more open than next to the box
}

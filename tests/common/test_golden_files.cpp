// Independent checks of the committed golden images (tests/golden/). A golden
// file is made by the reference solution; these tests give a reason to trust it
// that does not come from the code under test.
#include "support/catch.hpp"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "rasterlab/color.hpp"
#include "rasterlab/image_io.hpp"
#include "support/golden.hpp"

using namespace rasterlab;

namespace {
// Which colour class a pixel of the golden image belongs to: the nearest of the
// given sRGB codes (they are far apart, so this is unambiguous).
int nearest_class(const Image8& img, int x, int y, const std::vector<glm::ivec3>& codes) {
    int best = -1, best_d = 1 << 30;
    for (std::size_t k = 0; k < codes.size(); ++k) {
        int d = 0;
        for (int c = 0; c < 3; ++c) d += std::abs(img.at(x, y, c) - codes[k][c]);
        if (d < best_d) best_d = d, best = static_cast<int>(k);
    }
    return best;
}

glm::ivec3 srgb_code(glm::vec3 linear) {
    return {linear_to_srgb8(linear.r), linear_to_srgb8(linear.g), linear_to_srgb8(linear.b)};
}
}  // namespace

// The benchmark scene (shared/bench/llvmpipe/README.md), flat colour per mesh,
// sphere drawn before ground, no depth test: a pixel shows the ground if its
// centre's view ray hits the 20x20 ground square, else the sphere if the ray hits
// the unit sphere at (0,1,0), else the clear colour. This ray cast uses the
// README's camera and the analytic shapes, not the labs. It disagrees with the
// tessellated, snapped render only for centres within a few hundredths of a
// pixel of a silhouette (the 256x128 sphere's chords sag by ~0.006 px here).
TEST_CASE("common.golden.lab03_benchmark_flat_matches_ray_casting", "[common][golden]") {
    const Image8 img = read_image8(test::golden_path("lab03/benchmark_flat_480x270.png"));
    const int w = img.width(), h = img.height();
    REQUIRE(w == 480);
    REQUIRE(h == 270);
    const std::vector<glm::ivec3> codes = {srgb_code({0.2f, 0.3f, 0.4f}), srgb_code({0.9f, 0.45f, 0.1f}),
                                           srgb_code({0.25f, 0.55f, 0.25f})};
    enum { background = 0, sphere = 1, ground = 2 };

    const glm::dvec3 eye(0, 1.5, 4), centre(0, 0.5, 0), up(0, 1, 0);
    const glm::dmat4 view = glm::lookAt(eye, centre, up);
    const glm::dmat3 cam_to_world = glm::transpose(glm::dmat3(view));
    const double tan_half = std::tan(glm::radians(45.0) / 2.0), aspect = 1920.0 / 1080.0;

    long long mismatches = 0, counts[3] = {0, 0, 0};
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const double nx = 2.0 * (x + 0.5) / w - 1.0, ny = 2.0 * (y + 0.5) / h - 1.0;
            const glm::dvec3 dir = glm::normalize(cam_to_world * glm::dvec3(nx * tan_half * aspect, ny * tan_half, -1));
            int expect = background;
            // Sphere |eye + t·dir − c| = 1, t > 0.
            const glm::dvec3 oc = eye - glm::dvec3(0, 1, 0);
            const double b = glm::dot(oc, dir), disc = b * b - (glm::dot(oc, oc) - 1.0);
            if (disc >= 0 && -b - std::sqrt(disc) > 0) expect = sphere;
            // Ground y = 0 within |x|, |z| <= 10 (drawn last, so it wins).
            if (dir.y < 0) {
                const glm::dvec3 p = eye + (-eye.y / dir.y) * dir;
                if (std::abs(p.x) <= 10 && std::abs(p.z) <= 10) expect = ground;
            }
            const int got = nearest_class(img, x, y, codes);
            ++counts[got];
            if (got != expect) ++mismatches;
        }
    INFO("background " << counts[0] << ", sphere " << counts[1] << ", ground " << counts[2]
                       << " pixels; mismatches " << mismatches);
    // All three classes are present in plausible amounts, and at most a handful
    // of silhouette pixels disagree with the analytic shapes.
    CHECK(counts[sphere] > 5000);
    CHECK(counts[ground] > 50000);
    CHECK(counts[background] > 20000);
    CHECK(mismatches <= 20);
}

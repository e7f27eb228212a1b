// Lab5.T4: the painter's algorithm (画家算法) and where it fails. The
// reference visibility is the per-pixel nearest surface (lab05_util.hpp).
#include "support/catch.hpp"

#include <algorithm>
#include <numeric>

#include "lab05_util.hpp"

using namespace lab5test;

namespace {
std::vector<std::array<double, 3>> depths_of(const std::vector<STri>& tris) {
    std::vector<std::array<double, 3>> d;
    for (const STri& t : tris) d.push_back({(1 - t.p[0].z) / 2, (1 - t.p[1].z) / 2, (1 - t.p[2].z) / 2});
    return d;
}
}  // namespace

TEST_CASE("lab5.painter.order_far_to_near", "[lab05][task:T4][points:4]") {
    const std::vector<std::array<double, 3>> d{
        {0.5, 0.5, 0.5}, {0.9, 0.8, 0.7}, {0.1, 0.2, 0.3}, {0.2, 0.8, 0.5}, {0.6, 0.6, 0.3}};
    // Means: 0.5, 0.8, 0.2, 0.5, 0.5 → 1 first, then 0, 3, 4 (equal: submission order), then 2.
    CHECK(painter_order(d) == std::vector<int>{1, 0, 3, 4, 2});
    CHECK(painter_order(std::span<const std::array<double, 3>>{}).empty());
    // Separated layers: the painter is right whenever a back-to-front order exists.
    std::vector<STri> layers;
    for (int i = 0; i < 5; ++i) {
        const double z = 1 - 2 * (0.1 + 0.15 * ((i * 3) % 5));  // depths 0.1 .. 0.7, shuffled
        layers.push_back({{glm::dvec3(5 + 3 * i, 4, z), glm::dvec3(60 - 2 * i, 10 + i, z), glm::dvec3(20 + i, 45 - i, z)}});
    }
    const std::vector<int> order = painter_order(depths_of(layers));
    CHECK(differing(painter_owner(layers, order, 64, 48), reference_owner(layers, 64, 48)) == 0);
}

TEST_CASE("lab5.painter.fails_on_cyclic_overlap", "[lab05][task:T4][points:5]") {
    // Each strip is in front of the next where they cross: NO order of the
    // three is right; the z-buffer is.
    const std::vector<STri> tris = cyclic_triple();
    const std::vector<int> ref = reference_owner(tris, 96, 96);
    std::vector<int> order = painter_order(depths_of(tris));
    CHECK(differing(painter_owner(tris, order, 96, 96), ref) > 0);
    std::sort(order.begin(), order.end());
    int orders = 0;
    do {
        INFO("order " << order[0] << order[1] << order[2]);
        CHECK(differing(painter_owner(tris, order, 96, 96), ref) > 0);
        CHECK(differing(zbuffer_owner(tris, order, 96, 96), ref) == 0);
        ++orders;
    } while (std::next_permutation(order.begin(), order.end()));
    CHECK(orders == 6);
}

TEST_CASE("lab5.painter.fails_on_interpenetration", "[lab05][task:T4][points:4]") {
    const std::vector<STri> tris = interpenetrating_pair();
    const std::vector<int> ref = reference_owner(tris, 80, 60);
    const std::vector<int> order = painter_order(depths_of(tris));
    CHECK(differing(painter_owner(tris, order, 80, 60), ref) > 100);
    for (const std::vector<int>& o : {std::vector<int>{0, 1}, std::vector<int>{1, 0}}) {
        INFO("drawing order " << o[0] << ", " << o[1]);
        CHECK(differing(painter_owner(tris, o, 80, 60), ref) > 100);
        CHECK(differing(zbuffer_owner(tris, o, 80, 60), ref) == 0);
    }
}

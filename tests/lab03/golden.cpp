// Lab 3 golden image: the benchmark scene, flat colour per mesh, no depth test,
// back faces culled, 480x270. The golden file itself is checked against ray
// casting in tests/common/test_golden_files.cpp.
#include "support/catch.hpp"

#include "03_rasterization/draw.hpp"
#include "03_rasterization/scene_draws.hpp"
#include "rasterlab/procedural.hpp"
#include "support/golden.hpp"

using namespace rasterlab;

TEST_CASE("lab3.golden.benchmark_flat", "[lab03][task:T6][points:0][golden][image]") {
    const int w = 480, h = 270;
    const Scene scene = make_benchmark_scene();
    lab3::SceneView view = lab3::flatten_scene(scene, w, h);
    REQUIRE(view.draws.size() == 2);
    // The same colours as the demo and the figure: sphere orange, ground green.
    view.draws[0].color = {0.9f, 0.45f, 0.1f, 1.0f};
    view.draws[1].color = {0.25f, 0.55f, 0.25f, 1.0f};
    Framebuffer fb(w, h);
    fb.clear({0.2f, 0.3f, 0.4f, 1.0f});
    lab3::FlatRenderer renderer(1);
    RunReport report;
    renderer.render(view.draws, CullMode::back, fb, report);

    const Image8 actual = to_srgb8(fb.color());
    const Image8 golden = test::golden_image8("lab03/benchmark_flat_480x270.png", fb.color());
    REQUIRE(golden.width() == w);
    REQUIRE(golden.height() == h);
    REQUIRE(golden.channels() == actual.channels());
    // Coverage is exact integer arithmetic and the colours are constants: the
    // render must match the golden file byte for byte.
    const long long diff = test::count_different_pixels(actual, golden);
    INFO("pixels different from tests/golden/lab03/benchmark_flat_480x270.png: " << diff);
    CHECK(diff == 0);
}

// The "objects" scene is a glTF scene: written as .glb and loaded back it gives
// the same draws and the same picture, and ./lab render draws it from the file.
#include "support/catch.hpp"

#include "aa_util.hpp"
#include "rasterlab/gltf.hpp"
#include "rasterlab/metrics.hpp"
#include "support/support.hpp"

using namespace aatest;

TEST_CASE("lab4.aa.objects_scene_round_trips_through_glb", "[lab04][task:T3][points:0]") {
    const int w = 128, h = 72;
    const AaScene direct = objects_scene(w, h);
    const auto path = rasterlab::test::scratch_dir("lab04") / "objects.glb";
    write_glb(path, objects_gltf_scene(w, h));
    const Scene loaded = load_gltf(path);
    CHECK(loaded.unsupported.empty());
    AaScene from_file = from_gltf(loaded, w, h, "objects");
    from_file.background = direct.background;
    from_file.cull = direct.cull;
    REQUIRE(from_file.parts.size() == direct.parts.size());
    REQUIRE(direct.parts.size() == 11);  // 6 cube faces + 5 pyramid faces
    for (std::size_t i = 0; i < direct.parts.size(); ++i) {
        INFO("part " << i);
        CHECK(from_file.parts[i].positions == direct.parts[i].positions);
        CHECK(from_file.parts[i].indices == direct.parts[i].indices);
        CHECK(from_file.parts[i].color == direct.parts[i].color);
        for (int c = 0; c < 4; ++c)
            for (int r = 0; r < 4; ++r) {
                INFO("mvp[" << c << "][" << r << "]");
                CHECK(from_file.parts[i].mvp[c][r] == Approx(direct.parts[i].mvp[c][r]).margin(1e-6));
            }
    }
    // Through a student function (the MSAA pattern and resolve): the same picture.
    const Method m = find_method("msaa4");
    const auto d1 = direct.draws(), d2 = from_file.draws();
    const ImageF a = render_method(m, d1, w, h, direct.background, direct.cull);
    const ImageF b = render_method(m, d2, w, h, from_file.background, from_file.cull);
    CHECK(max_abs_error(a, b) < 1e-6);
    // The camera frames both solids: many pixels differ from the background.
    int covered = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) covered += a.at(x, y, 0) != direct.background.r;
    CHECK(covered > w * h / 10);
}

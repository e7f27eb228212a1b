// The shading-frequency experiment as a diagnostic (0 points): flat, Gouraud
// and Phong shading of UV spheres at five tessellations against the exact
// sphere (lab06_util.hpp: sphere_frequency_error). The handout's table and the
// figure lab06/frequency_error come from the renderer; this prints the same
// experiment without one.
#include "lab06_util.hpp"

using namespace lab6test;

TEST_CASE("lab6.frequency.error_table", "[lab06][task:T14][points:0]") {
    const int levels[5][2] = {{8, 4}, {16, 8}, {32, 16}, {64, 32}, {128, 64}};
    double err[3][5];
    for (int f = 0; f < 3; ++f)
        for (int k = 0; k < 5; ++k) {
            INFO((f == 0 ? "flat" : f == 1 ? "Gouraud" : "Phong") << " shading, " << levels[k][0] << "x" << levels[k][1]
                                                                  << " sphere");
            err[f][k] = sphere_frequency_error(ShadingFrequency(f), levels[k][0], levels[k][1], 3);
            REQUIRE(std::isfinite(err[f][k]));
        }
    for (int k = 0; k < 5; ++k)
        WARN(levels[k][0] << "x" << levels[k][1] << ": mean |error| flat " << err[0][k] << ", Gouraud " << err[1][k]
                          << ", Phong " << err[2][k]);
    // Finer geometry, smaller error, for every frequency; and "几何足够复杂的情况下，
    // 用简单的Shading方法也可以达到好的效果": the finest Gouraud sphere beats the
    // coarsest Phong one, the finest flat sphere the coarsest Gouraud one.
    for (int f = 0; f < 3; ++f) {
        INFO((f == 0 ? "flat" : f == 1 ? "Gouraud" : "Phong") << " shading: finest against coarsest sphere");
        CHECK(err[f][4] < err[f][0]);
    }
    CHECK(err[1][4] < err[2][0]);
    CHECK(err[0][4] < err[1][0]);
}

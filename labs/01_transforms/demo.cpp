// demo_lab01 [OUT_DIR]: a house under the 2D transforms of lab 1, drawn with
// YOUR functions, plus a few numbers worth seeing. Writes OUT_DIR/house_transforms.png
// (default out/demo/lab01) and prints a short summary.
#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "01_transforms/transforms.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/plot.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::lab1;

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<Vec2> house() {
    return {{0, 0},   {1, 0},     {1, 1},   {0.5, 1.5}, {0, 1},   {0, 0},
            {kNaN, 0}, {0.6, 0}, {0.6, 0.5}, {0.85, 0.5}, {0.85, 0}};
}

Series shape(const std::string& title, const Mat3& m, const std::string& options) {
    Series s;
    s.title = title;
    s.options = options;
    for (const Vec2& p : house()) {
        const Vec2 q = std::isnan(p.x) ? Vec2(kNaN) : transform_point(m, p);
        s.x.push_back(q.x);
        s.y.push_back(q.y);
    }
    return s;
}

struct Example {
    std::string name;
    Mat3 m;
};

int run(const std::filesystem::path& out) {
    std::filesystem::create_directories(out);
    const std::vector<Example> examples = {
        {"scale2d(1.5, 0.5)", scale2d(1.5, 0.5)},
        {"shear2d\\_x(0.5)", shear2d_x(0.5)},
        {"reflect2d\\_y()", reflect2d_y()},
        {"rotate2d(30°)", rotate2d(kPi / 6)},
        {"translate2d(1, 0.5)", translate2d(Vec2(1, 0.5))},
        {"rotate2d\\_about((1,1), 90°)", rotate2d_about(Vec2(1, 1), kPi / 2)},
    };
    std::vector<Plot> plots;
    fmt::print("lab 1 demo: the roof tip (0.5, 1.5) of a unit house under each transform\n");
    for (const Example& e : examples) {
        Plot p;
        p.title = e.name;
        p.equal_axes = true;
        p.xrange = "[-2:3]";
        p.yrange = "[-1:2.5]";
        p.series = {shape("original", Mat3(1.0), "lc rgb '#999999' dt 2 lw 2"),
                    shape("transformed", e.m, "lc rgb '#1f77b4' lw 3")};
        plots.push_back(p);
        const Vec2 tip = transform_point(e.m, Vec2(0.5, 1.5));
        std::string name = e.name;
        std::erase(name, '\\');  // gnuplot's escape for a literal underscore
        fmt::print("  {:<28} -> ({:7.4f}, {:7.4f})\n", name, tip.x, tip.y);
    }
    const std::filesystem::path png = out / "house_transforms.png";
    write_plots(png, plots, 2, 3, 1500, 900);

    // Two numbers the lab is about.
    const double t = 1e-8;
    const Vec3 a(1, 0, 0), b(1, t, 0);
    fmt::print("angle between x̂ and (1, 1e-8, 0): atan2 form {:.17g}, acos form {:.17g} (true {:.17g})\n",
               angle_between(a, b), angle_between_acos(a, b), std::atan(t));
    const Quat q0 = quat_from_axis_angle(Vec3(0, 0, 1), 0.0), q1 = quat_from_axis_angle(Vec3(0, 0, 1), kPi / 2);
    const AxisAngle mid = quat_to_axis_angle(slerp(q0, q1, 0.5));
    fmt::print("slerp halfway from 0° to 90° about z: {:.6f}°\n", mid.angle * 180 / kPi);
    fmt::print("wrote {}\n", png.string());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const std::filesystem::path out = argc > 1 ? argv[1] : "out/demo/lab01";
    try {
        return run(out);
    } catch (const rasterlab::NotImplemented& e) {
        std::cerr << "demo_lab01: lab 1 is not finished yet: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "demo_lab01: " << e.what() << "\n";
        return 1;
    }
}

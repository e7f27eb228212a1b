// demo_lab02 [OUT_DIR]: the benchmark camera through YOUR lab 2 matrices.
// Prints M_view, M_clip and M_viewport for the project's standard camera
// (eye (0, 1.5, 4) looking at (0, 0.5, 0), up +y, fovY 45°, 1920×1080, near 0.1,
// far 100) and draws a unit cube's wireframe as it lands on the screen:
// OUT_DIR/cube_wireframe.png (default out/demo/lab02).
#include <array>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <limits>
#include <numbers>
#include <string>

#include <fmt/format.h>

#include "02_viewing/viewing.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/plot.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::lab2;

constexpr int kWidth = 1920, kHeight = 1080;

void print_matrix(const std::string& name, const glm::mat4& m) {
    fmt::print("{} =\n", name);
    for (int r = 0; r < 4; ++r)  // GLM is column-major: m[column][row]
        fmt::print("  [{:11.6f} {:11.6f} {:11.6f} {:11.6f}]\n", m[0][r], m[1][r], m[2][r], m[3][r]);
}

int run(const std::filesystem::path& out) {
    std::filesystem::create_directories(out);
    const glm::vec3 eye(0, 1.5f, 4), centre(0, 0.5f, 0), up(0, 1, 0);
    const float fovy = std::numbers::pi_v<float> / 4, aspect = float(kWidth) / float(kHeight);
    const float n = -0.1f, f = -100.0f;  // the z of the planes: the camera looks down −z

    const glm::mat4 view = view_matrix(eye, centre - eye, up);
    const glm::mat4 clip = m_clip(fovy, aspect, n, f);
    const glm::mat4 viewport = m_viewport(kWidth, kHeight);
    fmt::print("lab 2 demo: the benchmark camera (fovY 45°, {}x{}, near 0.1, far 100)\n", kWidth, kHeight);
    print_matrix("M_view", view);
    print_matrix("M_persp (the notes' matrix; w = z < 0 in front)", m_persp(fovy, aspect, n, f));
    print_matrix("M_clip = -M_persp (w = -z > 0 in front)", clip);
    print_matrix("M_viewport", viewport);

    // A unit cube standing on the floor, y in [0, 1], turned 30° about y.
    const glm::mat4 model = model_matrix(glm::vec3(0, 0.5f, 0),
                                         glm::angleAxis(std::numbers::pi_v<float> / 6, glm::vec3(0, 1, 0)),
                                         glm::vec3(1));
    const glm::mat4 mvp = clip * view * model;
    std::array<glm::vec3, 8> screen{};
    fmt::print("cube corners on screen (x, y in pixels from the bottom-left; z = NDC depth, near = +1):\n");
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 local((i & 1) ? 0.5f : -0.5f, (i & 2) ? 0.5f : -0.5f, (i & 4) ? 0.5f : -0.5f);
        const glm::vec4 h = mvp * glm::vec4(local, 1);
        const glm::vec4 s = viewport * glm::vec4(glm::vec3(h) / h.w, 1);
        screen[i] = glm::vec3(s);
        fmt::print("  ({:5.2f}, {:5.2f}, {:5.2f}) -> ({:8.2f}, {:8.2f}, {:.6f})  w = {:.4f}\n", local.x, local.y,
                   local.z, s.x, s.y, s.z, h.w);
    }
    // The 12 edges join corners that differ in one bit; NaN breaks the polyline.
    Series edges;
    edges.title = "cube";
    edges.options = "lc rgb '#1f77b4' lw 2";
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < 8; ++i)
        for (int bit = 1; bit < 8; bit <<= 1)
            if (!(i & bit)) {
                for (int k : {i, i | bit}) {
                    edges.x.push_back(screen[k].x);
                    edges.y.push_back(screen[k].y);
                }
                edges.x.push_back(nan);
                edges.y.push_back(nan);
            }
    // Where the look-at centre lands: the middle of the image.
    const glm::vec4 hc = clip * view * glm::vec4(centre, 1);  // a world point: no model matrix
    const glm::vec4 sc = viewport * glm::vec4(glm::vec3(hc) / hc.w, 1);
    Series mark;
    mark.title = "look-at centre";
    mark.style = "points";
    mark.options = "pt 7 ps 1.5 lc rgb '#d62728'";
    mark.x = {sc.x};
    mark.y = {sc.y};

    Plot p;
    p.title = "A unit cube through M\\_viewport · M\\_clip · M\\_view · M\\_model";
    p.xlabel = "screen x (pixels)";
    p.ylabel = "screen y (pixels, up)";
    p.equal_axes = true;
    p.xrange = fmt::format("[0:{}]", kWidth);
    p.yrange = fmt::format("[0:{}]", kHeight);
    p.series = {edges, mark};
    p.width = 960;
    p.height = 600;
    const std::filesystem::path png = out / "cube_wireframe.png";
    write_plot(png, p);
    fmt::print("look-at centre -> ({:.2f}, {:.2f}) (image centre is ({}, {}))\n", sc.x, sc.y, kWidth / 2, kHeight / 2);
    fmt::print("wrote {}\n", png.string());
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const std::filesystem::path out = argc > 1 ? argv[1] : "out/demo/lab02";
    try {
        return run(out);
    } catch (const rasterlab::NotImplemented& e) {
        std::cerr << "demo_lab02: lab 2 is not finished yet: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "demo_lab02: " << e.what() << "\n";
        return 1;
    }
}

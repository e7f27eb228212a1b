// Lab 2 figures: they run YOUR lab 2 functions, so the pictures show your code.
// `./lab figures 2` writes them to out/figures/lab02/<name>.png (plus .csv data
// and a .gp script per figure, to re-plot without re-running).
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "02_viewing/viewing.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/plot.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::lab2;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Series line(const std::string& title, const std::string& options) {
    Series s;
    s.title = title;
    s.options = options;
    return s;
}

void pen_up(Series& s) {
    s.x.push_back(kNaN);
    s.y.push_back(kNaN);
}

// Side view (the y–z plane, x = 0) of the point (0, y, z) after the matrix m and
// the division by w: returns (z', y') so that z runs along the horizontal axis.
glm::dvec2 side(const glm::mat4& m, double y, double z) {
    const glm::dvec4 h = glm::dmat4(m) * glm::dvec4(0, y, z, 1);
    return {h.z / h.w, h.y / h.w};
}

// Log-spaced samples of [a, b], both ends included.
std::vector<double> logspace(double a, double b, int count) {
    std::vector<double> v;
    for (int i = 0; i < count; ++i) v.push_back(a * std::pow(b / a, double(i) / (count - 1)));
    return v;
}

}  // namespace

RASTERLAB_FIGURE(squish_side_view, 2,
                 "The squish (挤压) M_persp→ortho seen from the side (y against z, the camera at z = 0 "
                 "looking left): the frustum becomes a cuboid, the near plane (z = n) and the far plane's z "
                 "stay put, rays from the eye become horizontal, and the slices of constant z in between "
                 "crowd toward the FAR plane.") {
    const float n = -1, f = -4;
    const double t = 1;  // half height on the near plane (fovY = 90°)
    const glm::mat4 identity(1.0f), squish = m_persp_to_ortho(n, f);
    const int slices = 6, rays = 4;
    std::vector<Plot> plots;
    for (const bool after : {false, true}) {
        const glm::mat4& m = after ? squish : identity;
        Series slice = line("slices of constant z (equally spaced before)", "lc rgb '#1f77b4' lw 2");
        Series ray = line("rays from the eye", "lc rgb '#999999' lw 1.5 dt 2");
        Series outline = line("frustum", "lc rgb '#000000' lw 3");
        for (int k = 0; k <= slices; ++k) {
            const double z = n + (f - n) * k / slices, h = t * z / n;
            for (double y : {-h, h}) {
                const glm::dvec2 p = side(m, y, z);
                slice.x.push_back(p.x);
                slice.y.push_back(p.y);
            }
            pen_up(slice);
        }
        for (int j = -rays / 2; j <= rays / 2; ++j) {
            const double s = double(j) / (rays / 2);  // y/z as a fraction of the edge's
            for (int k = 0; k <= 40; ++k) {
                const double z = n + (f - n) * k / 40;
                const glm::dvec2 p = side(m, s * t * z / n, z);
                ray.x.push_back(p.x);
                ray.y.push_back(p.y);
            }
            pen_up(ray);
        }
        // The outline: near edge, top, far edge, bottom.
        for (const auto& yz : {glm::dvec2(-t, n), glm::dvec2(t, n), glm::dvec2(t * f / n, f),
                               glm::dvec2(-t * f / n, f), glm::dvec2(-t, n)}) {
            const glm::dvec2 p = side(m, yz.x, yz.y);
            outline.x.push_back(p.x);
            outline.y.push_back(p.y);
        }
        Plot p;
        p.title = after ? "after M\\_persp→ortho (divided by w)" : "before: the frustum, n = −1, f = −4";
        p.xlabel = "z";
        p.ylabel = "y";
        p.equal_axes = true;
        p.xrange = "[-4.5:0.5]";
        p.yrange = "[-4.5:4.5]";
        p.extra = {"set key below"};
        p.series = {outline, ray, slice};
        if (!after) {
            Series eye;
            eye.title = "eye";
            eye.style = "points";
            eye.options = "pt 7 ps 1.5 lc rgb '#d62728'";
            eye.x = {0.0};
            eye.y = {0.0};
            p.series.push_back(eye);
        }
        plots.push_back(p);
    }
    write_plots(ctx.png(), plots, 1, 2, 1400, 760);
    const double mid = 0.5 * (n + f);
    ctx.notes.push_back(fmt::format("the middle slice z = {:.2f} moves to z' = {:.3f}", mid, squished_z(mid, n, f)));
}

RASTERLAB_FIGURE(squished_z_curve, 2,
                 "The notes' open question answered: after the squish a point at depth z goes to "
                 "z' = n + f − nf/z. Between the planes z' < z (below the dashed identity): every point moves "
                 "toward the far plane, most at z = −√(nf) (dots), and not at all at z = n or z = f.") {
    Plot p;
    p.title = "z' = n + f − nf/z against z (f = −10)";
    p.xlabel = "z (before)";
    p.ylabel = "z' (after the squish)";
    p.equal_axes = true;
    p.xrange = "[-10:0]";
    p.yrange = "[-10:0]";
    p.extra = {"set key top left"};
    const double f = -10;
    const char* colours[] = {"#1f77b4", "#2ca02c", "#d62728"};
    Series peaks;
    peaks.title = "largest move, z = −√(nf)";
    peaks.style = "points";
    peaks.options = "pt 7 ps 1.5 lc rgb '#000000'";
    int c = 0;
    for (double n : {-0.5, -2.0, -5.0}) {
        Series s = line(fmt::format("n = {}", n), fmt::format("lc rgb '{}' lw 3", colours[c++]));
        for (int k = 0; k <= 200; ++k) {
            const double z = n + (f - n) * k / 200;
            s.x.push_back(z);
            s.y.push_back(squished_z(z, n, f));
        }
        p.series.push_back(s);
        const double zm = -std::sqrt(n * f);
        peaks.x.push_back(zm);
        peaks.y.push_back(squished_z(zm, n, f));
        ctx.notes.push_back(fmt::format("n = {}: largest move {:.3f} at z = {:.3f} ((√|f| − √|n|)² = {:.3f})", n,
                                        zm - squished_z(zm, n, f), zm,
                                        std::pow(std::sqrt(-f) - std::sqrt(-n), 2)));
    }
    p.series.push_back(peaks);
    Series id = line("z' = z", "lc rgb '#999999' lw 2 dt 2");
    id.x = {-10, 0};
    id.y = {-10, 0};
    p.series.push_back(id);
    write_plot(ctx.png(), p);
}

RASTERLAB_FIGURE(ndc_depth_distribution, 2,
                 "NDC depth against view distance d for several near/far planes (m_persp, near → +1, "
                 "far → −1). The curve is a hyperbola in d: half of the NDC range is spent on d < 2·near, "
                 "so a smaller near plane leaves less of it for the rest of the scene, while moving the far "
                 "plane from 100 to 1000 (dashed) changes almost nothing.") {
    Plot p;
    p.title = "NDC z of the point (0, 0, −d)";
    p.xlabel = "view distance d = −z";
    p.ylabel = "NDC z";
    p.logx = true;
    p.yrange = "[-1.05:1.05]";
    p.extra = {"set key bottom left", "set grid"};
    const double planes[][2] = {{0.01, 100}, {0.1, 100}, {1, 100}, {0.1, 1000}};
    const char* styles[] = {"lc rgb '#d62728' lw 3", "lc rgb '#1f77b4' lw 3", "lc rgb '#2ca02c' lw 3",
                            "lc rgb '#000000' lw 2 dt 2"};
    for (int i = 0; i < 4; ++i) {
        const double near = planes[i][0], far = planes[i][1];
        const glm::mat4 m = m_persp(0.7853982f, 1.0f, float(-near), float(-far));
        Series s = line(fmt::format("near {}, far {}", near, far), styles[i]);
        for (double d : logspace(near, far, 300)) {
            const glm::dvec4 h = glm::dmat4(m) * glm::dvec4(0, 0, -d, 1);
            s.x.push_back(d);
            s.y.push_back(h.z / h.w);
        }
        p.series.push_back(s);
        // NDC z = 0 where A + B/z = 0 (A = m[2][2], B = m[3][2], w = z).
        ctx.notes.push_back(fmt::format("near {}, far {}: NDC z = 0 at d = {:.4g}", near, far,
                                        double(m[3][2]) / double(m[2][2])));
    }
    write_plot(ctx.png(), p);
}

RASTERLAB_FIGURE(ndc_depth_resolution, 2,
                 "Depth resolution: the view-space distance between two adjacent storable NDC z values, "
                 "against distance (log-log), for float32 NDC z and for a 24-bit fixed-point depth buffer. "
                 "It grows like d²/near: far away, whole objects share one depth value (z-fighting). The dip "
                 "of the float32 curves is where NDC z crosses 0 (d ≈ 2·near), the only place floats are "
                 "dense; near ±1 they are no better than fixed point (2^-24 vs 2^-23 steps).") {
    Plot p;
    p.title = "distance between adjacent depth values";
    p.xlabel = "view distance d";
    p.ylabel = "Δd (view-space units)";
    p.logx = true;
    p.logy = true;
    p.extra = {"set key top left", "set grid", "set format y '10^{%L}'"};
    const double planes[][2] = {{0.1, 100}, {0.01, 100}};
    const char* colours[] = {"#1f77b4", "#d62728"};
    for (int i = 0; i < 2; ++i) {
        const double near = planes[i][0], far = planes[i][1];
        const glm::mat4 m = m_persp(0.7853982f, 1.0f, float(-near), float(-far));
        const double A = m[2][2], B = m[3][2];                      // NDC z = A + B/z (w = z)
        auto z_of = [&](double ndc) { return B / (ndc - A); };     // the inverse
        const double step24 = 2.0 / (std::ldexp(1.0, 24) - 1);      // [−1, 1] in 2^24 − 1 steps
        Series fl = line(fmt::format("float32, near {}", near), fmt::format("lc rgb '{}' lw 3", colours[i]));
        Series fx = line(fmt::format("24-bit fixed, near {}", near), fmt::format("lc rgb '{}' lw 2 dt 2", colours[i]));
        for (double d : logspace(near * 1.01, far, 200)) {
            const double ndc = A + B / -d;
            const float v = float(ndc);  // what a float32 buffer stores
            const double up = std::nextafter(v, 2.0f);  // the next value toward the near plane
            fl.x.push_back(d);
            fl.y.push_back(std::abs(z_of(up) - z_of(v)));
            fx.x.push_back(d);
            fx.y.push_back(std::abs(z_of(ndc + step24) - z_of(ndc)));
        }
        ctx.notes.push_back(fmt::format("near {}, far {}: Δd at the far plane {:.3g} (float32), {:.3g} (24-bit)",
                                        near, far, fl.y.back(), fx.y.back()));
        p.series.push_back(fl);
        p.series.push_back(fx);
    }
    write_plot(ctx.png(), p);
}

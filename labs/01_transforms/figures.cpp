// Lab 1 figures: they run YOUR lab 1 functions, so the pictures show your code.
// `./lab figures 1` writes them to out/figures/lab01/<name>.png (plus .csv data
// and a .gp script per figure, to re-plot without re-running).
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "01_transforms/transforms.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/plot.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::lab1;

constexpr double kPi = std::numbers::pi;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
double deg(double d) { return d * kPi / 180.0; }

// A house outline; a NaN point lifts the pen (gnuplot draws a gap).
std::vector<Vec2> house() {
    return {{0, 0},   {1, 0},     {1, 1},   {0.5, 1.5}, {0, 1},   {0, 0},
            {kNaN, 0}, {0.6, 0}, {0.6, 0.5}, {0.85, 0.5}, {0.85, 0}};
}

Series shape(const std::string& title, const std::vector<Vec2>& pts, const Mat3& m,
             const std::string& options) {
    Series s;
    s.title = title;
    s.options = options;
    for (const Vec2& p : pts) {
        if (std::isnan(p.x)) {
            s.x.push_back(kNaN);
            s.y.push_back(kNaN);
            continue;
        }
        const Vec2 q = transform_point(m, p);
        s.x.push_back(q.x);
        s.y.push_back(q.y);
    }
    return s;
}

Series marker(const std::string& title, const Vec2& p, const std::string& options) {
    Series s;
    s.title = title;
    s.style = "points";
    s.options = options;
    s.x = {p.x};
    s.y = {p.y};
    return s;
}

Series arrow(const std::string& title, const Vec2& tip, const std::string& options) {
    Series s;
    s.title = title;
    s.options = options;
    s.x = {0.0, tip.x};
    s.y = {0.0, tip.y};
    return s;
}

const char* kGray = "lc rgb '#999999' dt 2 lw 2";
const char* kBlue = "lc rgb '#1f77b4' lw 3";
const char* kRed = "lc rgb '#d62728' lw 3";

}  // namespace

RASTERLAB_FIGURE(transforms_not_commutative, 1,
                 "Transforms do not commute: T·R (rotate 45°, then move 2 right) and R·T (move, then "
                 "rotate) put the same house in different places (变换顺序).") {
    const Mat3 T = translate2d(Vec2(2, 0));
    const Mat3 R = rotate2d(deg(45));
    Plot p;
    p.title = "T·R ≠ R·T";
    p.equal_axes = true;
    p.xrange = "[-0.5:3.2]";
    p.yrange = "[-0.5:3.2]";
    p.extra = {"set key outside right top"};
    p.xlabel = "x";
    p.ylabel = "y";
    p.series = {shape("original", house(), Mat3(1.0), kGray),
                shape("T·R: rotate first, then translate", house(), T * R, kBlue),
                shape("R·T: translate first, then rotate", house(), R * T, kRed)};
    write_plot(ctx.png(), p);
    const Vec2 tip_tr = transform_point(T * R, Vec2(0.5, 1.5)), tip_rt = transform_point(R * T, Vec2(0.5, 1.5));
    ctx.notes.push_back(fmt::format("roof tip: T·R → ({:.3f}, {:.3f}), R·T → ({:.3f}, {:.3f})", tip_tr.x,
                                    tip_tr.y, tip_rt.x, tip_rt.y));
}

RASTERLAB_FIGURE(rotate_about_point, 1,
                 "Rotation about a point c = T(c)·R(α)·T(−c) (变换的分解): copies at α = 0°, 60°, …, 300° "
                 "circle c; the dashed copy is R(60°) about the origin instead.") {
    const Vec2 c(2, 1);
    const Mat3 place = translate2d(Vec2(2.5, 0.5));
    Plot p;
    p.title = "rotate2d\\_about(c, α)";
    p.equal_axes = true;
    p.extra = {"set key outside right top"};
    for (int k = 0; k < 6; ++k) {
        const double a = deg(60.0 * k);
        const std::string colour = k == 0 ? "lc rgb '#1f77b4' lw 3" : "lc rgb '#1f77b4' lw 1.5";
        // An empty title keeps a series out of the key (gnuplot `title ""`).
        p.series.push_back(shape(k == 0 ? "α = 0" : k == 1 ? "α = 60°, 120°, …" : "", house(),
                                 rotate2d_about(c, a) * place, colour));
    }
    p.series.push_back(shape("R(60°) about the origin", house(), rotate2d(deg(60)) * place, kRed + std::string(" dt 2")));
    p.series.push_back(marker("c", c, "pt 7 ps 2 lc rgb '#000000'"));
    p.series.push_back(marker("origin", Vec2(0, 0), "pt 6 ps 2 lc rgb '#000000'"));
    write_plot(ctx.png(), p);
}

RASTERLAB_FIGURE(notes_rotation_clockwise, 1,
                 "Erratum: the notes' \"counter-clockwise\" matrix [[cos, sin], [−sin, cos]] turns the house "
                 "CLOCKWISE by 30°; rotate2d(30°) = [[cos, −sin], [sin, cos]] turns it counter-clockwise.") {
    const double th = deg(30);
    // The notes' matrix, written row by row (GLM takes columns, hence the transpose).
    const Mat3 notes = glm::transpose(Mat3(std::cos(th), std::sin(th), 0, -std::sin(th), std::cos(th), 0, 0, 0, 1));
    const Mat3 ccw = rotate2d(th);
    const Mat3 place = translate2d(Vec2(1.0, -0.2));
    Plot p;
    p.title = "θ = 30°: which way does it turn?";
    p.equal_axes = true;
    p.extra = {"set key outside right top"};
    p.series = {shape("original", house(), place, kGray),
                shape("rotate2d(θ): counter-clockwise", house(), ccw * place, kBlue),
                shape("the notes' matrix: clockwise", house(), notes * place, kRed),
                arrow("x̂", Vec2(2, 0), "lc rgb '#999999' lw 2"),
                arrow("rotate2d(θ)·x̂", 2.0 * transform_vector(ccw, Vec2(1, 0)), "lc rgb '#1f77b4' lw 2 dt 3"),
                arrow("notes·x̂", 2.0 * Vec2(notes * Vec3(1, 0, 0)), "lc rgb '#d62728' lw 2 dt 3")};
    write_plot(ctx.png(), p);
}

RASTERLAB_FIGURE(angle_error_acos_vs_atan2, 1,
                 "Error of the angle between two vectors: acos(a·b/|a||b|) loses half the digits near 0 and π "
                 "(the cosine is flat there); atan2(|a×b|, a·b) stays at rounding level. Errors below 1e-17 "
                 "are drawn at 1e-17.") {
    // Exact inputs with a known angle: a = x̂, b = (±1, t, 0); the angle is atan(t)
    // (or π − atan(t)), evaluated by the C library to within an ulp.
    Series acos0{"acos form", {}, {}, "lines", kRed}, atan0{"atan2 form", {}, {}, "lines", kBlue};
    Series acospi = acos0, atanpi = atan0;
    Series theory0{"ε/θ² (theory for acos)", {}, {}, "lines", kGray};
    Series theorypi{"ε/δ (theory for acos)", {}, {}, "lines", kGray};
    const double eps = std::numeric_limits<double>::epsilon() / 2;
    const double floor = 1e-17;
    double worst_atan = 0, worst_acos = 0;
    for (int i = 0; i <= 240; ++i) {
        const double t = std::pow(10.0, -12.0 + 12.0 * i / 240.0);  // 1e-12 … 1
        const double th = std::atan(t);
        const Vec3 a(1, 0, 0), b(1, t, 0), c(-1, t, 0);
        const double e_atan = std::abs(angle_between(a, b) - th) / th;
        const double e_acos = std::abs(angle_between_acos(a, b) - th) / th;
        acos0.x.push_back(th);
        acos0.y.push_back(std::max(e_acos, floor));
        atan0.x.push_back(th);
        atan0.y.push_back(std::max(e_atan, floor));
        theory0.x.push_back(th);
        theory0.y.push_back(std::min(1.0, eps / (th * th)));
        worst_atan = std::max(worst_atan, e_atan);
        worst_acos = std::max(worst_acos, e_acos);
        const double truth_pi = kPi - th;
        acospi.x.push_back(th);
        acospi.y.push_back(std::max(std::abs(angle_between_acos(a, c) - truth_pi), floor));
        atanpi.x.push_back(th);
        atanpi.y.push_back(std::max(std::abs(angle_between(a, c) - truth_pi), floor));
        theorypi.x.push_back(th);
        theorypi.y.push_back(std::min(th, eps / th));
    }
    Plot near0;
    near0.title = "near 0: relative error of θ";
    near0.xlabel = "true angle θ (rad)";
    near0.ylabel = "|θ̃ − θ| / θ";
    near0.logx = near0.logy = true;
    near0.extra = {"set key bottom left"};
    near0.series = {theory0, acos0, atan0};
    Plot nearpi;
    nearpi.title = "near π: absolute error of θ = π − δ";
    nearpi.xlabel = "δ = π − θ (rad)";
    nearpi.ylabel = "|θ̃ − θ| (rad)";
    nearpi.logx = nearpi.logy = true;
    nearpi.extra = {"set key top right"};
    nearpi.series = {theorypi, acospi, atanpi};
    write_plots(ctx.png(), {near0, nearpi}, 1, 2, 1400, 560);
    ctx.notes.push_back(fmt::format("worst relative error near 0: atan2 {:.1e}, acos {:.1e}", worst_atan, worst_acos));
}

RASTERLAB_FIGURE(gimbal_lock, 1,
                 "Gimbal lock (万向节死锁), R = Rz(yaw)·Ry(pitch)·Rx(roll): at pitch = 0 sweeping roll and "
                 "sweeping yaw move a probe point along different circles; at pitch = 90° both sweeps trace "
                 "the SAME circle — one degree of freedom is lost.") {
    const Vec3 probe = glm::normalize(Vec3(0.3, 0.8, 0.5));
    // A fixed oblique view of 3D: u to the right, v up.
    auto view = [](const Vec3& p) {
        return Vec2(p.x * std::cos(deg(30)) - p.y * std::cos(deg(30)), p.z + (p.x + p.y) * std::sin(deg(30)) * 0.5);
    };
    auto panel = [&](double pitch, const std::string& title) {
        Series roll{"sweep roll (yaw = 0)", {}, {}, "lines", "lc rgb '#1f77b4' lw 5"};
        Series yaw{"sweep yaw (roll = 0)", {}, {}, "points", "pt 7 ps 0.7 lc rgb '#d62728'"};
        for (int i = 0; i <= 72; ++i) {
            const double a = deg(-180.0 + 5.0 * i);
            const Vec2 r = view(euler_to_matrix({a, pitch, 0.0}) * probe);
            const Vec2 y = view(euler_to_matrix({0.0, pitch, a}) * probe);
            roll.x.push_back(r.x);
            roll.y.push_back(r.y);
            yaw.x.push_back(y.x);
            yaw.y.push_back(y.y);
        }
        Plot p;
        p.title = title;
        p.equal_axes = true;
        p.xrange = "[-1.6:1.6]";
        p.yrange = "[-1.4:1.6]";
        p.extra = {"unset xtics", "unset ytics", "set key bottom left"};
        const Vec2 o = view(Vec3(0.0));
        const char* axis_names[3] = {"x", "y", "z"};
        for (int k = 0; k < 3; ++k) {
            Vec3 e(0.0);
            e[k] = 1.2;
            const Vec2 tip = view(e);
            p.series.push_back({"", {o.x, tip.x}, {o.y, tip.y}, "lines", "lc rgb '#999999' lw 1"});
            p.extra.push_back(fmt::format("set label '{}' at {},{} tc rgb '#666666'", axis_names[k], tip.x, tip.y));
        }
        p.series.push_back(roll);
        p.series.push_back(yaw);
        return p;
    };
    write_plots(ctx.png(), {panel(0.0, "pitch = 0°: two different circles"),
                            panel(kPi / 2, "pitch = 90°: one circle (gimbal lock)")},
                1, 2, 1400, 640);
    const EulerDecomposition d = matrix_to_euler(euler_to_matrix({0.3, kPi / 2, 0.5}));
    ctx.notes.push_back(fmt::format("matrix_to_euler(roll 0.3, pitch 90°, yaw 0.5): gimbal_lock = {}, "
                                    "roll = {:.3f}, yaw = {:.3f} (= yaw − roll)",
                                    d.gimbal_lock, d.angles.roll, d.angles.yaw));
}

RASTERLAB_FIGURE(slerp_speed, 1,
                 "Interpolating a 160° turn: slerp moves at constant angular speed; nlerp takes the same path "
                 "but is fastest in the middle; interpolating Euler angles leaves the shortest path and its "
                 "speed wanders.") {
    const Quat a = quat_from_axis_angle(Vec3(1, 0, 0), deg(10));
    const Quat b = quat_multiply(quat_from_axis_angle(Vec3(1, 2, 0.5), deg(160)), a);
    const double total = quat_to_axis_angle(quat_multiply(glm::conjugate(a), b)).angle;
    const EulerAngles ea = matrix_to_euler(quat_to_matrix(a)).angles;
    const EulerAngles eb = matrix_to_euler(quat_to_matrix(b)).angles;
    auto travelled = [&](const Quat& q) { return quat_to_axis_angle(quat_multiply(glm::conjugate(a), q)).angle; };

    Series s_pos{"slerp", {}, {}, "lines", kBlue}, n_pos{"nlerp", {}, {}, "lines", kRed},
        e_pos{"lerp of Euler angles", {}, {}, "lines", "lc rgb '#2ca02c' lw 3"};
    Series s_speed = s_pos, n_speed = n_pos, e_speed = e_pos;
    auto euler_lerp = [&](double t) {
        return EulerAngles{ea.roll + t * (eb.roll - ea.roll), ea.pitch + t * (eb.pitch - ea.pitch),
                           ea.yaw + t * (eb.yaw - ea.yaw)};
    };
    Series* pos_series[3] = {&s_pos, &n_pos, &e_pos};
    Series* speed_series[3] = {&s_speed, &n_speed, &e_speed};
    const int steps = 200;
    Quat last[3] = {a, a, a};
    for (int i = 0; i <= steps; ++i) {
        const double t = double(i) / steps;
        const Quat qs[3] = {slerp(a, b, t), nlerp(a, b, t), matrix_to_quat(euler_to_matrix(euler_lerp(t)))};
        for (int k = 0; k < 3; ++k) {
            pos_series[k]->x.push_back(t);
            pos_series[k]->y.push_back(travelled(qs[k]) / total);
            if (i > 0) {
                // Speed: the rotation angle between consecutive samples, per unit t,
                // relative to slerp's constant speed (= total).
                const double d = quat_to_axis_angle(quat_multiply(glm::conjugate(last[k]), qs[k])).angle;
                speed_series[k]->x.push_back(t - 0.5 / steps);
                speed_series[k]->y.push_back(d * steps / total);
            }
            last[k] = qs[k];
        }
    }
    Plot pos;
    pos.title = "angle travelled / total angle";
    pos.xlabel = "t";
    pos.ylabel = "fraction of the turn";
    pos.series = {s_pos, n_pos, e_pos};
    Plot speed;
    speed.title = "angular speed / slerp's (constant) speed";
    speed.xlabel = "t";
    speed.ylabel = "relative speed";
    speed.series = {s_speed, n_speed, e_speed};
    write_plots(ctx.png(), {pos, speed}, 1, 2, 1400, 560);
    ctx.notes.push_back(fmt::format("total turn {:.1f}°", total * 180 / kPi));
}

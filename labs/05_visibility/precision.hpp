#pragma once
// Lab 5's depth-precision study (given; it runs your Lab5.T5 depth_code).
//
// The scene: a camera at the origin looking down −Z (fovY 45°, square image),
// and two PARALLEL planes, both tilted by 50° from the view axis (like a floor
// seen from above at a slant), at perpendicular distances h and h·(1 + δ) from
// the camera. A pixel's ray t·u meets a plane p·m = h at view depth
// h / (u·m), so along EVERY ray the back plane is exactly (1 + δ) times as far
// as the front one: "a relative distance δ apart". The viewing distance D is
// the front plane's depth at the image centre (h = D·cos 50°); across the
// image the depth ranges from about 0.6·D to 3·D.
//
// Both planes are drawn, the BACK one first, with the depth test LESS: a pixel
// is resolved wrongly (z-fighting) when the front plane's code is not
// strictly smaller than the back plane's, i.e. when the format stores both
// depths as the same value. Pixels where either plane lies outside
// [near, far] are not counted. Only storage is modelled: depths are exact (in
// double) before they are rounded to the format, so the study isolates what
// the format can represent (a rasterizer's interpolation adds its own
// rounding on top).
#include <cmath>
#include <string>

#include "05_visibility/visibility.hpp"

namespace rasterlab::lab5 {

inline const char* format_name(DepthFormat f) {
    switch (f) {
        case DepthFormat::float32_ndc: return "float32 NDC z";
        case DepthFormat::float32_reversed: return "float32 reversed-Z";
        case DepthFormat::fixed24: return "24-bit fixed";
        case DepthFormat::fixed16: return "16-bit fixed";
    }
    return "?";
}

inline constexpr DepthFormat kDepthFormats[] = {DepthFormat::float32_ndc, DepthFormat::float32_reversed,
                                                DepthFormat::fixed24, DepthFormat::fixed16};

struct ZFightResult {
    long long pixels = 0;  // pixels where both planes are inside [near, far]
    long long wrong = 0;   // of those, resolved wrongly
    double fraction() const { return pixels > 0 ? static_cast<double>(wrong) / static_cast<double>(pixels) : 0.0; }
};

// Per-pixel view depths of the two planes (positive distances along −Z):
// fn(x, y, front, back) for every pixel of a size × size image.
template <class Fn>
void for_each_plane_pixel(double distance, double delta, int size, Fn&& fn) {
    const double pi = 3.14159265358979323846;
    const double theta = 50.0 * pi / 180.0, psi = 30.0 * pi / 180.0;  // tilt, and its direction in the image
    const double tan_half = std::tan(22.5 * pi / 180.0);
    // m: the planes' unit normal, pointing away from the camera; u = (x·tan, y·tan, −1).
    const double mx = std::sin(theta) * std::sin(psi), my = -std::sin(theta) * std::cos(psi), mz = -std::cos(theta);
    const double h = distance * -mz;  // the centre ray u = (0, 0, −1) has u·m = −mz
    for (int y = 0; y < size; ++y) {
        const double y_ndc = (2.0 * y + 1.0) / size - 1.0;
        for (int x = 0; x < size; ++x) {
            const double x_ndc = (2.0 * x + 1.0) / size - 1.0;
            const double um = x_ndc * tan_half * mx + y_ndc * tan_half * my - mz;  // > 0.2 for every pixel
            fn(x, y, h / um, h * (1.0 + delta) / um);
        }
    }
}

// The fraction of pixels resolved wrongly for one format, near/far
// (distances), viewing distance and relative separation δ.
inline ZFightResult zfight(DepthFormat format, double near_dist, double far_dist, double distance, double delta,
                           int size = 256) {
    ZFightResult r;
    const double n = -near_dist, f = -far_dist;
    for_each_plane_pixel(distance, delta, size, [&](int, int, double front, double back) {
        if (front < near_dist || back > far_dist) return;
        ++r.pixels;
        if (!(depth_code(format, -front, n, f) < depth_code(format, -back, n, f))) ++r.wrong;
    });
    return r;
}

// The study's grid (the handout's table and the figure): far = 1e5, near =
// far / ratio for ratio = 1e1 … 1e8 (so 1e8 is near = 1e-3, far = 1e5);
// viewing distances near^(1−t)·far^t for t = 1/4, 1/2, 3/4; δ = 1e-4.
inline constexpr double kStudyFar = 1e5;
inline constexpr double kStudyDelta = 1e-4;
inline constexpr double kStudyT[] = {0.25, 0.5, 0.75};
inline double study_distance(double near_dist, double far_dist, double t) {
    return std::exp((1.0 - t) * std::log(near_dist) + t * std::log(far_dist));
}

}  // namespace rasterlab::lab5

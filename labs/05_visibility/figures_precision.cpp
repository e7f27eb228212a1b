// Lab 5 figure: the depth-precision study (labs/05_visibility/precision.hpp),
// run with the build's depth_code (Lab5.T5). Writes the plot, its CSV and .gp,
// and the handout's table as depth_precision_table.md.
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "05_visibility/precision.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/plot.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::lab5;

const char* kStyle[] = {"lw 2 lc rgb '#1f77b4'", "lw 3 lc rgb '#d62728'", "lw 2 lc rgb '#2ca02c'",
                        "lw 2 lc rgb '#9467bd'"};

// Relative depth resolution at view distance D: the smallest relative
// separation δ that the format can still store as two different values,
// (one storage step) / (|d stored / dD| · D). Exact derivatives of the
// formulas in visibility.hpp; steps = one float ulp at the stored value, or
// one fixed-point step.
double relative_resolution(DepthFormat f, double N, double F, double D) {
    const double slope = N * F / (D * D * (F - N));  // |d(window depth)/dD|; reversed: the same; NDC z: twice it
    switch (f) {
        case DepthFormat::fixed24: return (1.0 / 16777215.0) / (slope * D);
        case DepthFormat::fixed16: return (1.0 / 65535.0) / (slope * D);
        case DepthFormat::float32_reversed: {
            const float r = static_cast<float>(N * (F - D) / (D * (F - N)));
            return (std::nextafter(r, 2.0f) - r) / (slope * D);
        }
        case DepthFormat::float32_ndc: {
            const float z = static_cast<float>(-(F + N) / (F - N) + 2.0 * F * N / ((F - N) * D));
            return (z - std::nextafter(z, -2.0f)) / (2.0 * slope * D);
        }
    }
    return 0;
}

}  // namespace

RASTERLAB_FIGURE(depth_precision, 5,
                 "Depth precision [extreme]: left, the fraction of pixels where two parallel planes a relative "
                 "distance 1e-4 apart z-fight, against the far/near ratio (far = 1e5, viewing distance "
                 "sqrt(near·far)); right, the smallest relative separation each format can resolve, against the "
                 "viewing distance, for near = 1e-3, far = 1e5. Reversed-Z float keeps a constant relative "
                 "step (~1e-7) at every distance; the others lose resolution in proportion to the distance") {
    Plot frac;
    frac.title = "z-fighting, delta = 1e-4, distance = sqrt(near*far)";
    frac.xlabel = "far / near";
    frac.ylabel = "fraction of pixels wrong";
    frac.logx = true;
    frac.yrange = "[-0.02:1.02]";
    frac.extra = {"set key left top"};
    Plot res;
    res.title = "relative depth resolution, near = 1e-3, far = 1e5";
    res.xlabel = "viewing distance";
    res.ylabel = "smallest resolvable relative separation";
    res.logx = res.logy = true;
    res.extra = {"set key left top"};
    std::string table = "| far/near (near) | float32 NDC z | float32 reversed-Z | 24-bit fixed | 16-bit fixed |\n"
                        "|---|---|---|---|---|\n";
    for (int fi = 0; fi < 4; ++fi) {
        const DepthFormat f = kDepthFormats[fi];
        Series s{format_name(f), {}, {}, "linespoints", kStyle[fi]};
        for (int k = 1; k <= 8; ++k) {
            const double near = kStudyFar / std::pow(10.0, k);
            s.x.push_back(std::pow(10.0, k));
            s.y.push_back(zfight(f, near, kStudyFar, study_distance(near, kStudyFar, 0.5), kStudyDelta).fraction());
        }
        frac.series.push_back(s);
        Series r{format_name(f), {}, {}, "lines", kStyle[fi]};
        for (int i = 0; i <= 160; ++i) {
            const double D = 1e-3 * std::pow(10.0, 8.0 * i / 160.0 * 0.999);  // up to just below far
            r.x.push_back(D);
            r.y.push_back(relative_resolution(f, 1e-3, 1e5, D));
        }
        res.series.push_back(r);
    }
    for (int k = 1; k <= 8; ++k) {
        const double near = kStudyFar / std::pow(10.0, k);
        table += fmt::format("| 1e{} ({:g}) |", k, near);
        for (const DepthFormat f : kDepthFormats) {
            std::string cell;
            for (const double t : kStudyT) {
                const double frac_wrong = zfight(f, near, kStudyFar, study_distance(near, kStudyFar, t), kStudyDelta).fraction();
                cell += fmt::format("{}{:.1f}", cell.empty() ? " " : " / ", 100.0 * frac_wrong);
            }
            table += cell + " |";
        }
        table += "\n";
    }
    write_plots(ctx.png(), {frac, res}, 1, 2, 1500, 600);
    std::ofstream(ctx.side("_table.md")) << table;
    ctx.notes.push_back("table (percent wrong at distances t = 1/4, 1/2, 3/4): " + ctx.side("_table.md").string());
}

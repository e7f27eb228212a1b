// Lab 7's filter study: every filter of the method table (filters.hpp) on the
// three scenes of study.hpp — error (RMSE of linear RGB against the
// 16×16-supersampled, level-0 box-filtered reference) beside the median time
// of a 1-thread render — as a CSV, a Markdown table and an error-vs-time plot
// with the best-trade-off (Pareto) front marked.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "07_textures/study.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/label.hpp"
#include "rasterlab/plot.hpp"
#include "rasterlab/timer.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::lab7;
namespace st = rasterlab::lab7::study;

struct Row {
    std::string scene, filter;
    double rmse = 0, ms = 0, prep_ms = 0;
    std::size_t bytes = 0;
    bool front = false;
};

// Marks the rows no other row of the scene beats in both time and error.
void mark_front(std::vector<Row>& rows) {
    std::vector<Row*> by_time;
    for (Row& r : rows) by_time.push_back(&r);
    std::sort(by_time.begin(), by_time.end(), [](const Row* a, const Row* b) { return a->ms < b->ms; });
    double best = 1e300;
    for (Row* r : by_time)
        if (r->rmse < best) {
            r->front = true;
            best = r->rmse;
        }
}

}  // namespace

RASTERLAB_FIGURE(filter_study, 7,
                 "Each texture filter's error (RMSE vs a 16x16-supersampled level-0 reference) against its median "
                 "1-thread render time on the checker plane (straight and turned 45 degrees), the sphere and the photo plane; the best-trade-off "
                 "front is the line") {
    const int w = 320, h = 240, runs = 5;
    std::vector<st::Scene7> scenes;
    scenes.push_back(st::checker_plane(w, h));
    scenes.push_back(st::checker_plane_45(w, h));
    scenes.push_back(st::textured_sphere(w, h));
    scenes.push_back(st::photo_plane(w, h));
    std::vector<Row> all;
    std::vector<Plot> plots;
    for (const st::Scene7& s : scenes) {
        const st::Reference ref = st::reference(s);
        std::vector<Row> rows;
        st::FilterRenderer r(1);
        for (const FilterMethod& f : filters()) {
            Row row;
            row.scene = s.name;
            row.filter = std::string(f.name);
            row.prep_ms = time_runs([&] { FilteredTexture t(s.texture, f, s.wrap); }, 3, 0).median_ms;
            const FilteredTexture t(s.texture, f, s.wrap);
            row.bytes = t.bytes();
            RunReport rep;
            row.ms = time_runs([&] { r.render(s, t, rep); }, runs, 1).median_ms;
            long long px = 0;
            row.rmse = st::texture_rmse(r.render(s, t, rep), ref, &px);
            rows.push_back(row);
        }
        mark_front(rows);
        Plot p;
        p.title = s.name;
        p.xlabel = "median render time, 1 thread (ms)";
        p.ylabel = "RMSE vs reference (linear RGB)";
        p.extra.push_back("set key top right");
        Series pts, front;
        pts.title = "filters";
        pts.style = "points";
        pts.options = "pt 7 ps 1.2";
        front.title = "best trade-off front";
        front.style = "linespoints";
        front.options = "lw 2 pt 6 ps 2 lc rgb '#d62728'";
        std::vector<const Row*> fr;
        std::vector<std::string> names;
        for (const Row& row : rows) {
            pts.x.push_back(row.ms);
            pts.y.push_back(row.rmse);
            names.push_back(row.filter);
            if (row.front) fr.push_back(&row);
        }
        // Point labels placed clear of each other, the points and the key (top
        // right): fixed ranges and margins (11-pt characters, 9 x 17 px) so the
        // placer knows the plot area of each 800 x 550 plot of the 2 x 2 layout.
        const double x_hi = *std::max_element(pts.x.begin(), pts.x.end()) * 1.08;
        const auto [y_lo, y_hi] = std::minmax_element(pts.y.begin(), pts.y.end());
        const AxisBox axes{0.0, std::ceil(x_hi / 5) * 5, std::max(0.0, std::floor(*y_lo * 100 - 1) / 100),
                           std::ceil(*y_hi * 100 + 1) / 100};
        p.xrange = fmt::format("[{:g}:{:g}]", axes.x0, axes.x1);
        p.yrange = fmt::format("[{:g}:{:g}]", axes.y0, axes.y1);
        for (const char* m : {"set lmargin 10", "set rmargin 3", "set tmargin 2.5", "set bmargin 3.5"}) p.extra.push_back(m);
        for (const std::string& c : placed_point_labels(pts.x, pts.y, names, axes, 800 - 13 * 9, 550 - 6 * 17,
                                                         {{0.55, 0.86, 1.0, 1.0}}, 8.0, 16.0, ",10"))
            p.extra.push_back(c);
        std::sort(fr.begin(), fr.end(), [](const Row* a, const Row* b) { return a->ms < b->ms; });
        for (const Row* row : fr) {
            front.x.push_back(row->ms);
            front.y.push_back(row->rmse);
        }
        p.series = {pts, front};
        plots.push_back(p);
        all.insert(all.end(), rows.begin(), rows.end());
        ctx.notes.push_back(fmt::format("{}: {}", s.name, s.texture_source));
    }
    write_plots(ctx.png(), plots, 2, 2, 1600, 1100);
    std::ofstream csv(ctx.side("_table.csv"));
    csv << "scene,filter,rmse,median_ms,prep_ms,bytes,front\n";
    std::ofstream md(ctx.side("_table.md"));
    md << "| scene | filter | RMSE | median ms | prepare ms | storage | on the front |\n|---|---|---|---|---|---|---|\n";
    for (const Row& r : all) {
        csv << fmt::format("{},{},{:.5f},{:.3f},{:.3f},{},{}\n", r.scene, r.filter, r.rmse, r.ms, r.prep_ms, r.bytes,
                           r.front ? 1 : 0);
        md << fmt::format("| {} | {} | {:.4f} | {:.2f} | {:.2f} | {:.2f} MB | {} |\n", r.scene, r.filter, r.rmse, r.ms,
                          r.prep_ms, r.bytes / 1048576.0, r.front ? "yes" : "");
    }
}

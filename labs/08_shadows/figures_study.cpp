// Lab 8's error-against-time study (labs/08_shadows/study.hpp): shadow maps of
// 256² … 4096² crossed with PCF 1, 3, 5, 7 against the exact ray-cast
// visibility, on the benchmark scene at reduced size and on the analytic
// square scene — a CSV, a Markdown table (also printed) and an error-vs-time
// plot per scene with the best-trade-off (Pareto) front marked.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "08_shadows/study.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/plot.hpp"

namespace {

using namespace rasterlab;
namespace st = rasterlab::lab8::study;

Plot study_plot(const std::vector<st::StudyRow>& rows, const std::string& title, bool binary) {
    Plot p;
    p.title = title;
    p.xlabel = "median CPU time of pass 1 + pass 2B, 1 thread (ms)";
    p.ylabel = binary ? "wrong binary visibility (% of shaded px)" : "RMSE of visibility";
    p.logx = true;
    p.logy = true;
    p.extra.push_back("set key top right");
    const std::vector<std::pair<int, std::string>> styles = {
        {1, "pt 7 ps 1.3 lc rgb '#1f77b4'"}, {3, "pt 5 ps 1.3 lc rgb '#2ca02c'"},
        {5, "pt 9 ps 1.5 lc rgb '#9467bd'"}, {7, "pt 11 ps 1.5 lc rgb '#8c564b'"}};
    auto err = [&](const st::StudyRow& r) {
        // Log axes: a zero error is drawn at a floor (and the table says 0).
        const double e = binary ? 100.0 * r.err.wrong_fraction : r.err.rmse;
        return std::max(e, binary ? 1e-3 : 1e-4);
    };
    for (const auto& [k, opt] : styles) {
        Series s;
        s.title = fmt::format("PCF {}x{}", k, k);
        s.style = "linespoints";
        s.options = opt + " lw 1";
        for (const st::StudyRow& r : rows)
            if (r.pcf == k) {
                s.x.push_back(r.median_ms);
                s.y.push_back(err(r));
            }
        p.series.push_back(s);
    }
    // The front (on RMSE, the study's error measure; the binary panel marks the same rows).
    std::vector<const st::StudyRow*> fr;
    for (const st::StudyRow& r : rows)
        if (r.front) fr.push_back(&r);
    std::sort(fr.begin(), fr.end(), [](auto* a, auto* b) { return a->median_ms < b->median_ms; });
    Series f;
    f.title = "best trade-off front (RMSE)";
    f.style = "linespoints";
    f.options = "lw 2 dt 2 pt 6 ps 2.6 lc rgb '#d62728'";
    for (const st::StudyRow* r : fr) {
        f.x.push_back(r->median_ms);
        f.y.push_back(err(*r));
    }
    p.series.push_back(f);
    for (const st::StudyRow& r : rows)
        if (r.pcf == 1)
            p.extra.push_back(fmt::format("set label \"{}\" at {},{} offset -1.5,-1 font ',8'", r.resolution,
                                          r.median_ms, err(r)));
    return p;
}

}  // namespace

RASTERLAB_FIGURE(shadow_study, 8,
                 "Shadow-map error against time: maps of 256^2..4096^2 x PCF 1/3/5/7 compared with exact ray-cast "
                 "visibility (BVH) at the same points; left: wrong binary visibility, right: RMSE; time = pass 1 + "
                 "pass 2B, median CPU ms of 1 thread; the dashed line is the best-trade-off front") {
    const std::vector<int> res = {256, 512, 1024, 2048, 4096};
    const std::vector<int> pcfs = {1, 3, 5, 7};
    const int runs = 5;
    std::vector<st::StudyScene> scenes = {st::bench_scene(480, 270), st::square_scene(320, 240)};
    std::vector<st::StudyRow> all;
    std::vector<Plot> plots;
    st::Lab8ShadowMaps method(1);
    for (const st::StudyScene& s : scenes) {
        const std::vector<st::StudyRow> rows = st::run_study(s, method, res, pcfs, runs);
        plots.push_back(study_plot(rows, s.name + ": wrong binary visibility", true));
        plots.push_back(study_plot(rows, s.name + ": RMSE of visibility", false));
        all.insert(all.end(), rows.begin(), rows.end());
        ctx.notes.push_back(fmt::format("{}: {}; {} shaded px; {}", s.name, s.description, rows.front().err.shaded,
                                        method.describe()));
    }
    ctx.notes.push_back("log axes: a zero error is drawn at the floor (1e-3 % / 1e-4); the table gives 0");
    write_plots(ctx.png(), plots, 2, 2, 1600, 1200);
    std::ofstream csv(ctx.side("_table.csv"));
    csv << "scene,resolution,pcf,shaded,wrong,false_shadow,false_light,wrong_fraction,rmse,median_ms,min_ms,front\n";
    for (const st::StudyRow& r : all)
        csv << fmt::format("{},{},{},{},{},{},{},{:.6f},{:.6f},{:.3f},{:.3f},{}\n", r.scene, r.resolution, r.pcf,
                           r.err.shaded, r.err.wrong, r.err.false_shadow, r.err.false_light, r.err.wrong_fraction,
                           r.err.rmse, r.median_ms, r.min_ms, r.front ? 1 : 0);
    const std::string table = st::study_table(all);
    std::ofstream(ctx.side("_table.md")) << table;
    std::cout << table;
}

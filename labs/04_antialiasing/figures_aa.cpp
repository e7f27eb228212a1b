// Lab 4 figures, antialiasing methods (反走样 / 抗锯齿方法): the sample patterns,
// every method of the table on the scenes, the "black edge" mistake, each
// method's error against the exact coverage beside its run time (with the
// front of best trade-offs), and TAA's error as frames accumulate. They run
// the labs of the current build, so a student's figures show their own code.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "04_antialiasing/sampling.hpp"
#include "04_antialiasing/study.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/label.hpp"
#include "rasterlab/plot.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::lab4;

// The w×h window of an image whose bottom-left pixel is (x0, y0), enlarged k times (nearest).
ImageF zoom(const ImageF& in, int x0, int y0, int w, int h, int k) { return enlarge(crop(in, x0, y0, w, h), k); }

}  // namespace

RASTERLAB_FIGURE(aa_sample_patterns, 4,
                 "Sample positions in one pixel: ordered 2x2 and 4x4 (SSAA), rotated grid (RGSS) and the standard "
                 "MSAA 4x pattern; TAA's first 8 Halton(2,3) jitters") {
    std::vector<Plot> plots;
    auto plot_of = [](const std::string& title, const SamplePattern& p) {
        Plot pl;
        pl.title = title;
        pl.xrange = "[-0.5:0.5]";
        pl.yrange = "[-0.5:0.5]";
        pl.equal_axes = true;
        pl.xlabel = "x - centre (px)";
        pl.ylabel = "y - centre (px)";
        pl.extra = {"set grid xtics ytics", "set xtics 0.25", "set ytics 0.25", "unset key"};
        Series s;
        s.style = "points";
        s.options = "pt 7 ps 1.6 lc rgb '#1f77b4'";
        for (int i = 0; i < p.count; ++i) {
            s.x.push_back(static_cast<double>(p.offset[static_cast<std::size_t>(i)].x) / 256.0);
            s.y.push_back(static_cast<double>(p.offset[static_cast<std::size_t>(i)].y) / 256.0);
        }
        pl.series.push_back(s);
        return pl;
    };
    SamplePattern taa;
    taa.count = 8;
    for (int f = 0; f < 8; ++f) taa.offset[static_cast<std::size_t>(f)] = taa_jitter(f);
    plots.push_back(plot_of("ordered 2x2", ordered_grid(2)));
    plots.push_back(plot_of("ordered 4x4", ordered_grid(4)));
    plots.push_back(plot_of("rotated grid (RGSS)", rotated_grid_4()));
    plots.push_back(plot_of("MSAA 4x standard", msaa4_pattern()));
    plots.push_back(plot_of("TAA: Halton(2,3), 8 frames", taa));
    write_plots(ctx.png(), plots, 1, 5, 1800, 420);
}

RASTERLAB_FIGURE(aa_methods_gallery, 4,
                 "Every method of the table on the starburst's centre, the thin strokes and the solids' edges "
                 "(8x zoom), beside the exact area coverage") {
    std::vector<ImageF> tiles;
    int rows = 0;
    for (const AaScene& s : study_scenes(1)) {
        ++rows;
        const std::vector<DrawCall> draws = s.draws();
        const Reference ref = scene_reference(s);
        MethodRenderer<> r(0);
        // A 32x24 window: the starburst's centre, strokes, a cube corner.
        const int wx = s.name == "starburst" ? s.width / 2 - 16 : s.name == "text" ? 8 : s.width / 4 - 8;
        const int wy = s.name == "starburst" ? s.height / 2 - 12 : s.name == "text" ? 8 : s.height / 2 - 4;
        for (const Method& m : methods()) {
            RunReport report;
            tiles.push_back(zoom(r.render(m, draws, s.width, s.height, s.background, s.cull, report), wx, wy, 32, 24, 8));
        }
        tiles.push_back(zoom(ref.image, wx, wy, 32, 24, 8));
    }
    const int cols = static_cast<int>(tiles.size()) / rows;
    std::vector<std::string> columns, row_names;
    for (const Method& m : methods()) columns.push_back(std::string(m.name));
    columns.push_back("exact coverage");
    for (const AaScene& sc : study_scenes(1)) row_names.push_back(sc.name);
    write_png(ctx.png(), labelled_grid(tiles, cols, columns, row_names, 6));
    std::string order;
    for (const Method& m : methods()) order += std::string(m.name) + ", ";
    ctx.notes.push_back("columns: " + order + "exact coverage; rows: starburst, text, objects");
}

RASTERLAB_FIGURE(aa_black_edge, 4,
                 "The black edge: two triangles of one colour sharing a diagonal. Blending each triangle's coverage "
                 "fraction leaves a dark seam (left); a colour per sample and one resolve do not (right)") {
    const int w = 24, h = 24;
    const lab3::FixedVec2 a{3 * 256 + 77, 3 * 256 + 77}, b{21 * 256 - 77, 3 * 256 + 77}, c{21 * 256 - 77, 21 * 256 - 77},
        d{3 * 256 + 77, 21 * 256 - 77};
    const std::array<std::array<lab3::FixedVec2, 3>, 2> tris{{{a, b, c}, {a, c, d}}};
    const glm::vec4 colour{1.0f, 0.8f, 0.2f, 1.0f}, bg{0.02f, 0.02f, 0.05f, 1.0f};
    // The mistake: per triangle, pixel = lerp(pixel, colour, covered samples / 4).
    ImageF wrong(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < 4; ++k) wrong.at(x, y, k) = bg[k];
    const SamplePattern p = msaa4_pattern();
    for (const auto& t : tris) {
        lab3::TriangleSetup s;
        if (!lab3::setup_triangle(t, CullMode::none, s)) continue;
        std::vector<int> n(static_cast<std::size_t>(w) * h, 0);
        CoverageMask m;
        for (int k = 0; k < 4; ++k) {
            cover_sample(s, p.offset[static_cast<std::size_t>(k)], {0, 0, w, h}, m);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) n[static_cast<std::size_t>(y) * w + x] += m.covered(x, y);
        }
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int k = 0; k < 3; ++k)
                    wrong.at(x, y, k) += n[static_cast<std::size_t>(y) * w + x] / 4.0f * (colour[k] - wrong.at(x, y, k));
    }
    // The right way: the sample renderer (colour per sample, resolve per pixel).
    AaScene::Part part;
    part.mvp = pixel_to_clip(w, h);
    part.color = colour;
    for (const auto& t : tris) {
        for (const auto& v : t) {
            part.indices.push_back(static_cast<std::uint32_t>(part.positions.size()));
            part.positions.push_back({static_cast<float>(v.x) / 256.0f, static_cast<float>(v.y) / 256.0f, 0.0f});
        }
    }
    const std::vector<DrawCall> draws = {{part.positions, part.indices, part.mvp, part.color}};
    MethodRenderer<> r(1);
    RunReport report;
    const ImageF right = r.render(find_method("msaa4"), draws, w, h, bg, CullMode::none, report);
    write_png(ctx.png(), labelled_row({zoom(wrong, 0, 0, w, h, 12), zoom(right, 0, 0, w, h, 12)},
                                      {"blend coverage per triangle (seam)", "colour per sample + resolve"}, 8));
    ctx.notes.push_back(fmt::format("on the diagonal, pixel (12, 12): mistake R = {:.3f}, resolve R = {:.3f} (colour {:.3f})",
                                    wrong.at(12, 12, 0), right.at(12, 12, 0), colour.r));
}

RASTERLAB_FIGURE(aa_error_vs_time, 4,
                 "Each method's RMSE against the exact area coverage beside its median run time (CPU time, 1 thread), "
                 "per scene (2x the tests' sizes); the line joins the front of best trade-offs") {
    std::vector<Method> ms(methods().begin(), methods().end());
    for (int n : {1, 2, 4, 16, 32}) ms.push_back(taa_frames(n));
    const std::vector<StudyRow> rows = run_study(study_scenes(2), ms, 1, 9);  // one thread: less noise
    std::vector<Plot> plots;
    // Point labels placed so that none overlaps another label, a point or the key
    // (ssaa4, ssaa-rgss4 and msaa4 nearly coincide): the axes' decades and the
    // margins are fixed here, so that the label placer knows where each point
    // lands. 1800x600 in 3 columns: plots 600 px wide; margins in characters of
    // the 11-pt font (9 x 17 px), so the plot area is 600 - 13*9 by 600 - 6*17 px.
    const double area_w = 600 - 13 * 9, area_h = 600 - 6 * 17;
    for (const char* scene : {"starburst", "text", "objects"}) {
        Plot pl;
        pl.title = scene;
        pl.xlabel = "median CPU time per picture (ms, 1 thread)";
        pl.ylabel = "RMSE vs exact coverage";
        pl.logx = pl.logy = true;
        Series all{"methods", {}, {}, "points", "pt 7 ps 1.3 lc rgb '#1f77b4'"};
        Series front{"best trade-offs", {}, {}, "linespoints", "pt 6 ps 2.2 lw 2 lc rgb '#d62728'"};
        std::vector<std::pair<double, double>> f;
        std::vector<std::string> names;
        for (const StudyRow& r : rows) {
            if (r.scene != scene) continue;
            all.x.push_back(r.median_ms);
            all.y.push_back(r.rmse);
            names.push_back(std::string(r.method));
            if (r.front) f.emplace_back(r.median_ms, r.rmse);
        }
        std::sort(f.begin(), f.end());
        for (const auto& [x, y] : f) {
            front.x.push_back(x);
            front.y.push_back(y);
        }
        const auto [x_lo, x_hi] = std::minmax_element(all.x.begin(), all.x.end());
        const auto [y_lo, y_hi] = std::minmax_element(all.y.begin(), all.y.end());
        const AxisBox axes{std::pow(10.0, std::floor(std::log10(*x_lo))), std::pow(10.0, std::ceil(std::log10(*x_hi))),
                           std::pow(10.0, std::floor(std::log10(*y_lo))), std::pow(10.0, std::ceil(std::log10(*y_hi))),
                           true, true};
        pl.xrange = fmt::format("[{:g}:{:g}]", axes.x0, axes.x1);
        pl.yrange = fmt::format("[{:g}:{:g}]", axes.y0, axes.y1);
        pl.extra = {"set key bottom left", "set grid", "set lmargin 10", "set rmargin 3", "set tmargin 2.5",
                    "set bmargin 3.5"};
        // The key's box, bottom left, is kept clear too.
        for (const std::string& c : placed_point_labels(all.x, all.y, names, axes, area_w, area_h, {{0.0, 0.0, 0.40, 0.13}},
                                                         8.0, 16.0, ",10"))
            pl.extra.push_back(c);
        pl.series = {all, front};
        plots.push_back(pl);
    }
    write_plots(ctx.png(), plots, 1, 3, 1800, 600);
    // The table of docs/labs/appendix/04-antialiasing-studies.md, beside the picture.
    const std::string table = study_table(rows);
    if (std::FILE* out = std::fopen(ctx.side("_table.md").c_str(), "w")) {
        std::fputs(table.c_str(), out);
        std::fclose(out);
    } else {
        throw InputError(ctx.side("_table.md").string(), "cannot write");
    }
    ctx.notes.push_back(fmt::format("{} methods x scenes timed (1 thread, median of 9); table in {}", rows.size(),
                                    ctx.side("_table.md").filename().string()));
}

RASTERLAB_FIGURE(aa_taa_convergence, 4,
                 "TAA on a static scene: RMSE against the exact coverage after 1, 2, 4, 8, 16 and 32 jittered frames; "
                 "the dashed lines are SSAA 2x2 and 4x4") {
    Plot pl;
    pl.title = "TAA history (running mean, Halton(2,3) jitter)";
    pl.xlabel = "frames accumulated";
    pl.ylabel = "RMSE vs exact coverage";
    pl.logx = pl.logy = true;
    pl.xrange = "[0.9:36]";
    pl.extra = {"set key top right", "set grid", "set xtics ('1' 1, '2' 2, '4' 4, '8' 8, '16' 16, '32' 32)"};
    const char* colours[] = {"#1f77b4", "#2ca02c", "#ff7f0e"};
    const int points[] = {7, 5, 9};
    int k = 0;
    for (const AaScene& s : study_scenes(1)) {
        const Reference ref = scene_reference(s);
        const std::vector<DrawCall> draws = s.draws();
        MethodRenderer<> r(0);
        Series taa{s.name + ": TAA", {}, {}, "linespoints", fmt::format("pt {} ps 1.4 lw 2 lc rgb '{}'", points[k], colours[k])};
        std::string note = s.name + ":";
        for (int n : {1, 2, 4, 8, 16, 32}) {
            RunReport report;
            const double e = error_against(r.render(taa_frames(n), draws, s.width, s.height, s.background, s.cull, report), ref.image).rmse;
            taa.x.push_back(n);
            taa.y.push_back(e);
            note += fmt::format(" {}:{:.4f}", n, e);
        }
        ctx.notes.push_back(note);
        pl.series.push_back(taa);
        for (const char* m : {"ssaa4", "ssaa16"}) {
            RunReport report;
            const double e = error_against(r.render(find_method(m), draws, s.width, s.height, s.background, s.cull, report), ref.image).rmse;
            pl.series.push_back({fmt::format("{}: {}", s.name, m), {1, 32}, {e, e}, "lines",
                                 fmt::format("dt 2 lc rgb '{}'", colours[k])});
        }
        ++k;
    }
    write_plot(ctx.png(), pl);
}

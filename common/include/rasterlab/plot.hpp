#pragma once
// Plots through gnuplot (Debian's gnuplot-nox, pngcairo terminal). The C++ side
// writes the data as CSV next to the picture and a .gp script that reads it, so a
// figure can be re-plotted or restyled without re-running the computation.
// Axes are never drawn by hand.
#include <filesystem>
#include <string>
#include <vector>

namespace rasterlab {

struct Series {
    std::string title;
    std::vector<double> x, y;
    // gnuplot style: "lines", "points", "linespoints", "steps", "impulses".
    std::string style = "lines";
    // Extra gnuplot style words, e.g. "lw 2", "dt 2", "pt 7 ps 1.5", "lc rgb '#d62728'".
    std::string options;
};

struct Plot {
    std::string title, xlabel, ylabel;
    bool logx = false, logy = false;
    bool equal_axes = false;  // `set size ratio -1`: one unit is the same length on both axes
    // Optional axis ranges; empty = gnuplot's autoscale. E.g. "[-2:2]".
    std::string xrange, yrange;
    std::vector<Series> series;
    // Raw gnuplot commands added before `plot` (labels, arrows, key position).
    std::vector<std::string> extra;
    int width = 900, height = 600;
};

// Writes `png`, plus png with extension .csv (all series, blank-line separated
// blocks with a "# title" header) and .gp (the script). Throws rasterlab::Error
// naming the file when gnuplot is missing or fails.
void write_plot(const std::filesystem::path& png, const Plot& plot);

// Several plots side by side (`set multiplot layout rows, cols`) in one PNG.
void write_plots(const std::filesystem::path& png, const std::vector<Plot>& plots, int rows, int cols,
                 int width = 1400, int height = 600);

}  // namespace rasterlab

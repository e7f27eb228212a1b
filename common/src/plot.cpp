#include "rasterlab/plot.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include <sys/wait.h>

#include "rasterlab/error.hpp"

namespace rasterlab {
namespace {

std::string quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

// Writes every series of every plot as its own CSV block; returns the block index
// of the first series of each plot.
std::vector<int> write_csv(const std::filesystem::path& csv, const std::vector<Plot>& plots) {
    std::ofstream f(csv);
    if (!f) throw InputError(csv.string(), "cannot write the plot's data");
    std::vector<int> first;
    int block = 0;
    for (const Plot& p : plots) {
        first.push_back(block);
        for (const Series& s : p.series) {
            if (s.x.size() != s.y.size())
                throw Error(fmt::format("{}: series '{}' has {} x values but {} y values", csv.string(),
                                        s.title, s.x.size(), s.y.size()));
            f << "# " << s.title << "\n";
            for (std::size_t i = 0; i < s.x.size(); ++i) {
                // gnuplot reads "NaN" as a gap: used to break polylines.
                if (std::isfinite(s.x[i]) && std::isfinite(s.y[i]))
                    f << fmt::format("{:.17g},{:.17g}\n", s.x[i], s.y[i]);
                else
                    f << "\n";
            }
            f << "\n\n";  // two blank lines: a new gnuplot `index`
            ++block;
        }
    }
    if (!f) throw InputError(csv.string(), "write failed");
    return first;
}

void write_one(std::ostream& gp, const Plot& p, const std::string& csv_name, int first_block) {
    gp << "reset session\n";
    gp << "set datafile separator ','\n";
    gp << "set grid lc rgb '#dddddd'\nset key top left box opaque\n";
    if (!p.title.empty()) gp << "set title " << quote(p.title) << "\n";
    if (!p.xlabel.empty()) gp << "set xlabel " << quote(p.xlabel) << "\n";
    if (!p.ylabel.empty()) gp << "set ylabel " << quote(p.ylabel) << "\n";
    if (p.logx) gp << "set logscale x\nset format x '10^{%L}'\n";
    if (p.logy) gp << "set logscale y\nset format y '10^{%L}'\n";
    if (p.equal_axes) gp << "set size ratio -1\n";
    if (!p.xrange.empty()) gp << "set xrange " << p.xrange << "\n";
    if (!p.yrange.empty()) gp << "set yrange " << p.yrange << "\n";
    for (const std::string& e : p.extra) gp << e << "\n";
    if (p.series.empty()) {
        gp << "set key off\nplot [0:1] [0:1] NaN notitle\n";
        return;
    }
    gp << "plot ";
    for (std::size_t i = 0; i < p.series.size(); ++i) {
        const Series& s = p.series[i];
        gp << (i ? ", \\\n     " : "") << quote(csv_name) << " index " << first_block + i
           << " using 1:2 with " << s.style << (s.options.empty() ? "" : " " + s.options) << " title "
           << quote(s.title);
    }
    gp << "\n";
}

void run_gnuplot(const std::filesystem::path& png, const std::vector<Plot>& plots, int rows, int cols,
                 int width, int height) {
    std::filesystem::path csv = png, gpfile = png;
    csv.replace_extension(".csv");
    gpfile.replace_extension(".gp");
    std::vector<int> first = write_csv(csv, plots);
    {
        std::ofstream gp(gpfile);
        if (!gp) throw InputError(gpfile.string(), "cannot write the gnuplot script");
        gp << "# Re-plot with: cd " << png.parent_path().string() << " && gnuplot "
           << gpfile.filename().string() << "\n";
        gp << "set terminal pngcairo size " << width << "," << height
           << " enhanced font 'DejaVu Sans,11' background rgb 'white'\n";
        gp << "set output " << quote(png.filename().string()) << "\n";
        bool multi = plots.size() > 1;
        if (multi) gp << "set multiplot layout " << rows << "," << cols << "\n";
        for (std::size_t i = 0; i < plots.size(); ++i)
            write_one(gp, plots[i], csv.filename().string(), first[i]);
        if (multi) gp << "unset multiplot\n";
        gp << "set output\n";
    }
    std::error_code ec;
    std::filesystem::remove(png, ec);  // so that "the PNG exists" below means gnuplot wrote it
    // Run in the picture's folder so the script stays relocatable.
    std::string cmd = fmt::format("cd {} && gnuplot {} 2>&1", quote(png.parent_path().string()),
                                  quote(gpfile.filename().string()));
    FILE* pipe = popen(cmd.c_str(), "r");
    if (!pipe) throw Error(png.string() + ": cannot start gnuplot");
    std::string output;
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe)) output += buf;
    int status = pclose(pipe);
    if (status != 0 || !std::filesystem::exists(png)) {
        if (output.find("not found") != std::string::npos || WEXITSTATUS(status) == 127)
            throw Error(png.string() + ": gnuplot is not installed (Debian package gnuplot-nox)");
        throw Error(png.string() + ": gnuplot failed: " + output.substr(0, 400));
    }
}

}  // namespace

void write_plot(const std::filesystem::path& png, const Plot& plot) {
    run_gnuplot(png, {plot}, 1, 1, plot.width, plot.height);
}

void write_plots(const std::filesystem::path& png, const std::vector<Plot>& plots, int rows, int cols,
                 int width, int height) {
    if (plots.empty()) throw Error(png.string() + ": no plots to draw");
    run_gnuplot(png, plots, rows, cols, width, height);
}

}  // namespace rasterlab

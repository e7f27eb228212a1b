// The figure registry and the gnuplot wrapper (common/).
#include "support/catch.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "rasterlab/error.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/plot.hpp"
#include "support/support.hpp"

using namespace rasterlab;
namespace fs = std::filesystem;

namespace {
void draw_nothing(FigureContext&) {}
}  // namespace

TEST_CASE("common.figures.registry_sorted_and_unique", "[common]") {
    register_figure("zz_test_figure", 9, "a test figure", &draw_nothing);
    register_figure("aa_test_figure", 9, "another", &draw_nothing);
    std::vector<Figure> all = registered_figures();
    auto za = std::find_if(all.begin(), all.end(), [](const Figure& f) { return f.name == "zz_test_figure"; });
    auto aa = std::find_if(all.begin(), all.end(), [](const Figure& f) { return f.name == "aa_test_figure"; });
    REQUIRE(za != all.end());
    REQUIRE(aa != all.end());
    CHECK(aa < za);  // same lab: by name
    CHECK(za->caption == "a test figure");
    CHECK_THROWS_AS(register_figure("zz_test_figure", 9, "twice", &draw_nothing), std::logic_error);
}

TEST_CASE("common.plot.writes_png_csv_and_script", "[common]") {
    fs::path dir = scratch_dir("plot");
    fs::path png = dir / "sine.png";
    Plot p;
    p.title = "test";
    Series s{"y = 2x", {0, 1, 2}, {0, 2, 4}, "linespoints", ""};
    p.series.push_back(s);
    write_plot(png, p);
    REQUIRE(fs::exists(png));
    // A PNG starts with the 8-byte signature.
    std::ifstream f(png, std::ios::binary);
    char sig[8] = {};
    f.read(sig, 8);
    CHECK(std::string(sig + 1, 3) == "PNG");
    // The data is kept beside the picture, full precision.
    std::ifstream csv(dir / "sine.csv");
    std::stringstream text;
    text << csv.rdbuf();
    CHECK(text.str().find("# y = 2x\n0,0\n1,2\n2,4\n") != std::string::npos);
    CHECK(fs::exists(dir / "sine.gp"));
}

TEST_CASE("common.plot.mismatched_series_is_an_error", "[common]") {
    Plot p;
    p.series.push_back(Series{"bad", {0, 1}, {0}, "lines", ""});
    CHECK_THROWS_AS(write_plot(scratch_dir("plot") / "bad.png", p), Error);
}

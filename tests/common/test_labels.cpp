// Labels drawn into figure pictures (common/src/label.cpp): strips above panels,
// grids with headers, the size rule and the point-label placer for gnuplot.
#include "support/catch.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rasterlab/color.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/label.hpp"

using namespace rasterlab;

namespace {

// A panel whose every pixel is distinct, so "unchanged" means something.
ImageF label_ramp(int w, int h, int channels) {
    ImageF img(w, h, channels);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < channels; ++c) img.at(x, y, c) = 0.2f + 0.6f * (x + w * y + c) / (w * h * channels + 1.0f);
    return img;
}

struct LabelCounts {
    long ink = 0, paper = 0, edge = 0;  // dark (< 0.05), exactly 1, in between
};
// The strip is rows [y0, y1) of channel 0.
LabelCounts label_count(const ImageF& img, int y0, int y1) {
    LabelCounts n;
    for (int y = y0; y < y1; ++y)
        for (int x = 0; x < img.width(); ++x) {
            const float v = img.at(x, y, 0);
            if (v < 0.05f) ++n.ink;
            else if (v == 1.0f) ++n.paper;
            else ++n.edge;
        }
    return n;
}

}  // namespace

TEST_CASE("common.labels.size_rule", "[common]") {
    CHECK(label_cap_px(1920) == kSlideCapPx);  // shown 1:1 on the slide
    CHECK(label_cap_px(3840) == 2 * kSlideCapPx);
    CHECK(label_cap_px(1172) == 13);  // frequency_grid: 22 * 1172 / 1920 = 13.4
    CHECK(label_cap_px(400) == kMinCapPx);
}

TEST_CASE("common.labels.panel_taller_by_strip_pixels_unchanged", "[common]") {
    for (int channels : {1, 3, 4}) {
        const ImageF panel = label_ramp(200, 50, channels);
        const LabelStyle style{16, false};
        const ImageF out = labelled(panel, "bilinear", style);
        const int strip = label_strip_height(16, 1);
        REQUIRE(out.width() == panel.width());
        REQUIRE(out.height() == panel.height() + strip);
        REQUIRE(out.channels() == channels);
        // Row 0 is the bottom: the panel keeps rows 0..h-1, bit for bit.
        for (int y = 0; y < panel.height(); ++y)
            for (int x = 0; x < panel.width(); ++x)
                for (int c = 0; c < channels; ++c) REQUIRE(out.at(x, y, c) == panel.at(x, y, c));
        // The strip above: black ink on white paper, antialiased edges, opaque.
        const LabelCounts n = label_count(out, panel.height(), out.height());
        CHECK(n.ink > 50);
        CHECK(n.edge > 20);
        CHECK(n.paper > n.ink + n.edge);  // mostly paper
        if (channels == 4)
            for (int y = panel.height(); y < out.height(); ++y)
                for (int x = 0; x < out.width(); ++x) REQUIRE(out.at(x, y, 3) == 1.0f);
        // The text is centred: paper on both sides of the strip.
        for (int y = panel.height(); y < out.height(); ++y) {
            CHECK(out.at(0, y, 0) == 1.0f);
            CHECK(out.at(out.width() - 1, y, 0) == 1.0f);
        }
    }
}

TEST_CASE("common.labels.ink_inside_the_strip_only", "[common]") {
    const ImageF strip = label_strip("Gouraud 16x8", 300, 3, LabelStyle{20, false});
    CHECK(strip.height() == label_strip_height(20, 1));
    // The top and bottom rows are paper (the padding): descenders stay inside.
    for (int x = 0; x < strip.width(); ++x) {
        CHECK(strip.at(x, 0, 0) == 1.0f);
        CHECK(strip.at(x, strip.height() - 1, 0) == 1.0f);
    }
    // All colour channels alike: black and white and greys between.
    for (int y = 0; y < strip.height(); ++y)
        for (int x = 0; x < strip.width(); ++x) {
            REQUIRE(strip.at(x, y, 1) == strip.at(x, y, 0));
            REQUIRE(strip.at(x, y, 2) == strip.at(x, y, 0));
        }
}

TEST_CASE("common.labels.display_values_vs_linear_edges", "[common]") {
    // The same coverage; linear pictures store the decoded display value, so
    // that write_png's sRGB encoding gives back the display value.
    const ImageF lin = label_strip("msaa4", 120, 1, LabelStyle{14, false});
    const ImageF disp = label_strip("msaa4", 120, 1, LabelStyle{14, true});
    REQUIRE(lin.height() == disp.height());
    long edges = 0;
    for (std::size_t i = 0; i < lin.size(); ++i) {
        REQUIRE(lin.data()[i] == Approx(srgb_to_linear(disp.data()[i])).margin(1e-6));
        edges += disp.data()[i] > 0.0f && disp.data()[i] < 1.0f;
    }
    CHECK(edges > 0);
}

TEST_CASE("common.labels.too_wide_shrinks_then_wraps_then_clips", "[common]") {
    // Fits: the size asked for.
    const TextLayout a = layout_label("nearest", 400, 20);
    CHECK(a.cap_px == 20);
    REQUIRE(a.lines.size() == 1);
    CHECK_FALSE(a.clipped);
    // A little too wide at 20 px: shrinks, still one line.
    const TextLayout full = layout_label("trilinear mipmap", 4000, 20);
    REQUIRE(full.cap_px == 20);
    const TextLayout b = layout_label("trilinear mipmap", 190, 20);
    CHECK(b.cap_px < 20);
    CHECK(b.cap_px >= kMinShrunkCapPx);
    CHECK(b.lines.size() == 1);
    // Far too wide: the smallest size, wrapped at spaces, each line fits.
    const TextLayout c = layout_label("4x MSAA, depth per sample", 90, 20);
    CHECK(c.cap_px == kMinShrunkCapPx);
    CHECK(c.lines.size() >= 2);
    CHECK_FALSE(c.clipped);
    std::string joined;
    for (const std::string& l : c.lines) joined += (joined.empty() ? "" : " ") + l;
    CHECK(joined == "4x MSAA, depth per sample");
    // The strip grows by whole lines and keeps the panel's width.
    const ImageF strip = label_strip("4x MSAA, depth per sample", 90, 3, LabelStyle{20, false});
    CHECK(strip.width() == 90);
    CHECK(strip.height() == label_strip_height(kMinShrunkCapPx, static_cast<int>(c.lines.size())));
    // One word wider than the strip at the smallest size: clipped, left-aligned.
    const TextLayout d = layout_label("supercalifragilistic", 40, 20);
    CHECK(d.clipped);
    CHECK(d.lines.size() == 1);
    const ImageF clipped = label_strip("supercalifragilistic", 40, 1, LabelStyle{20, false});
    CHECK(clipped.width() == 40);
    CHECK(label_count(clipped, 0, clipped.height()).ink > 0);
}

TEST_CASE("common.labels.ascii_only", "[common]") {
    CHECK_THROWS_AS(layout_label("10\xe2\x81\xb4", 200, 14), std::invalid_argument);  // "10⁴"
    CHECK_THROWS_AS(label_strip("8\xc3\x97" "4", 200, 3, LabelStyle{}), std::invalid_argument);
    CHECK_NOTHROW(layout_label("p = 10^4, 8x4", 200, 14));
}

TEST_CASE("common.labels.row_shares_one_size_and_height", "[common]") {
    const std::vector<ImageF> panels{label_ramp(160, 40, 3), label_ramp(60, 40, 3), label_ramp(160, 30, 4)};
    const std::vector<std::string> labels{"nearest", "a much longer label", "ref"};
    const std::vector<ImageF> out = labelled_panels(panels, labels, 380);
    REQUIRE(out.size() == 3);
    const int strip0 = out[0].height() - panels[0].height();
    for (std::size_t i = 0; i < 3; ++i) {
        CHECK(out[i].width() == panels[i].width());
        CHECK(out[i].height() - panels[i].height() == strip0);
        CHECK(out[i].channels() == panels[i].channels());
    }
    CHECK_THROWS_AS(labelled_panels(panels, {"one"}, 380), std::invalid_argument);
    // labelled_row: hstack of them, bottoms aligned.
    const ImageF row = labelled_row(panels, labels, 6);
    CHECK(row.width() == 160 + 6 + 60 + 6 + 160);
    CHECK(row.height() == 40 + strip0);
    CHECK(row.at(0, 0, 0) == panels[0].at(0, 0, 0));
    CHECK(row.at(166, 0, 1) == panels[1].at(0, 0, 1));
}

TEST_CASE("common.labels.grid_headers_and_cells", "[common]") {
    // 2 rows x 3 columns, each cell one flat colour (top row first).
    std::vector<ImageF> cells;
    for (int i = 0; i < 6; ++i) cells.push_back(ImageF(90, 40, 3, 0.1f * (i + 1)));
    const ImageF g = labelled_grid(cells, 3, {"8x4", "16x8", "exact"}, {"flat", "Phong"}, 4);
    REQUIRE(g.channels() == 4);
    const int body_w = 3 * 90 + 2 * 4, body_h = 2 * 40 + 4;
    const int head_w = g.width() - body_w - 4;
    CHECK(head_w > 0);
    const int head_h = g.height() - body_h;
    CHECK(head_h == label_strip_height(label_cap_px(body_w), 1));
    // Bottom row (row 1): cells 3, 4, 5 from the left; top row: 0, 1, 2.
    const int x0 = head_w + 4;
    for (int c = 0; c < 3; ++c) {
        CHECK(g.at(x0 + c * 94 + 45, 20, 0) == Approx(0.1f * (4 + c)));
        CHECK(g.at(x0 + c * 94 + 45, 44 + 20, 0) == Approx(0.1f * (1 + c)));
        CHECK(g.at(x0 + c * 94 + 45, 20, 3) == 1.0f);
    }
    // Ink in the column header strip and in the row-header column, none in the gaps.
    CHECK(label_count(g, body_h, g.height()).ink > 0);
    long row_head_ink = 0;
    for (int y = 0; y < body_h; ++y)
        for (int x = 0; x < head_w; ++x) row_head_ink += g.at(x, y, 0) < 0.05f;
    CHECK(row_head_ink > 0);
    for (int y = 0; y < body_h; ++y) CHECK(g.at(x0 + 92, y, 0) == 1.0f);  // the gap between columns 0 and 1
    CHECK_THROWS_AS(labelled_grid(cells, 3, {"a", "b"}, {}, 4), std::invalid_argument);
    CHECK_THROWS_AS(labelled_grid(cells, 3, {}, {"one row"}, 4), std::invalid_argument);
}

TEST_CASE("common.labels.point_labels_do_not_overlap", "[common]") {
    // Three methods at (nearly) the same place, as ssaa4, ssaa-rgss4 and msaa4 in
    // aa_error_vs_time, and one far away.
    const std::vector<double> x{0.787, 0.802, 0.788, 5.0}, y{0.0272, 0.0288, 0.0289, 0.01};
    const std::vector<std::string> names{"ssaa4", "ssaa-rgss4", "msaa4", "ssaa16"};
    const AxisBox axes{0.1, 10, 1e-3, 1e-1, true, true};
    const double W = 480, H = 500, cw = 7.5, ch = 15;
    const std::vector<std::string> cmds = placed_point_labels(x, y, names, axes, W, H, {}, cw, ch);
    struct Box {
        double x0, y0, x1, y1;
    };
    std::vector<Box> boxes;
    for (const std::string& c : cmds) {
        if (c.rfind("set arrow", 0) == 0) continue;  // a leader line
        REQUIRE(c.rfind("set label '", 0) == 0);
        const std::string name = c.substr(11, c.find('\'', 11) - 11);
        double gx = 0, gy = 0;
        REQUIRE(std::sscanf(c.c_str() + c.find(" at graph ") + 10, "%lf,%lf", &gx, &gy) == 2);
        const double w = static_cast<double>(name.size()) * cw;
        boxes.push_back({gx * W, gy * H - ch / 2, gx * W + w, gy * H + ch / 2});
        CHECK(gx >= 0.0);
        CHECK(gx * W + w <= W + 1e-6);
        // Near its own point: within a few lines of it.
        const std::size_t k = static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
        REQUIRE(k < names.size());
        const double px = (std::log10(x[k]) + 1) / 2 * W, py = (std::log10(y[k]) + 3) / 2 * H;
        const double dx = std::max({boxes.back().x0 - px, px - boxes.back().x1, 0.0});
        const double dy = std::max({boxes.back().y0 - py, py - boxes.back().y1, 0.0});
        CHECK(std::hypot(dx, dy) < 6 * ch);
        // Clear of every other point's marker.
        for (std::size_t j = 0; j < x.size(); ++j) {
            if (j == k) continue;
            const double qx = (std::log10(x[j]) + 1) / 2 * W, qy = (std::log10(y[j]) + 3) / 2 * H;
            const bool inside = qx > boxes.back().x0 && qx < boxes.back().x1 && qy > boxes.back().y0 && qy < boxes.back().y1;
            CHECK_FALSE(inside);
        }
    }
    REQUIRE(boxes.size() == 4);
    for (std::size_t i = 0; i < boxes.size(); ++i)
        for (std::size_t j = i + 1; j < boxes.size(); ++j) {
            const bool apart = boxes[i].x1 <= boxes[j].x0 || boxes[j].x1 <= boxes[i].x0 ||
                               boxes[i].y1 <= boxes[j].y0 || boxes[j].y1 <= boxes[i].y0;
            CHECK(apart);
        }
}

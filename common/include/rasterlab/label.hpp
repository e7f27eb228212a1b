#pragma once
// Labels drawn into a figure's pictures, so that a figure stands alone on a slide
// (the gallery's caption does not travel with the PNG).
//
// A label is a strip of black text on white above a panel; a grid gets column
// headers above and row headers on its left. The text is OpenCV's Hershey
// duplex font, antialiased (drawn in label.cpp; no OpenCV in this header).
//
// The size rule. A figure on a slide is shown scaled to fit 1920 px across, so
// a figure W px wide is magnified by 1920 / W. Text there should have capitals
// at least kSlideCapPx = 22 px tall, so the capital height in the image is
//     cap = max(kMinCapPx, round(22 * W / 1920))
// (label_cap_px): 13 px for a 1172-px-wide figure, 22 px at 1920 px. Small
// figures keep kMinCapPx = 12 px, legible at 1:1 too.
//
// Text wider than its strip (the panel width minus half a capital of padding on
// each side): the size shrinks to fit, down to kMinShrunkCapPx = 9 px; if it
// still does not fit, it wraps at spaces onto more lines; a single word wider
// than the strip even then is drawn from the strip's left edge and clipped at
// its right edge. A row of panels shares one size (the smallest any label needs)
// and one strip height (the most lines any label needs).
//
// Colour. The text is pure black on pure white, the same in linear light and
// sRGB; the antialiased edge is converted so that it looks the same after
// write_png's sRGB encoding (LabelStyle::display_values for pictures written with
// Encoding::linear, whose values are display values already). The strip is
// opaque (alpha 1) and has the panel's channel count; 1-channel panels get
// grey strips.
#include <string>
#include <vector>

#include "rasterlab/image.hpp"

namespace rasterlab {

inline constexpr int kSlideCapPx = 22;
inline constexpr int kMinCapPx = 12;
inline constexpr int kMinShrunkCapPx = 9;

// The capital height for labels in a figure `figure_width` px wide (the rule above).
int label_cap_px(int figure_width);

struct LabelStyle {
    int cap_px = kMinCapPx;       // height of a capital letter in image pixels
    bool display_values = false;  // the picture holds display values (Encoding::linear), not linear light
};

// How a text is set in a strip `width` px wide (the rule above). Printable
// ASCII only, and '\n' for a line break the figure wants: other characters
// throw std::invalid_argument (the Hershey fonts have none).
struct TextLayout {
    int cap_px = 0;                  // the size used (<= the requested one)
    std::vector<std::string> lines;  // the text, wrapped
    bool clipped = false;            // some line is wider than the strip even so
};
TextLayout layout_label(const std::string& text, int width, int cap_px);

// The strip's height for `lines` lines of capitals `cap_px` tall.
int label_strip_height(int cap_px, int lines);

// A strip `width` px wide holding `text` centred (black on white), `channels`
// channels; `lines` > 0 makes it that many lines tall (for equal strips in a row).
ImageF label_strip(const std::string& text, int width, int channels, const LabelStyle& style, int lines = 0);

// The panel with a label strip above it: taller by the strip, the panel's pixels unchanged.
ImageF labelled(const ImageF& panel, const std::string& text, const LabelStyle& style);
// The same with the size rule for a figure as wide as the panel.
ImageF labelled(const ImageF& panel, const std::string& text);

// Each panel labelled with one shared size and strip height (see above);
// `figure_width` picks the size (label_cap_px). labels.size() must be panels.size().
std::vector<ImageF> labelled_panels(const std::vector<ImageF>& panels, const std::vector<std::string>& labels,
                                    int figure_width, bool display_values = false);

// hstack of labelled_panels: the usual "left to right" figure with each panel named.
ImageF labelled_row(const std::vector<ImageF>& panels, const std::vector<std::string>& labels, int gap = 6);

// A grid of panels, `cols` per row, row-major with the TOP row first, `gap` px of
// white between cells; column headers above (col_labels, one per column, or
// empty) and row headers on the left (row_labels, one per row, or empty), with
// the size rule for the whole grid's width. RGBA.
ImageF labelled_grid(const std::vector<ImageF>& cells, int cols, const std::vector<std::string>& col_labels,
                     const std::vector<std::string>& row_labels, int gap = 6, bool display_values = false);

// Point labels for a gnuplot scatter that do not overlap one another or the
// points: `x`, `y` are data values on axes spanning [x0, x1] x [y0, y1] (log10
// when `logx`/`logy`, as the plot's range must then be set), drawn in a plot area
// about `area_w` x `area_h` px with text about `char_w` x `char_h` px per
// character. Returns gnuplot commands: one `set label` per point at its chosen
// place (beside the point when it fits, further out with a thin leader line when
// neighbours crowd it). `keep_clear` lists areas (in graph fractions: x0, y0,
// x1, y1) no label may cover, e.g. the key.
struct AxisBox {
    double x0, x1, y0, y1;
    bool logx = false, logy = false;
};
struct GraphRect {
    double x0, y0, x1, y1;
};
std::vector<std::string> placed_point_labels(const std::vector<double>& x, const std::vector<double>& y,
                                             const std::vector<std::string>& names, const AxisBox& axes,
                                             double area_w, double area_h, const std::vector<GraphRect>& keep_clear = {},
                                             double char_w = 7.5, double char_h = 15.0,
                                             const std::string& font = ",10");

}  // namespace rasterlab

#include "rasterlab/label.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "rasterlab/color.hpp"
#include "rasterlab/figures.hpp"

namespace rasterlab {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_DUPLEX;

void check_ascii(const std::string& text) {
    for (unsigned char c : text)
        if (c < 0x20 || c > 0x7e)
            throw std::invalid_argument("label '" + text + "': only printable ASCII can be drawn (Hershey fonts)");
}

double font_scale(int cap_px) {
    static const int unit = [] {
        int base = 0;
        return cv::getTextSize("H", kFont, 1.0, 1, &base).height;
    }();
    return static_cast<double>(cap_px) / unit;
}
// Strokes about a tenth of a capital wide: bold enough to read when shrunk on a slide.
int thickness(int cap_px) { return std::max(1, static_cast<int>(std::lround(cap_px / 10.0))); }
int text_width(const std::string& s, int cap_px) {
    int base = 0;
    return cv::getTextSize(s, kFont, font_scale(cap_px), thickness(cap_px), &base).width;
}
int pad_px(int cap_px) { return std::max(2, cap_px / 2); }
int line_px(int cap_px) { return static_cast<int>(std::lround(1.6 * cap_px)); }
int vpad_px(int cap_px) { return std::max(3, static_cast<int>(std::lround(0.45 * cap_px))); }

std::vector<std::string> words_of(const std::string& text) {
    std::vector<std::string> w;
    std::string cur;
    for (char c : text) {
        if (c == ' ') {
            if (!cur.empty()) w.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) w.push_back(cur);
    return w;
}

// Text lines drawn into an 8-bit coverage mask (row 0 = top), the block
// centred vertically in `height` and each line centred horizontally in
// [x0, x0 + width) (from x0 + pad when it is too wide: clipped on the right).
void draw_lines(cv::Mat& mask, const std::vector<std::string>& lines, int cap_px, int x0, int width, int top,
                int height) {
    const int n = static_cast<int>(lines.size());
    const int block = n * line_px(cap_px);
    const int y0 = top + (height - block) / 2;
    const int room = width - 2 * pad_px(cap_px);
    cv::Mat roi = mask(cv::Rect(x0, 0, width, mask.rows));  // clip each label at its own strip
    for (int i = 0; i < n; ++i) {
        const int tw = text_width(lines[static_cast<std::size_t>(i)], cap_px);
        const int x = tw <= room ? (width - tw) / 2 : pad_px(cap_px);
        const int baseline = y0 + i * line_px(cap_px) + static_cast<int>(std::lround(1.15 * cap_px));
        cv::putText(roi, lines[static_cast<std::size_t>(i)], cv::Point(x, baseline), kFont, font_scale(cap_px),
                    cv::Scalar(255), thickness(cap_px), cv::LINE_AA);
    }
}

// The value of a pixel of text coverage a (0 = background, 1 = ink): black on
// white in display terms, so the edge looks right after sRGB encoding.
float ink_value(std::uint8_t a, bool display_values) {
    if (a == 0) return 1.0f;
    if (a == 255) return 0.0f;
    const float d = 1.0f - a / 255.0f;
    return display_values ? d : srgb_to_linear(d);
}

// Copies the mask into `out` with its top-left at image column x0, image row
// (counted from the top) top; every colour channel gets the ink value, alpha 1.
void paste(ImageF& out, const cv::Mat& mask, int x0, int top, bool display_values) {
    const int ch = out.channels();
    const bool alpha = ch == 2 || ch == 4;
    for (int r = 0; r < mask.rows; ++r) {
        const int y = out.height() - 1 - (top + r);
        if (y < 0 || y >= out.height()) continue;
        const std::uint8_t* m = mask.ptr<std::uint8_t>(r);
        for (int x = 0; x < mask.cols; ++x) {
            if (x0 + x < 0 || x0 + x >= out.width()) continue;
            float* p = out.pixel(x0 + x, y);
            const float v = ink_value(m[x], display_values);
            for (int c = 0; c < ch; ++c) p[c] = alpha && c == ch - 1 ? 1.0f : v;
        }
    }
}

void copy_into(ImageF& out, const ImageF& p, int x0, int y0) {  // y0: bottom row in out
    for (int y = 0; y < p.height(); ++y)
        for (int x = 0; x < p.width(); ++x)
            for (int c = 0; c < out.channels(); ++c) {
                float v;
                if (p.channels() == 1) v = c < 3 ? p.at(x, y, 0) : 1.0f;
                else v = c < p.channels() ? p.at(x, y, c) : 1.0f;
                out.at(x0 + x, y0 + y, c) = v;
            }
}

}  // namespace

int label_cap_px(int figure_width) {
    return std::max(kMinCapPx, static_cast<int>(std::lround(kSlideCapPx * figure_width / 1920.0)));
}

TextLayout layout_label(const std::string& text, int width, int cap_px) {
    if (cap_px < 1) throw std::invalid_argument("layout_label: cap_px must be positive");
    // '\n' breaks a line where the figure wants it; each paragraph may wrap further.
    std::vector<std::string> paras(1);
    for (char ch : text) {
        if (ch == '\n') paras.emplace_back();
        else paras.back() += ch;
    }
    for (const std::string& p : paras) check_ascii(p);
    const int floor_px = std::min(cap_px, kMinShrunkCapPx);
    for (int c = cap_px; c >= floor_px; --c) {
        bool fits = true;
        for (const std::string& p : paras) fits = fits && text_width(p, c) <= width - 2 * pad_px(c);
        if (fits) return {c, paras, false};
    }
    // Wrap at spaces at the smallest size.
    TextLayout out{floor_px, {}, false};
    const int room = width - 2 * pad_px(floor_px);
    for (const std::string& p : paras) {
        std::string line;
        bool any = false;
        for (const std::string& w : words_of(p)) {
            const std::string tried = line.empty() ? w : line + " " + w;
            if (line.empty() || text_width(tried, floor_px) <= room) {
                line = tried;
            } else {
                out.lines.push_back(line);
                line = w;
            }
            any = true;
        }
        if (!line.empty() || !any) out.lines.push_back(line);
    }
    for (const std::string& l : out.lines) out.clipped = out.clipped || text_width(l, floor_px) > room;
    return out;
}

int label_strip_height(int cap_px, int lines) { return 2 * vpad_px(cap_px) + std::max(1, lines) * line_px(cap_px); }

ImageF label_strip(const std::string& text, int width, int channels, const LabelStyle& style, int lines) {
    if (width < 1) throw std::invalid_argument("label_strip: width must be positive");
    const TextLayout t = layout_label(text, width, style.cap_px);
    const int n = std::max(lines, static_cast<int>(t.lines.size()));
    const int h = label_strip_height(t.cap_px, n);
    cv::Mat mask(h, width, CV_8UC1, cv::Scalar(0));
    draw_lines(mask, t.lines, t.cap_px, 0, width, vpad_px(t.cap_px), n * line_px(t.cap_px));
    ImageF out(width, h, channels, 1.0f);
    paste(out, mask, 0, 0, style.display_values);
    return out;
}

ImageF labelled(const ImageF& panel, const std::string& text, const LabelStyle& style) {
    const ImageF strip = label_strip(text, panel.width(), panel.channels(), style);
    ImageF out(panel.width(), panel.height() + strip.height(), panel.channels(), 1.0f);
    std::copy(panel.data(), panel.data() + panel.size(), out.data());  // rows 0.. (the bottom) are the panel's
    std::copy(strip.data(), strip.data() + strip.size(), out.data() + panel.size());
    return out;
}

ImageF labelled(const ImageF& panel, const std::string& text) {
    return labelled(panel, text, LabelStyle{label_cap_px(panel.width()), false});
}

std::vector<ImageF> labelled_panels(const std::vector<ImageF>& panels, const std::vector<std::string>& labels,
                                    int figure_width, bool display_values) {
    if (panels.size() != labels.size())
        throw std::invalid_argument(fmt::format("labelled_panels: {} panels but {} labels", panels.size(), labels.size()));
    int cap = figure_width > 0 ? label_cap_px(figure_width) : kMinCapPx;
    for (std::size_t i = 0; i < panels.size(); ++i) cap = std::min(cap, layout_label(labels[i], panels[i].width(), cap).cap_px);
    int lines = 1;
    for (std::size_t i = 0; i < panels.size(); ++i)
        lines = std::max(lines, static_cast<int>(layout_label(labels[i], panels[i].width(), cap).lines.size()));
    std::vector<ImageF> out;
    for (std::size_t i = 0; i < panels.size(); ++i) {
        const ImageF& p = panels[i];
        const ImageF strip = label_strip(labels[i], p.width(), p.channels(), LabelStyle{cap, display_values}, lines);
        ImageF o(p.width(), p.height() + strip.height(), p.channels(), 1.0f);
        std::copy(p.data(), p.data() + p.size(), o.data());
        std::copy(strip.data(), strip.data() + strip.size(), o.data() + p.size());
        out.push_back(std::move(o));
    }
    return out;
}

ImageF labelled_row(const std::vector<ImageF>& panels, const std::vector<std::string>& labels, int gap) {
    int w = 0;
    for (const ImageF& p : panels) w += p.width() + (w > 0 ? gap : 0);
    return hstack(labelled_panels(panels, labels, w), gap);
}

ImageF labelled_grid(const std::vector<ImageF>& cells, int cols, const std::vector<std::string>& col_labels,
                     const std::vector<std::string>& row_labels, int gap, bool display_values) {
    if (cells.empty() || cols < 1) throw std::invalid_argument("labelled_grid: no cells");
    const int n = static_cast<int>(cells.size()), rows = (n + cols - 1) / cols;
    if (!col_labels.empty() && static_cast<int>(col_labels.size()) != cols)
        throw std::invalid_argument(fmt::format("labelled_grid: {} columns but {} column labels", cols, col_labels.size()));
    if (!row_labels.empty() && static_cast<int>(row_labels.size()) != rows)
        throw std::invalid_argument(fmt::format("labelled_grid: {} rows but {} row labels", rows, row_labels.size()));
    std::vector<int> cw(static_cast<std::size_t>(cols), 0), rh(static_cast<std::size_t>(rows), 0);
    for (int i = 0; i < n; ++i) {
        cw[static_cast<std::size_t>(i % cols)] = std::max(cw[static_cast<std::size_t>(i % cols)], cells[static_cast<std::size_t>(i)].width());
        rh[static_cast<std::size_t>(i / cols)] = std::max(rh[static_cast<std::size_t>(i / cols)], cells[static_cast<std::size_t>(i)].height());
    }
    int body_w = (cols - 1) * gap, body_h = (rows - 1) * gap;
    for (int w : cw) body_w += w;
    for (int h : rh) body_h += h;
    int cap = label_cap_px(body_w);
    // Column headers: one size for all, as in a row of labelled panels.
    int lines = 0;
    if (!col_labels.empty()) {
        for (int c = 0; c < cols; ++c) cap = std::min(cap, layout_label(col_labels[static_cast<std::size_t>(c)], cw[static_cast<std::size_t>(c)], cap).cap_px);
        for (int c = 0; c < cols; ++c)
            lines = std::max(lines, static_cast<int>(layout_label(col_labels[static_cast<std::size_t>(c)], cw[static_cast<std::size_t>(c)], cap).lines.size()));
    }
    const int head_h = lines > 0 ? label_strip_height(cap, lines) : 0;
    // Row headers: lines broken only at '\n', the column as wide as the widest line needs.
    std::vector<std::vector<std::string>> row_lines;
    int head_w = 0;
    for (const std::string& r : row_labels) {
        row_lines.push_back(layout_label(r, 1 << 20, cap).lines);
        for (const std::string& l : row_lines.back()) head_w = std::max(head_w, text_width(l, cap) + 2 * pad_px(cap));
    }
    const int W = head_w + (head_w > 0 ? gap : 0) + body_w, H = head_h + body_h;
    ImageF out(W, H, 4, 1.0f);
    cv::Mat mask(H, W, CV_8UC1, cv::Scalar(0));
    int x = head_w + (head_w > 0 ? gap : 0);
    for (int c = 0; c < cols; ++c) {
        if (lines > 0) {
            const TextLayout t = layout_label(col_labels[static_cast<std::size_t>(c)], cw[static_cast<std::size_t>(c)], cap);
            draw_lines(mask, t.lines, cap, x, cw[static_cast<std::size_t>(c)], vpad_px(cap), lines * line_px(cap));
        }
        x += cw[static_cast<std::size_t>(c)] + gap;
    }
    int top = head_h;
    for (int r = 0; r < rows; ++r) {
        if (!row_labels.empty()) draw_lines(mask, row_lines[static_cast<std::size_t>(r)], cap, 0, head_w, top, rh[static_cast<std::size_t>(r)]);
        top += rh[static_cast<std::size_t>(r)] + gap;
    }
    paste(out, mask, 0, 0, display_values);
    // The cells over the (blank) mask area: cell (r, c) with its bottom-left at ...
    top = head_h;
    for (int r = 0; r < rows; ++r) {
        x = head_w + (head_w > 0 ? gap : 0);
        for (int c = 0; c < cols; ++c) {
            const int i = r * cols + c;
            if (i < n) {
                const ImageF& p = cells[static_cast<std::size_t>(i)];
                // Bottom-aligned in its row: its bottom row is image row H - (top + rh).
                copy_into(out, p, x, H - (top + rh[static_cast<std::size_t>(r)]));
            }
            x += cw[static_cast<std::size_t>(c)] + gap;
        }
        top += rh[static_cast<std::size_t>(r)] + gap;
    }
    return out;
}

std::vector<std::string> placed_point_labels(const std::vector<double>& xs, const std::vector<double>& ys,
                                             const std::vector<std::string>& names, const AxisBox& axes,
                                             double area_w, double area_h, const std::vector<GraphRect>& keep_clear,
                                             double char_w, double char_h, const std::string& font) {
    if (xs.size() != ys.size() || xs.size() != names.size())
        throw std::invalid_argument("placed_point_labels: x, y and names differ in length");
    auto f = [](double v, bool lg) { return lg ? std::log10(v) : v; };
    const std::size_t n = xs.size();
    struct Box {
        double x0, y0, x1, y1;
    };
    auto overlap = [](const Box& a, const Box& b) {
        const double w = std::min(a.x1, b.x1) - std::max(a.x0, b.x0), h = std::min(a.y1, b.y1) - std::max(a.y0, b.y0);
        return w > 0 && h > 0 ? w * h : 0.0;
    };
    // Points in plot-area pixels (y up).
    std::vector<double> px(n), py(n);
    for (std::size_t i = 0; i < n; ++i) {
        px[i] = (f(xs[i], axes.logx) - f(axes.x0, axes.logx)) / (f(axes.x1, axes.logx) - f(axes.x0, axes.logx)) * area_w;
        py[i] = (f(ys[i], axes.logy) - f(axes.y0, axes.logy)) / (f(axes.y1, axes.logy) - f(axes.y0, axes.logy)) * area_h;
    }
    const double r = 0.5 * char_h;  // a marker's half size, generously
    std::vector<Box> fixed;
    for (std::size_t i = 0; i < n; ++i) fixed.push_back({px[i] - r, py[i] - r, px[i] + r, py[i] + r});
    for (const GraphRect& g : keep_clear) fixed.push_back({g.x0 * area_w, g.y0 * area_h, g.x1 * area_w, g.y1 * area_h});
    // Crowded points choose first: they have the fewest good places.
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    auto crowd = [&](std::size_t i) {
        int k = 0;
        for (std::size_t j = 0; j < n; ++j) k += j != i && std::hypot(px[i] - px[j], py[i] - py[j]) < 6 * char_h;
        return k;
    };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return crowd(a) > crowd(b); });
    std::vector<Box> placed;
    std::vector<std::string> cmds;
    const double dirs[8][2] = {{1, 0}, {-1, 0}, {1, 1}, {1, -1}, {0, 1}, {0, -1}, {-1, 1}, {-1, -1}};
    for (std::size_t i : order) {
        const double w = static_cast<double>(names[i].size()) * char_w, h = char_h;
        double best_cost = 1e300;
        Box best{};
        bool best_far = false;
        for (int ring = 0; ring < 8; ++ring) {
            const double d = r + 2 + ring * 0.9 * char_h;
            for (const auto& dir : dirs) {
                // The box beside the point in direction dir, its near edge d away.
                const double cx = px[i] + dir[0] * (d + (dir[0] != 0 ? w / 2 : 0)),
                             cy = py[i] + dir[1] * (d + (dir[1] != 0 ? h / 2 : 0));
                const Box b{cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2};
                double cost = 0;
                if (b.x0 < 0 || b.y0 < 0 || b.x1 > area_w || b.y1 > area_h) cost += 1e6;
                for (std::size_t k = 0; k < fixed.size(); ++k)
                    if (k != i) cost += 10 * overlap(b, fixed[k]);
                for (const Box& p : placed) cost += 10 * overlap(b, p);
                cost += ring * 0.5;  // nearer is better
                if (cost < best_cost) best_cost = cost, best = b, best_far = ring > 0;
            }
            if (best_cost < 1.0 * (ring + 1)) break;  // a free place on this ring
        }
        placed.push_back(best);
        const double gx = best.x0 / area_w, gy = (best.y0 + best.y1) / 2 / area_h;
        cmds.push_back(fmt::format("set label '{}' at graph {:.4f},{:.4f} left front font '{}'", names[i], gx, gy, font));
        if (best_far) {
            // A leader from the point to the nearest point of the label's box.
            const double lx = std::clamp(px[i], best.x0, best.x1), ly = std::clamp(py[i], best.y0, best.y1);
            cmds.push_back(fmt::format("set arrow from first {:.6g},{:.6g} to graph {:.4f},{:.4f} nohead back lw 0.8 "
                                       "lc rgb '#777777'",
                                       xs[i], ys[i], lx / area_w, ly / area_h));
        }
    }
    return cmds;
}

}  // namespace rasterlab

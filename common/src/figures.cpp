#include "rasterlab/figures.hpp"

#include <algorithm>
#include <stdexcept>

namespace rasterlab {
namespace {
// Function-local static: safe to use from other translation units' static initialisers.
std::vector<Figure>& registry() {
    static std::vector<Figure> figures;
    return figures;
}
}  // namespace

ImageF hstack(const std::vector<ImageF>& panels, int gap) {
    int w = 0, h = 0;
    for (const ImageF& p : panels) {
        w += p.width() + (w > 0 ? gap : 0);
        h = std::max(h, p.height());
    }
    ImageF out(w, h, 4, 1.0f);
    int x0 = 0;
    for (const ImageF& p : panels) {
        for (int y = 0; y < p.height(); ++y)
            for (int x = 0; x < p.width(); ++x)
                for (int c = 0; c < 4; ++c) out.pixel(x0 + x, y)[c] = c < p.channels() ? p.pixel(x, y)[c] : 1.0f;
        x0 += p.width() + gap;
    }
    return out;
}

bool register_figure(const char* name, int lab, const char* caption, FigureFn fn) {
    for (const Figure& f : registry())
        if (f.name == name) throw std::logic_error(std::string("figure registered twice: ") + name);
    registry().push_back(Figure{name, lab, caption, fn});
    return true;
}

std::vector<Figure> registered_figures() {
    std::vector<Figure> out = registry();
    std::stable_sort(out.begin(), out.end(), [](const Figure& a, const Figure& b) {
        return a.lab != b.lab ? a.lab < b.lab : a.name < b.name;
    });
    return out;
}

}  // namespace rasterlab

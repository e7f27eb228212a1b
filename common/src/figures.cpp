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

#pragma once
// The figure registry that `./lab figures` walks.
//
// A lab's figures live in labs/NN_topic/figures.cpp and register themselves:
//
//     RASTERLAB_FIGURE(rotation_not_commutative, 1,
//                      "T·R and R·T move the same house to different places") {
//         ...draw into ctx.png("rotation_not_commutative")...
//     }
//
// Each figure writes one PNG named after itself into ctx.dir (out/figures/labNN/)
// and may write side files (CSV data, .gp scripts). The gallery index.html is
// built from the registry: name, lab, caption.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "rasterlab/image.hpp"

namespace rasterlab {

// Panels side by side, bottom-aligned, `gap` pixels of white between them, as one
// RGBA image (missing channels of a panel read as 1).
ImageF hstack(const std::vector<ImageF>& panels, int gap = 6);

struct FigureContext {
    std::filesystem::path dir;  // out/figures/labNN, created before the call
    std::string name;           // the figure's name
    // Where the figure's main picture goes: dir / (name + ".png").
    std::filesystem::path png() const { return dir / (name + ".png"); }
    // A side file next to it: dir / (name + suffix), e.g. "_data.csv".
    std::filesystem::path side(const std::string& suffix) const { return dir / (name + suffix); }
    // Numbers worth showing under the caption (e.g. "max error 3e-16"); optional.
    std::vector<std::string> notes;
};

using FigureFn = void (*)(FigureContext&);

struct Figure {
    std::string name;
    int lab;
    std::string caption;
    FigureFn fn;
};

// Registration happens during static initialisation; returns true so it can
// initialise a namespace-scope bool.
bool register_figure(const char* name, int lab, const char* caption, FigureFn fn);
// Every registered figure, sorted by lab then name.
std::vector<Figure> registered_figures();

}  // namespace rasterlab

#define RASTERLAB_FIGURE(NAME, LAB, CAPTION)                                              \
    static void rasterlab_figure_##NAME(::rasterlab::FigureContext& ctx);                 \
    [[maybe_unused]] static const bool rasterlab_figure_registered_##NAME =               \
        ::rasterlab::register_figure(#NAME, LAB, CAPTION, &rasterlab_figure_##NAME);      \
    static void rasterlab_figure_##NAME([[maybe_unused]] ::rasterlab::FigureContext& ctx)

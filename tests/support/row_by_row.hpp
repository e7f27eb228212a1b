#pragma once
// RowByRow<Shader>: a row shader with its shade_rows hidden, so that
// lab4::SampleRenderer hands it one row at a time (the path before packed
// rows). Tests render with both and compare the bits: packing the pixels of
// several rows into the lanes must not change any pixel.
#include <cstdint>

#include <glm/glm.hpp>

#include "04_antialiasing/sample_draw.hpp"

namespace rasterlab::testing {

template <class Shader>
struct RowByRow {
    static constexpr bool uses_vertices = true;
    static constexpr bool row_shader = true;
    using RowTriangle = typename Shader::RowTriangle;
    const Shader* inner = nullptr;

    RowTriangle begin_triangle(const lab4::FragmentIn& f) const { return inner->begin_triangle(f); }
    void shade_row(const RowTriangle& t, int x0, int y, std::uint64_t bits, float* out) const {
        inner->shade_row(t, x0, y, bits, out);
    }
    glm::vec4 shade(const lab4::FragmentIn& f) const { return inner->shade(f); }
};

}  // namespace rasterlab::testing

#pragma once
// Lab 4's frame: the sample renderer (read it; you do not edit it).
//
// SampleRenderer<Depth, Shader> = Lab 3's FrontEnd (clip, snap, setup, binning;
// labs/03_rasterization/draw.hpp) + a tile stage with S samples per pixel:
//
//   per tile (tiles in parallel, one worker per tile, triangles in submission
//   order), per triangle of the tile's bin:
//     for each sample s of the pattern: cover_sample (Lab4.T2) → mask_s
//       → Depth::test(s, mask_s) (early depth test; compiled out for NoDepth)
//     shading: per PIXEL (MSAA: one Shader::shade per pixel with ≥ 1 covered
//       sample, its colour stored in each covered sample) or per SAMPLE (SSAA:
//       one shade per covered sample, at the sample's position)
//   at the end of the tile: resolve (Lab4.T3) each touched pixel's samples
//   into the Framebuffer.
//
// S = 1 takes the plain path: no sample buffer at all (mask → depth → write).
// S > 1: the colour samples live in a worker-private buffer of ONE tile
// (64 × 64 × S RGBA float); a pixel's samples are filled from the framebuffer
// the first time a triangle touches it in the tile, and only touched pixels are
// resolved, so a pixel no triangle reaches keeps its colour bit for bit. No
// full-frame sample buffer exists. A render is bit-identical at any number of
// threads (each pixel belongs to one tile, drawn by one worker, in order).
//
// Counters (RunReport): "fragments" = (triangle, pixel) pairs with at least one
// covered sample that passed the depth test; "samples covered"; "shader
// invocations" = the calls a per-fragment shader gets: fragments when shading
// per pixel, samples covered when per sample. A Shader with
// constant_per_triangle = true (FlatShader) is actually called once per
// triangle and tile (its result cannot differ), but the counter still counts
// what the shading rate implies.
//
// ROW SHADERS (fast path, optional). A Shader that declares
//     static constexpr bool row_shader = true;
//     using RowTriangle = ...;                                 // its per-triangle state
//     RowTriangle begin_triangle(const FragmentIn& f) const;   // f: the triangle, at the tile's
//                                                              //   origin pixel (f.x, f.y, f.position)
//     void shade_row(const RowTriangle& t, int x0, int y, std::uint64_t bits, float* out) const;
// and optionally, for all rows of a (triangle, tile) at once,
//     void shade_rows(const RowTriangle& t, int x0, int y0, const std::uint64_t* rows, int h,
//                     float* out, std::ptrdiff_t stride) const;   // row j: bits rows[j], out + j·stride
// is handed whole tile rows instead of single fragments: for every set bit k of
// `bits` it shades pixel (x0 + k, y) at (x0 + k, y) − (f.x, f.y) + f.position
// and writes its RGBA at out + 4k (nothing else). begin_triangle runs once per
// (triangle, tile) with covered pixels, so the shader can set up its attribute
// planes (AttributePlanes below: attr/w and 1/w are affine in screen space)
// once and step them along the rows. Used with one sample per pixel, and with
// MSAA when shading per pixel; per-sample shading with S > 1 calls shade().
// The counters are the same as for shade().
#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "03_rasterization/draw.hpp"
#include "04_antialiasing/antialiasing.hpp"
#include "rasterlab/engine/resolve.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/engine/counters.hpp"

namespace rasterlab::lab4 {

using lab3::DrawCall;
using lab3::FrontEnd;
using lab3::ScreenVertex;
using lab3::TriangleVertices;

// No depth test: every depth call is compiled out.
struct NoDepth {
    static constexpr bool enabled = false;
};

// What a shader gets for one fragment.
struct FragmentIn {
    std::uint32_t triangle = 0;   // emitted triangle index (FrontEnd order)
    std::uint32_t draw = 0;       // index of its draw call
    std::uint32_t primitive = 0;  // its triangle index within the draw (before clipping)
    int x = 0, y = 0;             // the pixel
    int sample = -1;              // sample index when shading per sample; −1 = per pixel (at the centre)
    glm::dvec2 position{0.0};     // where to shade, in pixels (y up)
    const DrawCall* call = nullptr;
    // The emitted triangle's vertices; nullptr unless the shader asks for them
    // (uses_vertices) or a depth test is on.
    const TriangleVertices* vertices = nullptr;
};

// The perspective-correct weights of the ORIGINAL triangle's vertices at screen
// position p (pixels) inside an emitted triangle: screen barycentrics (Lab3.T7)
// of the emitted triangle, corrected by 1/w, then mapped through the clip
// weights. An attribute at p is w.x·A(a) + w.y·A(b) + w.z·A(c).
inline lab3::Vec3 interpolation_weights(const TriangleVertices& t, const glm::dvec2& p) {
    const lab3::Vec3 l = lab3::barycentric(p, {t.v[0].x, t.v[0].y}, {t.v[1].x, t.v[1].y}, {t.v[2].x, t.v[2].y});
    lab3::Vec3 q(l.x * t.v[0].inv_w, l.y * t.v[1].inv_w, l.z * t.v[2].inv_w);
    const double s = q.x + q.y + q.z;
    if (s != 0) q /= s;
    return q.x * t.bary[0] + q.y * t.bary[1] + q.z * t.bary[2];
}

// An affine function of the screen position, in float, about an origin:
// value(origin + (dx, dy)) = v + a·dx + b·dy.
struct Plane {
    float v = 0, a = 0, b = 0;
};

// The screen-space planes of one emitted triangle, about `origin` (pixels):
// plane(A0, A1, A2) is the plane of attr/w for an attribute with values A0, A1,
// A2 at the ORIGINAL triangle's vertices (through the clip weights), inv_w()
// the plane of 1/w; attr = plane(A)/inv_w() at any point (perspective-correct,
// 「重心坐标在投影变换后不一定一样 … 在空间中做插值」). Computed in double, rounded
// to float once; evaluate them within a tile (|dx|, |dy| ≤ 64) for float
// precision. A zero-area triangle gives constant planes (vertex 0's values).
class AttributePlanes {
public:
    AttributePlanes(const TriangleVertices& t, const glm::dvec2& origin) : t_(&t) {
        const ScreenVertex &p0 = t.v[0], &p1 = t.v[1], &p2 = t.v[2];
        const double area = (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
        const double ox = origin.x - p0.x, oy = origin.y - p0.y;
        double l1 = 0, l2 = 0, l1x = 0, l1y = 0, l2x = 0, l2y = 0;
        if (area != 0) {
            l1x = (p2.y - p0.y) / area;
            l1y = -(p2.x - p0.x) / area;
            l2x = -(p1.y - p0.y) / area;
            l2y = (p1.x - p0.x) / area;
            l1 = l1x * ox + l1y * oy;
            l2 = l2x * ox + l2y * oy;
        }
        // λ_k at the origin and its gradient, each multiplied by 1/w_k.
        const double iw[3] = {p0.inv_w, p1.inv_w, p2.inv_w};
        const double l[3] = {1 - l1 - l2, l1, l2}, lx[3] = {-l1x - l2x, l1x, l2x}, ly[3] = {-l1y - l2y, l1y, l2y};
        for (int k = 0; k < 3; ++k) {
            q_[k] = l[k] * iw[k];
            qx_[k] = lx[k] * iw[k];
            qy_[k] = ly[k] * iw[k];
        }
    }
    // True when the triangle faces the viewer (counter-clockwise on screen, y up), as Lab 3 decides.
    bool front_facing() const {
        const ScreenVertex &p0 = t_->v[0], &p1 = t_->v[1], &p2 = t_->v[2];
        return (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y) >= 0.0;
    }
    Plane inv_w() const { return emitted(1.0, 1.0, 1.0); }
    // attr/w for an attribute with values a0, a1, a2 at the original vertices.
    Plane plane(double a0, double a1, double a2) const {
        double e[3];
        for (int k = 0; k < 3; ++k) {
            const lab3::Vec3& b = t_->bary[static_cast<std::size_t>(k)];
            e[k] = b.x * a0 + b.y * a1 + b.z * a2;
        }
        return emitted(e[0], e[1], e[2]);
    }

private:
    Plane emitted(double e0, double e1, double e2) const {
        return {static_cast<float>(q_[0] * e0 + q_[1] * e1 + q_[2] * e2),
                static_cast<float>(qx_[0] * e0 + qx_[1] * e1 + qx_[2] * e2),
                static_cast<float>(qy_[0] * e0 + qy_[1] * e1 + qy_[2] * e2)};
    }
    const TriangleVertices* t_;
    double q_[3]{}, qx_[3]{}, qy_[3]{};
};

// The draw's flat colour.
struct FlatShader {
    static constexpr bool constant_per_triangle = true;
    static constexpr bool uses_vertices = false;
    glm::vec4 shade(const FragmentIn& f) const { return f.call->color; }
};

enum class ShadingRate { per_pixel, per_sample };

struct SampleOptions {
    SamplePattern pattern{};  // default: one sample at the centre
    ShadingRate rate = ShadingRate::per_sample;
    CullMode cull = CullMode::back;
    // true: the EARLY depth test — coverage, then the depth test, then shading of
    // what passed (fragments that fail are never shaded). false: the LATE test —
    // every covered fragment is shaded, then tested, and only the colours that
    // pass are written: the same picture at more shader invocations (Lab 5
    // counts the difference). The late test exists for one sample per pixel; with
    // a depth policy and more samples it is an InputError.
    bool early_depth_test = true;
};

namespace detail {
template <class D, bool = D::enabled>
struct depth_triangle {
    using type = char;  // NoDepth: nothing stored
};
template <class D>
struct depth_triangle<D, true> {
    using type = typename D::Triangle;
};
template <class S>
constexpr bool shader_constant() {
    if constexpr (requires { S::constant_per_triangle; }) return S::constant_per_triangle;
    else return false;
}
template <class S>
constexpr bool shader_rows() {
    if constexpr (requires { S::row_shader; }) return S::row_shader;
    else return false;
}
template <class S>
constexpr bool shader_uses_vertices() {
    if constexpr (requires { S::uses_vertices; }) return S::uses_vertices;
    else return true;
}
}  // namespace detail

// A row shader on rows[0 … h−1] of a tile (row j = pixel row y0 + j), pixel
// (x0 + k, y0 + j) to out + j·stride + 4k: the shader's shade_rows where it
// has one (it packs the pixels of all rows into its lanes), else shade_row row
// by row.
template <class Shader, class RowTriangle>
void shade_rows(const Shader& shader, const RowTriangle& rt, int x0, int y0, const std::uint64_t* rows, int h,
                float* out, std::ptrdiff_t stride) {
    if constexpr (requires { shader.shade_rows(rt, x0, y0, rows, h, out, stride); }) {
        shader.shade_rows(rt, x0, y0, rows, h, out, stride);
    } else {
        for (int j = 0; j < h; ++j)
            if (rows[j]) shader.shade_row(rt, x0, y0 + j, rows[j], out + j * stride);
    }
}

// One fragment through a row shader: its triangle set up at f and the single
// pixel (f.x, f.y) shaded as a one-bit row (a row shader's shade()).
template <class Shader>
glm::vec4 shade_one_by_row(const Shader& shader, const FragmentIn& f) {
    const auto t = shader.begin_triangle(f);
    alignas(16) float px[4];
    shader.shade_row(t, f.x, f.y, 1, px);
    return {px[0], px[1], px[2], px[3]};
}

template <class Depth = NoDepth, class Shader = FlatShader>
class SampleRenderer {
public:
    static constexpr bool kDepth = Depth::enabled;
    static constexpr bool kConstant = detail::shader_constant<Shader>();
    static constexpr bool kRows = !kConstant && detail::shader_rows<Shader>();
    static constexpr bool kVertices = kDepth || kRows || detail::shader_uses_vertices<Shader>();

    explicit SampleRenderer(int threads = 0) : pool_(threads) {}
    int threads() const noexcept { return pool_.size(); }
    Depth& depth() noexcept { return depth_; }
    const Depth& depth() const noexcept { return depth_; }
    const FrontEnd& front_end() const noexcept { return front_; }

    // Draws into fb (not cleared here). Adds times and counters to `report`.
    // An empty pattern or one with more than kMaxSamples samples or an offset
    // beyond ±kMaxSampleOffset is an InputError naming "SampleOptions".
    void render(std::span<const DrawCall> draws, const SampleOptions& options, Framebuffer& fb, RunReport& report,
                const Shader& shader = Shader{}) {
        const SamplePattern& pat = options.pattern;
        if (pat.count < 1 || pat.count > kMaxSamples)
            throw InputError("SampleOptions", "pattern.count must be 1.." + std::to_string(kMaxSamples));
        if (max_offset(pat) > kMaxSampleOffset)
            throw InputError("SampleOptions", "a sample offset is more than half a pixel from the centre");
        if (kDepth && !options.early_depth_test && pat.count > 1)
            throw InputError("SampleOptions", "the late depth test (early_depth_test = false) needs one sample per pixel");
        opt_ = options;
        shader_ = &shader;
        target_ = &fb;
        lab3::FrontEndOptions fo;
        fo.cull = options.cull;
        fo.box_margin = max_offset(pat);
        fo.keep_vertices = kVertices;
        front_.run(pool_, draws, fb.width(), fb.height(), fo, report);

        if constexpr (kDepth) {
            ScopedStage stage(report, "depth setup");
            depth_.begin_frame(fb.width(), fb.height(), pat.count);
            dtris_.resize(front_.size());
            const int n = static_cast<int>(front_.size());
            const int chunk = 4096;
            pool_.parallel_for((n + chunk - 1) / chunk, [self = this, n, chunk](int job, int) {
                const Depth& d = self->depth_;
                for (int i = job * chunk, e = std::min(n, i + chunk); i < e; ++i)
                    self->dtris_[static_cast<std::size_t>(i)] =
                        d.setup(self->front_.setup(static_cast<std::size_t>(i)), self->front_.vertices(static_cast<std::size_t>(i))->v);
            });
        }
        const std::size_t workers = static_cast<std::size_t>(pool_.size());
        if (scratch_.size() < workers) scratch_.resize(workers);
        for (Scratch& s : scratch_) {
            s.fragments = s.samples = s.invocations = 0;
            if (pat.count > 1) s.buffer.resize(static_cast<std::size_t>(kTileSize) * kTileSize * pat.count);
            else if (kDepth && !opt_.early_depth_test) s.buffer.resize(static_cast<std::size_t>(kTileSize) * kTileSize);
        }
        {
            ScopedStage stage(report, pat.count > 1 ? "raster + resolve" : "raster");
            // A pending Framebuffer::clear is done here, tile by tile, by the
            // worker that draws the tile (in parallel), after drawing it and
            // only on the pixels nothing was drawn on (s.touched), so each pixel
            // is written once; every tile of the grid is visited, empty or not.
            lazy_clear_ = fb.take_clear(clear_color_);
            for_each_tile(pool_, front_.grid(), front_.bins(),
                          [self = this](const PixelRect& tile, std::span<const std::uint32_t> bin, int worker) {
                              Scratch& s = self->scratch_[static_cast<std::size_t>(worker)];
                              if (self->opt_.pattern.count == 1) self->tile_plain(tile, bin, s);
                              else self->tile_samples(tile, bin, s);
                              if (self->lazy_clear_) self->target_->clear_except(tile, s.touched.data(), self->clear_color_);
                          });
        }
        long long fragments = 0, samples = 0, invocations = 0;
        for (std::size_t w = 0; w < workers; ++w) {
            fragments += scratch_[w].fragments;
            samples += scratch_[w].samples;
            invocations += scratch_[w].invocations;
        }
        front_.add_counts(report);
        report.add_count(counters::samples_per_pixel, pat.count);
        report.add_count(counters::fragments, fragments);
        report.add_count(counters::samples_covered, samples);
        report.add_count(counters::shader_invocations, invocations);
        report.add_count(counters::sample_buffer_bytes,
                         pat.count > 1 ? static_cast<long long>(scratch_[0].buffer.size() * sizeof(glm::vec4)) : 0);
    }

private:
    struct alignas(64) Scratch {  // one per worker
        std::array<CoverageMask, kMaxSamples> mask;
        std::array<std::uint64_t, kTileSize> any{}, touched{};
        std::vector<glm::vec4> buffer;  // [pixel of the tile][sample]
        std::vector<float> rgba;         // a packed row shader's tile of RGBA (MSAA, per-pixel shading)
        long long fragments = 0, samples = 0, invocations = 0;
    };

    FragmentIn fragment(std::uint32_t i, int x, int y, int sample, const glm::dvec2& pos) const {
        FragmentIn f;
        f.triangle = i;
        f.draw = front_.draw_index(i);
        f.primitive = front_.triangle_index(i);
        f.x = x;
        f.y = y;
        f.sample = sample;
        f.position = pos;
        f.call = &front_.draws()[f.draw];
        if constexpr (kVertices) f.vertices = front_.vertices(i);
        return f;
    }
    static glm::dvec2 centre(int x, int y) { return {x + 0.5, y + 0.5}; }
    static glm::dvec2 at_sample(int x, int y, FixedVec2 o) {
        return {x + 0.5 + static_cast<double>(o.x) / 256.0, y + 0.5 + static_cast<double>(o.y) / 256.0};
    }

    // Calls fn(x, y) for every set bit of a tile mask's rows (pixels of the tile).
    template <class Fn>
    static void for_bits(const PixelRect& tile, const std::uint64_t* rows, Fn&& fn) {
        for (int j = 0, h = tile.height(); j < h; ++j)
            for (std::uint64_t b = rows[j]; b; b &= b - 1) fn(tile.x0 + std::countr_zero(b), tile.y0 + j);
    }

    // S = 1: no sample buffer.
    // Marks the pixels of mask m as drawn in `touched` (the rows of the
    // triangle's box: cover_sample leaves the other rows 0).
    void mark_drawn(std::uint32_t i, const PixelRect& tile, const CoverageMask& m, Scratch& s) const {
        const PixelRect& box = front_.box(i);
        const int j0 = std::max(box.y0, tile.y0) - tile.y0, j1 = std::min(box.y1, tile.y1) - tile.y0;
        for (int j = j0; j < j1; ++j) s.touched[static_cast<std::size_t>(j)] |= m.rows[static_cast<std::size_t>(j)];
    }

    void tile_plain(const PixelRect& tile, std::span<const std::uint32_t> bin, Scratch& s) {
        const FixedVec2 off = opt_.pattern.offset[0];
        CoverageMask& m = s.mask[0];
        ImageF& color = target_->color();
        const bool mark = lazy_clear_;
        if (mark) std::fill_n(s.touched.begin(), tile.height(), std::uint64_t{0});
        for (const std::uint32_t i : bin) {
            int n = cover_sample(front_.setup(i), off, tile, m);
            if (n == 0) continue;
            if constexpr (kDepth) {
                if (!opt_.early_depth_test) {
                    shade_then_test(i, tile, off, n, s);
                    if (mark) mark_drawn(i, tile, m, s);
                    continue;
                }
                n = depth_.test(dtris_[i], 0, off, m, true);
                if (n == 0) continue;
            }
            s.fragments += n;
            s.samples += n;
            s.invocations += n;
            if constexpr (kConstant) {
                target_->write(m, shader_->shade(fragment(i, tile.x0, tile.y0, -1, centre(tile.x0, tile.y0))));
            } else if constexpr (kRows) {
                const bool per_sample = opt_.rate == ShadingRate::per_sample;
                const auto rt = shader_->begin_triangle(
                    fragment(i, tile.x0, tile.y0, per_sample ? 0 : -1,
                             per_sample ? at_sample(tile.x0, tile.y0, off) : centre(tile.x0, tile.y0)));
                const PixelRect& box = front_.box(i);
                const int j0 = std::max(box.y0, tile.y0) - tile.y0, j1 = std::min(box.y1, tile.y1) - tile.y0;
                if (j1 > j0)
                    shade_rows(*shader_, rt, tile.x0, tile.y0 + j0, m.rows.data() + j0, j1 - j0,
                               color.pixel(tile.x0, tile.y0 + j0), 4 * static_cast<std::ptrdiff_t>(color.width()));
            } else {
                const int sample = opt_.rate == ShadingRate::per_sample ? 0 : -1;
                for_bits(tile, m.rows.data(), [&](int x, int y) {
                    const glm::dvec2 p = sample == 0 ? at_sample(x, y, off) : centre(x, y);
                    const glm::vec4 c = shader_->shade(fragment(i, x, y, sample, p));
                    std::memcpy(color.pixel(x, y), &c, sizeof c);
                });
            }
            if (mark) mark_drawn(i, tile, m, s);
        }
    }

    // S = 1 with the LATE depth test: shade every covered fragment (the colours
    // go to the worker's tile buffer), then depth-test, then write the colours
    // of the fragments that passed. "shader invocations" counts every covered
    // fragment; "fragments" only those that passed, as with the early test.
    void shade_then_test(std::uint32_t i, const PixelRect& tile, FixedVec2 off, int covered, Scratch& s) {
        CoverageMask& m = s.mask[0];
        glm::vec4* tmp = s.buffer.data();
        const int sample = opt_.rate == ShadingRate::per_sample ? 0 : -1;
        for_bits(tile, m.rows.data(), [&](int x, int y) {
            const glm::dvec2 p = sample == 0 ? at_sample(x, y, off) : centre(x, y);
            tmp[static_cast<std::size_t>(y - tile.y0) * kTileSize + static_cast<std::size_t>(x - tile.x0)] =
                shader_->shade(fragment(i, x, y, sample, p));
        });
        s.invocations += covered;
        const int n = depth_.test(dtris_[i], 0, off, m, true);
        s.fragments += n;
        s.samples += n;
        ImageF& color = target_->color();
        for_bits(tile, m.rows.data(), [&](int x, int y) {
            std::memcpy(color.pixel(x, y),
                        &tmp[static_cast<std::size_t>(y - tile.y0) * kTileSize + static_cast<std::size_t>(x - tile.x0)],
                        sizeof(glm::vec4));
        });
    }

    // S > 1: per-tile sample buffer, resolved at the end of the tile.
    void tile_samples(const PixelRect& tile, std::span<const std::uint32_t> bin, Scratch& s) {
        const SamplePattern& pat = opt_.pattern;
        const int S = pat.count;
        const int h = tile.height();
        ImageF& color = target_->color();
        std::fill_n(s.touched.begin(), h, std::uint64_t{0});
        auto sample_of = [&](int x, int y) {
            return s.buffer.data() + (static_cast<std::size_t>(y - tile.y0) * kTileSize + (x - tile.x0)) * S;
        };
        for (const std::uint32_t i : bin) {
            const TriangleSetup& t = front_.setup(i);
            long long covered = 0;
            for (int k = 0; k < S; ++k) {
                const FixedVec2 off = pat.offset[static_cast<std::size_t>(k)];
                int n = cover_sample(t, off, tile, s.mask[static_cast<std::size_t>(k)]);
                if constexpr (kDepth) {
                    if (n > 0) n = depth_.test(dtris_[i], k, off, s.mask[static_cast<std::size_t>(k)], true);
                }
                covered += n;
            }
            if (covered == 0) continue;
            // Only the rows of the triangle's box can be covered (cover_sample
            // leaves the others 0 in every sample's mask).
            const PixelRect& box = front_.box(i);
            const int j0 = std::max(box.y0, tile.y0) - tile.y0, j1 = std::min(box.y1, tile.y1) - tile.y0;
            std::fill_n(s.any.begin(), h, std::uint64_t{0});
            long long pixels = 0;
            for (int j = j0; j < j1; ++j) {
                std::uint64_t a = 0;
                for (int k = 0; k < S; ++k) a |= s.mask[static_cast<std::size_t>(k)].rows[static_cast<std::size_t>(j)];
                s.any[static_cast<std::size_t>(j)] = a;
                pixels += count_bits(a);
                // First touch of a pixel in this tile: its samples start as the framebuffer's colour.
                const std::uint64_t fresh = a & ~s.touched[static_cast<std::size_t>(j)];
                for (std::uint64_t b = fresh; b; b &= b - 1) {
                    const int x = tile.x0 + std::countr_zero(b), y = tile.y0 + j;
                    glm::vec4 c = clear_color_;  // a lazily cleared frame: not written yet
                    if (!lazy_clear_) std::memcpy(&c, color.pixel(x, y), sizeof c);
                    std::fill_n(sample_of(x, y), S, c);
                }
                s.touched[static_cast<std::size_t>(j)] |= a;
            }
            s.fragments += pixels;
            s.samples += covered;
            const bool per_pixel = opt_.rate == ShadingRate::per_pixel;
            s.invocations += per_pixel ? pixels : covered;
            if constexpr (kRows) {
                if (per_pixel) {
                    const auto rt = shader_->begin_triangle(fragment(i, tile.x0, tile.y0, -1, centre(tile.x0, tile.y0)));
                    // The tile's RGBA first (packed across rows where the shader can), then the samples.
                    constexpr std::ptrdiff_t stride = 4 * kTileSize;
                    s.rgba.resize(static_cast<std::size_t>(stride) * kTileSize);
                    shade_rows(*shader_, rt, tile.x0, tile.y0 + j0, s.any.data() + j0, j1 - j0,
                               s.rgba.data() + j0 * stride, stride);
                    for (int j = j0; j < j1; ++j) {
                        const std::uint64_t a = s.any[static_cast<std::size_t>(j)];
                        if (!a) continue;
                        const float* row = s.rgba.data() + j * stride;
                        for (std::uint64_t b = a; b; b &= b - 1) {
                            const int bit = std::countr_zero(b);
                            glm::vec4 c;
                            std::memcpy(&c, row + 4 * bit, sizeof c);
                            glm::vec4* out = sample_of(tile.x0 + bit, tile.y0 + j);
                            for (int k = 0; k < S; ++k)
                                if ((s.mask[static_cast<std::size_t>(k)].rows[static_cast<std::size_t>(j)] >> bit) & 1u)
                                    out[k] = c;
                        }
                    }
                    continue;
                }
            }
            if (kConstant || per_pixel) {
                glm::vec4 c{};
                if constexpr (kConstant) c = shader_->shade(fragment(i, tile.x0, tile.y0, -1, centre(tile.x0, tile.y0)));
                for_bits(tile, s.any.data(), [&](int x, int y) {
                    if constexpr (!kConstant) c = shader_->shade(fragment(i, x, y, -1, centre(x, y)));
                    glm::vec4* out = sample_of(x, y);
                    const int bit = x - tile.x0, row = y - tile.y0;
                    for (int k = 0; k < S; ++k)
                        if ((s.mask[static_cast<std::size_t>(k)].rows[static_cast<std::size_t>(row)] >> bit) & 1u) out[k] = c;
                });
            } else {
                for (int k = 0; k < S; ++k) {
                    const FixedVec2 off = pat.offset[static_cast<std::size_t>(k)];
                    for_bits(tile, s.mask[static_cast<std::size_t>(k)].rows.data(), [&](int x, int y) {
                        sample_of(x, y)[k] = shader_->shade(fragment(i, x, y, k, at_sample(x, y, off)));
                    });
                }
            }
        }
        // Resolve (Lab4.T3) every touched pixel into the framebuffer.
        for_bits(tile, s.touched.data(), [&](int x, int y) {
            const glm::vec4 c = engine::resolve(std::span<const glm::vec4>(sample_of(x, y), static_cast<std::size_t>(S)));
            std::memcpy(color.pixel(x, y), &c, sizeof c);
        });
    }

    ThreadPool pool_;
    FrontEnd front_;
    Depth depth_;
    std::vector<Scratch> scratch_;
    std::vector<typename detail::depth_triangle<Depth>::type> dtris_;  // per emitted triangle (unused for NoDepth)
    SampleOptions opt_;
    const Shader* shader_ = nullptr;
    Framebuffer* target_ = nullptr;
    bool lazy_clear_ = false;  // this frame clears each tile first (Framebuffer::take_clear)
    glm::vec4 clear_color_{0.0f};
};

}  // namespace rasterlab::lab4

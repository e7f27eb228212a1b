// Lab4.T2 cover_sample and Lab4.T3 resolve. References: the exact 128-bit
// sample test of aa_util.hpp, and the property that triangles sharing edges
// own every sample exactly once.
#include "support/catch.hpp"

#include <sstream>

#include <cmath>

#include "aa_util.hpp"
#include "rasterlab/engine/counters.hpp"

using namespace aatest;

namespace {
// How many of `tris` cover sample `s` of each pixel of a w x h screen, through
// setup_triangle (Lab 3) and cover_sample on 64x64 tiles. Empty when a returned
// count disagrees with its mask.
std::vector<int> sample_counts(const std::vector<Tri>& tris, int w, int h, FixedVec2 off) {
    std::vector<int> count(static_cast<std::size_t>(w) * h, 0);
    CoverageMask mask;
    for (const Tri& t : tris) {
        TriangleSetup s;
        if (!lab3::setup_triangle(t, CullMode::none, s)) continue;
        for (int ty = 0; ty < h; ty += kTileSize)
            for (int tx = 0; tx < w; tx += kTileSize) {
                const PixelRect tile{tx, ty, std::min(tx + kTileSize, w), std::min(ty + kTileSize, h)};
                const int n = cover_sample(s, off, tile, mask);
                int seen = 0;
                for (int y = tile.y0; y < tile.y1; ++y)
                    for (int x = tile.x0; x < tile.x1; ++x)
                        if (mask.covered(x, y)) {
                            ++seen;
                            ++count[static_cast<std::size_t>(y) * w + x];
                        }
                if (n != seen) return {};
            }
    }
    return count;
}

// A grid of squares of `cell` pixels, split by alternating diagonals, whose
// vertices sit exactly ON sample positions (pixel centre + off): many edges run
// exactly through samples. The outer ring lies outside the screen.
std::vector<Tri> mesh_through_samples(int w, int h, int cell, FixedVec2 off) {
    std::vector<Tri> tris;
    auto vtx = [&](int i, int j) {
        return FixedVec2{(i * cell) * 256 + 128 + off.x, (j * cell) * 256 + 128 + off.y};
    };
    const int cols = w / cell + 2, rows = h / cell + 2;
    for (int j = -1; j < rows; ++j)
        for (int i = -1; i < cols; ++i) {
            const FixedVec2 a = vtx(i, j), b = vtx(i + 1, j), c = vtx(i, j + 1), d = vtx(i + 1, j + 1);
            if ((i + j) % 2 == 0) {
                tris.push_back({a, b, d});
                tris.push_back({a, d, c});
            } else {
                tris.push_back({a, b, c});
                tris.push_back({b, d, c});
            }
        }
    return tris;
}
}  // namespace

TEST_CASE("lab4.aa.coverage.sample_vs_reference", "[lab04][task:T2][points:4]") {
    const int w = 100, h = 80;
    const std::vector<Tri> tris = {
        {px(3.3, 2.1), px(90.7, 20.4), px(40.2, 70.9)},
        {px(10, 10), px(60, 10), px(10, 60)},                 // edges along pixel boundaries
        {px(10.25, 10.25), px(60.25, 10.25), px(10.25, 60.25)},  // edges through sample rows/columns
        {px(95, 5), px(-20, 30), px(70, 79)},                 // crosses tile and screen edges
        {px(50.5, 5.125), px(20.375, 40.5), px(80.625, 70.25)},  // clockwise
    };
    std::vector<SamplePattern> patterns = {ordered_grid(1), ordered_grid(2), ordered_grid(4), rotated_grid_4(),
                                           msaa4_pattern()};
    SamplePattern odd;
    odd.count = 3;
    odd.offset[0] = {-128, -128};  // the pixel's corner ...
    odd.offset[1] = {128, 127};
    odd.offset[2] = {-1, 77};
    patterns.push_back(odd);
    for (const SamplePattern& p : patterns)
        for (int s = 0; s < p.count; ++s)
            for (const Tri& t : tris) {
                const FixedVec2 off = p.offset[static_cast<std::size_t>(s)];
                INFO("offset " << off.x << ", " << off.y);
                const std::vector<int> got = sample_counts({t}, w, h, off);
                REQUIRE(got.size() == static_cast<std::size_t>(w) * h);
                int wrong = 0;
                for (int y = 0; y < h; ++y)
                    for (int x = 0; x < w; ++x)
                        wrong += (got[static_cast<std::size_t>(y) * w + x] == 1) != reference_sample_inside(t, x, y, off);
                CHECK(wrong == 0);
            }
    // Offset 0 is Lab 3's cover_tile exactly.
    TriangleSetup s;
    REQUIRE(lab3::setup_triangle(tris[0], CullMode::none, s));
    CoverageMask a, b;
    const PixelRect tile{0, 0, 64, 64};
    CHECK(cover_sample(s, {0, 0}, tile, a) == lab3::cover_tile(s, tile, b));
    CHECK(a.rows == b.rows);
}

TEST_CASE("lab4.aa.coverage.shared_edges_through_samples", "[lab04][task:T2][points:3][extreme]") {
    // Vertices exactly on the samples of every pattern, edges through whole
    // rows of samples: every sample of every pixel is owned exactly once.
    const int w = 72, h = 30;  // two tiles side by side
    const SamplePattern patterns[] = {ordered_grid(2), ordered_grid(4), rotated_grid_4(), msaa4_pattern()};
    const char* names[] = {"ordered_grid(2)", "ordered_grid(4)", "rotated_grid_4()", "msaa4_pattern()"};
    for (int pat = 0; pat < 4; ++pat) {
        const SamplePattern& p = patterns[pat];
        for (int s = 0; s < p.count; ++s) {
            const FixedVec2 off = p.offset[static_cast<std::size_t>(s)];
            for (int cell : {1, 3}) {
                INFO(names[pat] << ", sample " << s << ": offset " << off.x << ", " << off.y << " (1/256 px), cell " << cell);
                const std::vector<int> got = sample_counts(mesh_through_samples(w, h, cell, off), w, h, off);
                REQUIRE(got.size() == static_cast<std::size_t>(w) * h);
                std::ostringstream first;
                int wrong = 0;
                for (std::size_t k = 0; k < got.size(); ++k)
                    if (got[k] != 1 && ++wrong <= 3)
                        first << "pixel (" << k % w << ", " << k / w << ")'s sample covered " << got[k] << " times; ";
                INFO(first.str());
                CHECK(std::all_of(got.begin(), got.end(), [](int c) { return c == 1; }));
            }
        }
    }
}

TEST_CASE("lab4.aa.coverage.smaller_than_sample_spacing", "[lab04][task:T2][points:2][extreme]") {
    // SSAA 4x4 samples are 1/4 px apart. A triangle 0.1 px across between
    // samples covers none of them; one around a single sample covers exactly it.
    const SamplePattern g = ordered_grid(4);
    const int w = 8, h = 8;
    // Pixel 3's samples sit at 3 + {1, 3, 5, 7}/8 = 3.125, 3.375, 3.625, 3.875 in x and y.
    const Tri between{px(3.65, 3.65), px(3.75, 3.65), px(3.65, 3.75)};
    const std::int64_t c = 3 * 256 + 32;  // 3.125 px: the sample at offset (-96, -96) of pixel (3, 3)
    const Tri around{FixedVec2{c - 10, c - 10}, FixedVec2{c + 12, c - 10}, FixedVec2{c - 10, c + 12}};
    long long total_between = 0, total_around = 0;
    for (int s = 0; s < g.count; ++s) {
        INFO("sample " << s << " of " << g.count);
        const FixedVec2 off = g.offset[static_cast<std::size_t>(s)];
        const std::vector<int> a = sample_counts({between}, w, h, off), b = sample_counts({around}, w, h, off);
        REQUIRE(a.size() == 64);
        REQUIRE(b.size() == 64);
        for (int i = 0; i < 64; ++i) {
            total_between += a[static_cast<std::size_t>(i)];
            total_around += b[static_cast<std::size_t>(i)];
            INFO("sample " << s << " (offset (" << off.x << ", " << off.y << ")/256 px) of pixel (" << i % 8 << ", " << i / 8
                           << ")");
            CHECK(a[static_cast<std::size_t>(i)] == reference_sample_inside(between, i % 8, i / 8, off));
            CHECK(b[static_cast<std::size_t>(i)] == reference_sample_inside(around, i % 8, i / 8, off));
        }
    }
    CHECK(total_between == 0);
    CHECK(total_around == 1);
    // Through the whole renderer: a pixel the tiny triangle misses keeps its colour bit for bit.
    FlatDraws d;
    d.add({between}, {1, 0, 0, 1}, w, h);
    RunReport r;
    const ImageF img = render_method(find_method("ssaa16"), d.draws, w, h, {0.1f, 0.2f, 0.3f, 1.0f}, CullMode::none, &r);
    CHECK(r.count(counters::samples_covered) == 0);
    CHECK(img.at(3, 3, 0) == 0.1f);
}

TEST_CASE("lab4.aa.resolve.average", "[lab04][task:T3][points:1]") {
    const std::vector<glm::vec4> four = {{0, 0, 0, 0}, {1, 1, 1, 1}, {0.5f, 0.25f, 0.75f, 1}, {0.25f, 0.5f, 0, 1}};
    // Sums of multiples of 1/16 and a division by 4: exact in any arithmetic.
    const glm::vec4 r = resolve(four);
    CHECK(r.x == 0.4375f);
    CHECK(r.y == 0.4375f);
    CHECK(r.z == 0.4375f);
    CHECK(r.w == 0.75f);
    // Equal samples give that colour back, for any count: exactly when summed in
    // double (the reference), within the stated tolerance (T3: 2⁻¹⁹ of the
    // colour, any summation order) otherwise.
    const glm::vec4 colour(0.1f, 0.7f, 1.0f / 3.0f, 0.9f);
    for (int n : {1, 3, 4, 7, 16}) {
        INFO(n << " equal samples");
        const std::vector<glm::vec4> same(static_cast<std::size_t>(n), colour);
        const glm::vec4 got = resolve(same);
        CHECK(resolves_to(&got.x, colour));
    }
    const std::vector<glm::vec4> three = {{0, 0, 0, 0}, {0, 0, 0, 0}, {1, 1, 1, 1}};
    CHECK(resolve_within(resolve(three).x, 1.0 / 3.0, 1.0 / 3.0));
    // The mean of random values whose sums round, for the counts a renderer uses
    // and odd ones, against the exact mean (a double sum of at most 16 of these
    // floats errs by < 2⁻⁴⁸, 2²⁹ times below the tolerance), within T3's
    // tolerance: any summation order, in float or double, passes.
    std::uint32_t seed = 12345u;
    auto next = [&seed] {
        seed = seed * 1664525u + 1013904223u;
        return static_cast<float>(seed >> 8) / 16777216.0f * 3.0f - 1.0f;
    };
    for (int n : {1, 2, 3, 4, 5, 8, 16}) {
        for (int trial = 0; trial < 50; ++trial) {
            std::vector<glm::vec4> v(static_cast<std::size_t>(n));
            for (glm::vec4& c : v) c = {next(), next(), next(), next()};
            double sum[4] = {0, 0, 0, 0}, abs_sum[4] = {0, 0, 0, 0};
            for (const glm::vec4& c : v)
                for (int ch = 0; ch < 4; ++ch) {
                    sum[ch] += c[ch];
                    abs_sum[ch] += std::abs(c[ch]);
                }
            const glm::vec4 got = resolve(v);
            for (int ch = 0; ch < 4; ++ch) {
                INFO(n << " samples, trial " << trial << ", channel " << ch << ": got " << got[ch] << ", exact mean "
                       << sum[ch] / n);
                REQUIRE(resolve_within(got[ch], sum[ch] / n, abs_sum[ch] / n));
            }
        }
    }
}

TEST_CASE("lab4.aa.resolve.no_black_edge", "[lab04][task:T3][points:4]") {
    // GAMES101's classic "black edge": two triangles of ONE colour share the
    // square's diagonal. Averaging each triangle's coverage fraction into the
    // pixel (without a colour per sample) leaves the seam pixels part
    // background — a dark line across the square. With a colour per sample
    // and one resolve at the end, every pixel whose samples are all inside the
    // square is the triangles' colour: exactly with the reference's double sum,
    // within T3's tolerance (2⁻¹⁹ of the colour) with any other summation — the
    // mistake below darkens a seam pixel by a quarter of the contrast or more.
    const int w = 32, h = 32;
    const Tri a{px(4.3, 4.3), px(27.7, 4.3), px(27.7, 27.7)}, b{px(4.3, 4.3), px(27.7, 27.7), px(4.3, 27.7)};
    const glm::vec4 colour{1.0f, 0.8f, 0.2f, 1.0f}, background{0, 0, 0, 1};
    FlatDraws d;
    d.add({a, b}, colour, w, h);
    for (const char* name : {"msaa4", "ssaa4", "ssaa16", "ssaa-rgss4"}) {
        INFO(name);
        const Method m = find_method(name);
        const SamplePattern p = pattern_of(m);
        const ImageF img = render_method(m, d.draws, w, h, background, CullMode::none);
        int inside = 0, seam = 0, wrong = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                bool all = true, in_a = false, in_b = false;
                for (int s = 0; s < p.count; ++s) {
                    const FixedVec2 off = p.offset[static_cast<std::size_t>(s)];
                    const bool sa = reference_sample_inside(a, x, y, off), sb = reference_sample_inside(b, x, y, off);
                    all = all && (sa || sb);
                    in_a = in_a || sa;
                    in_b = in_b || sb;
                }
                if (!all) continue;
                ++inside;
                seam += in_a && in_b;
                wrong += !resolves_to(img.pixel(x, y), colour);
            }
        CHECK(inside > 400);
        CHECK(seam > 20);  // pixels the diagonal cuts: where the mistake would show
        CHECK(wrong == 0);
    }
    // The mistake itself (written here, from your cover_sample): blend each
    // triangle's coverage fraction into the pixel. The seam comes out dark.
    const SamplePattern p = msaa4_pattern();
    ImageF wrong_img(w, h, 4);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int c = 0; c < 4; ++c) wrong_img.at(x, y, c) = background[c];
    for (const Tri& t : {a, b}) {
        INFO((t == a ? "triangle a" : "triangle b"));
        TriangleSetup s;
        REQUIRE(lab3::setup_triangle(t, CullMode::none, s));
        std::vector<int> n(static_cast<std::size_t>(w) * h, 0);
        CoverageMask m;
        for (int k = 0; k < 4; ++k) {
            cover_sample(s, p.offset[static_cast<std::size_t>(k)], {0, 0, w, h}, m);
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) n[static_cast<std::size_t>(y) * w + x] += m.covered(x, y);
        }
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const float f = static_cast<float>(n[static_cast<std::size_t>(y) * w + x]) / 4.0f;
                for (int c = 0; c < 3; ++c) wrong_img.at(x, y, c) += f * (colour[c] - wrong_img.at(x, y, c));
            }
    }
    // On the diagonal, well inside the square: the mistake is darker.
    CHECK(wrong_img.at(16, 16, 0) < 0.95f * colour[0]);
}

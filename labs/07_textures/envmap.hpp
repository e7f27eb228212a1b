#pragma once
// Lab 7 — part 2, texture applications (Application of Texture): environment
// maps (环境光贴图). The contract; bodies in labs/07_textures/envmap.cpp.
//
// 「Application of Texture › Environment Map」: "记录场景中的环境光" — the light
// arriving from every direction, stored as a texture indexed by DIRECTION.
// Two parameterisations, as the notes give them:
//   Spherical (lat-long) map  "球面展开会发生拉伸, 导致畸变"       T15, T16
//   Cube map                  "扭曲更少, 但是 Need dir->face computation"  T17, T18
// and their use: a mirror reflects the environment (T19; the renderer's
// background is the map looked up along each pixel's view ray).
//
// Conventions (docs/conventions.md, "Environment maps"):
//   * World axes: +y up. A direction need not be unit length; a zero or
//     non-finite direction is treated as −z (the default camera's forward),
//     so every lookup returns a defined colour, never NaN.
//   * Lat-long: an equirectangular W × H image (usually W = 2H). uv follows the
//     texture convention of textures.hpp (v up, row 0 = bottom row):
//         u = ½ + atan2(d.x, −d.z) / 2π     (−z is the image centre u = ½,
//                                            +x is u = ¾, +z the seam u = 0 ≡ 1)
//         v = ½ + asin(d.y) / π             (+y, the zenith, is the TOP row v = 1)
//     i.e. longitude φ = 2π(u − ½) measured from −z toward +x, latitude
//     θ = π(v − ½). Seen from inside, the picture is not mirrored: looking
//     along −z, +x is to the right and u grows to the right.
//   * Cube map: six N × N square faces in the order +X, −X, +Y, −Y, +Z, −Z
//     (face index 0..5), selected and projected with OpenGL's table (the
//     OpenGL 4.6 spec, §8.13, "Cube Map Texture Selection"):
//         major axis  face  sc    tc    ma
//         +x          0     −z    −y    x
//         −x          1     +z    −y    x
//         +y          2     +x    +z    y
//         −y          3     +x    −z    y
//         +z          4     +x    −y    z
//         −z          5     −x    −y    z
//     s = ½(sc/|ma| + 1), t = ½(tc/|ma| + 1). OpenGL's t runs DOWN a side face
//     (tc = −y); our images have v up, so the face uv is (u, v) = (s, 1 − t):
//     a face image then looks upright (the top row toward +y for the side faces)
//     when seen from the cube's centre. Ties between axes go to x, then y:
//     |x| ≥ |y| and |x| ≥ |z| → ±X; else |y| ≥ |z| → ±Y; else ±Z.
//   * Face files: <dir>/px.<ext> nx py ny pz nz (ext = exr, hdr or png), the
//     picture upright as seen from inside (the usual "cross" layout's faces).
#include <array>
#include <filesystem>
#include <string>

#include <glm/glm.hpp>

#include "07_textures/textures.hpp"

namespace rasterlab::lab7 {

// ============================================================================
// Lab7.T15 — T16: the spherical (lat-long) environment map
// ============================================================================

// Lab7.T15a — direction → lat-long uv, the formulas of the conventions above.
// 「Application of Texture › Spherical Environment Map」: "球心: 世界中心" — the map
// is indexed by direction only. d need not be unit; zero/non-finite d → the uv of −z,
// (0.5, 0.5). |d.y|/|d| is clamped to 1 before asin. u ∈ [0, 1), v ∈ [0, 1].
// Tests: hand values for ±x, ±y, ±z; round trip with T15b to 1e-12 away from
// the poles; the poles give v = 0, 1 for any u [extreme].
glm::dvec2 latlong_uv(const glm::dvec3& d);

// Lab7.T15b — lat-long uv → unit direction (the inverse of T15a):
//     φ = 2π(u − ½), θ = π(v − ½),  d = (cos θ sin φ, sin θ, −cos θ cos φ).
// Tests: round trip with T15a; ±x, ±y, ±z by hand.
glm::dvec3 latlong_direction(const glm::dvec2& uv);

// Lab7.T16 — the solid angle (立体角) of row j of a W × H lat-long map,
// per texel: the band between latitudes θ0 = π(j/H − ½) and θ1 = π((j+1)/H − ½)
// has area 2π(sin θ1 − sin θ0) steradians, shared by W texels:
//     Ω_j = 2π (sin θ1 − sin θ0) / W.
// It shrinks toward the poles ("球面展开会发生拉伸"): the pole row's texels cover
// 2π(1 − cos(π/H))/W ≈ π³/(W H²), the equator row's (H even, j = H/2)
// 2π sin(π/H)/W, a ratio of exactly cot(π/2H) ≈ 2H/π: the same number of texels
// is spent on a tiny solid angle at the poles (oversampled, each texel a thin
// sliver of the sphere) as on a wide band at the equator (the distortion). The distortion figure plots
// Ω_j / (4π / (W H)) (1 = uniform) per row. Returns 0 for j outside 0..H−1.
// Tests: Σ_j W·Ω_j = 4π to 1e-12; symmetry j ↔ H−1−j; the equator/pole ratio
// matches its closed form.
double latlong_texel_solid_angle(int j, int W, int H);

// ============================================================================
// Lab7.T17 — T18: the cube map
// ============================================================================

enum class CubeFace { px = 0, nx = 1, py = 2, ny = 3, pz = 4, nz = 5 };

struct CubeCoord {
    int face = 5;            // 0..5 in the order +X, −X, +Y, −Y, +Z, −Z
    glm::dvec2 uv{0.5};      // (s, 1 − t) of OpenGL's table, in [0, 1]²
};

// Lab7.T17a — direction → face and uv ("dir->face computation"): the major axis
// (largest |component|, ties as in the conventions), then the table above.
// Zero/non-finite d → face −Z, uv (0.5, 0.5).
// Tests: the six axes give their face's centre; the table's orientation for
// each face (d = major + 0.5·sc-axis lands at s = 0.75); ties at edges and corners.
CubeCoord cube_coord(const glm::dvec3& d);

// Lab7.T17b — the inverse: the point of the cube [−1, 1]³ at (face, uv),
// i.e. ma = 1 along the face's axis and sc = 2u − 1, tc = 1 − 2v (NOT
// normalized). uv outside [0, 1] extends the face's plane beyond its edge,
// which T18 uses to reach the neighbouring face.
// Tests: round trip with T17a on every face.
glm::dvec3 cube_direction(int face, const glm::dvec2& uv);

// Six square faces of equal size N, linear RGBA, indexed by face.
struct CubeMap {
    std::array<ImageF, 6> faces;
    int size() const { return faces[0].width(); }
};

// Lab7.T18 — a bilinear cube-map lookup WITH SEAM HANDLING (seamless filtering).
// Per face, exactly T4's bilinear footprint: s = u·N − ½, i0 = floor(s), a = s − i0
// (the same along t with v). A tap (i, j) inside 0..N−1 is fetched from the face.
// A tap outside ONE edge (i or j out of range, not both) is fetched from the
// neighbouring face: its texel centre, on the face's plane extended,
// cube_direction(face, ((i+½)/N, (j+½)/N)), is projected again with cube_coord
// and the NEAREST texel there is taken (indices clamped to 0..N−1).
// A tap outside TWO edges (beyond a corner, where no texel exists: three faces
// meet) is replaced by the mean of the footprint's other three taps.
// Consequences (what the tests check):
//   * at a point on an edge, both faces return the same value (the mean of the
//     two edge texels facing each other), so the lookup is continuous across
//     edges (a plain clamp per face jumps there);
//   * at a cube corner, d = (±1, ±1, ±1), the value is the mean of the three
//     corner texels, whichever face d is assigned to;
//   * a constant map returns the constant everywhere.
// Empty faces → (0,0,0,0). Faces must be square and of one size (checked by
// load_environment_map / make_cube_map; here assumed).
Texel sample_cube(const CubeMap& cube, const glm::dvec3& d);

// Given (not a task): the same footprint with each face CLAMPED at its own
// edges (no neighbour lookups) — what "seams" look like; for the figure and tests.
Texel sample_cube_clamped(const CubeMap& cube, const glm::dvec3& d);

// ============================================================================
// Lab7.T19 — reflections
// ============================================================================

// Lab7.T19 — the mirror direction of a view ray. `incident` points FROM the eye
// TO the surface point (the view ray's direction), n is the unit surface normal:
//     r = i − 2 (i·n) n        (the law of reflection; Lab6.T8's reflect_direction
//                               is the same with l = −i pointing away)
// The environment map is then looked up along r ("环境光贴图" at infinity: the
// point's position does not matter, only r). Returns r with |r| = |i| for unit n.
// Tests: normal incidence returns −i; grazing returns i; |r| = |i|; the angle
// with n is preserved.
glm::dvec3 reflect_incident(const glm::dvec3& incident, const glm::dvec3& n);

// ============================================================================
// Given (not tasks): loading and a single lookup interface for the renderer
// ============================================================================

// An environment map: a lat-long image OR a cube map.
struct EnvironmentMap {
    enum class Kind { latlong, cube } kind = Kind::latlong;
    ImageF latlong;   // W × H, linear RGBA (kind == latlong)
    CubeMap cube;     // (kind == cube)
    std::string source;  // the file or directory it came from

    // The radiance arriving from direction d (d need not be unit): lat-long →
    // T15a + bilinear (T4, u repeat, v clamp); cube → T17a + T18.
    Texel sample(const glm::dvec3& d) const;
};

// A lat-long EXR/HDR/PNG file (PNG is sRGB-decoded; EXR/HDR are linear), or a
// directory holding the six faces px nx py ny pz nz with one extension among
// exr, hdr, png. Throws InputError naming the file and the reason: missing
// file or face, not square, faces of different sizes, a lat-long image that is
// empty.
EnvironmentMap load_environment_map(const std::filesystem::path& path);

// A cube map from six faces (checks: square, one size; InputError "cube map: ...").
CubeMap make_cube_map(std::array<ImageF, 6> faces);

// A cube map of size N whose texel at each face's texel centre is f(unit direction);
// and a lat-long map W × H likewise. For tests, figures and procedural skies.
template <class F>
CubeMap cube_map_from(int N, F f) {
    std::array<ImageF, 6> faces;
    for (int k = 0; k < 6; ++k) {
        faces[static_cast<std::size_t>(k)] = ImageF(N, N, 4, 1.0f);
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i) {
                const glm::dvec3 d = glm::normalize(cube_direction(k, {(i + 0.5) / N, (j + 0.5) / N}));
                const Texel t = f(d);
                float* p = faces[static_cast<std::size_t>(k)].pixel(i, j);
                for (int c = 0; c < 4; ++c) p[c] = t[c];
            }
    }
    return make_cube_map(std::move(faces));
}

template <class F>
ImageF latlong_map_from(int W, int H, F f) {
    ImageF out(W, H, 4, 1.0f);
    for (int j = 0; j < H; ++j)
        for (int i = 0; i < W; ++i) {
            const Texel t = f(latlong_direction({(i + 0.5) / W, (j + 0.5) / H}));
            float* p = out.pixel(i, j);
            for (int c = 0; c < 4; ++c) p[c] = t[c];
        }
    return out;
}

// A procedural sky used by the figures and the renderer's tests: a blue
// gradient above the horizon, a brown ground below, a warm sun disc toward
// (0.4, 0.5, −0.75), and a coarse grid of meridians/parallels every 30°
// (so distortion and reflections are visible). Linear RGBA, alpha 1.
Texel procedural_sky(const glm::dvec3& unit_d);

}  // namespace rasterlab::lab7

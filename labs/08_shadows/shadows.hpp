#pragma once
// Lab 8 — shadow mapping (阴影映射): the contract.
//
// Read this file top to bottom: it is the whole task. Every function below is
// yours to write in labs/08_shadows/shadows.cpp; each opens with its contract,
// the section of the lecture notes it follows (「chapter › heading」), a task
// tag `Lab8.Tn` (the handout docs/labs/08-shadows.md and the TODOs in
// shadows.cpp use the same tags) and what the tests check.
//
// The notes (「纹理映射 › shadow mapping › 步骤」): "the points NOT in shadow
// must be seen both by the light and by the camera":
//   Pass 1  — render from the light: a depth image (no colour) seen from the
//             light; T1–T3 choose the light's camera per light type, the given
//             depth pass (depth_pass.hpp: Lab 3's front end + Lab 5's depth
//             plane and depth test, NO colour buffer) draws it;
//   Pass 2A — render from the eye: the ordinary image with depth (Labs 3–7);
//   Pass 2B — project to the light: every shaded point P is projected into the
//             light's depth image (T4) and compared (T6, with T5's bias; T7
//             averages k×k comparisons: PCF).
// shadow_shader.hpp multiplies each light's DIRECT terms (diffuse + specular,
// not ambient, not emissive) by that light's visibility.
//
// The light-space depth convention (docs/conventions.md, "Shadow maps"):
//   shadow coordinate sc = (x_ndc·½ + ½, y_ndc·½ + ½, (1 − z_ndc)·½) with
//   Lab 2's NDC (near → z_ndc = +1). sc.xy ∈ [0,1]² is the position in the map
//   (texel (i, j) covers [i/W, (i+1)/W) × [j/H, (j+1)/H), row 0 = bottom, as
//   Lab 2's viewport puts pixel (i, j)); sc.z is Lab 5's WINDOW DEPTH
//   d = (1 − z_ndc)/2: near plane 0, far plane 1, smaller = nearer — exactly
//   what the depth pass stores (the map is cleared to 1 = the far plane). In
//   OpenGL terms (GLM's NDC z_gl = −z_ndc) it is (P_gl.xyz/w)·½ + ½, the
//   llvmpipe benchmark's sc.
// The outside rule: a point whose sc is not inside [0,1]³ (outside the light's
// frustum, behind a perspective light, or not finite) is LIT: visibility 1.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace rasterlab::lab8 {

// ============================================================================
// The light's camera
// ============================================================================

enum class LightProjection { orthographic, perspective };

// A camera at the light. Matrices in Lab 2's convention (clip = proj·view,
// w > 0 in front, NDC z = +1 at the near plane): proj = S_z·GLM's matrix with
// S_z = diag(1, 1, −1, 1) (docs/conventions.md, "Relation to GLM").
struct LightCamera {
    LightProjection kind = LightProjection::perspective;
    glm::dmat4 view{1.0};  // world → light view: glm::lookAt(eye, centre, up)
    glm::dmat4 proj{1.0};  // light view → clip
    glm::dmat4 clip{1.0};  // proj · view: world → clip
    // The frustum, in GLM's terms: orthographic → proj = S_z·glm::ortho(l, r, b, t, near, far);
    // perspective → proj = S_z·glm::perspective(fovy, 1, near, far) (l..t unused).
    double l = 0, r = 0, b = 0, t = 0;
    double fovy = 0;
    double near = 0, far = 0;  // distances along the light's view axis, near < far
};

// An axis-aligned box (world space): what a directional light's camera must see.
struct Box {
    glm::dvec3 lo{0.0}, hi{0.0};
};

// The up vector every light camera uses for a view direction d (unit):
// (0, 1, 0), or (0, 0, 1) when |d.y| > 0.99 (nearly vertical light: +Y is
// then almost parallel to d and lookAt would be ill-conditioned).
inline glm::dvec3 light_up(const glm::dvec3& d) {
    return std::abs(d.y) > 0.99 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
}

// ============================================================================
// Lab8.T1 — directional light: an orthographic camera fitted to the scene
// ============================================================================

// Lab8.T1 — the light's camera for a directional light.
// 「纹理映射 › shadow mapping › 步骤 › Pass1: Render from Light」: a directional
// light has no position, its rays are parallel: the view from the light is an
// ORTHOGRAPHIC projection along the light's direction. What it must cover is
// chosen by the program: `box` = the bounds of the receivers that can be seen
// AND of the casters (a caster outside the box cannot shadow anything in it
// only if it is not between the light and the box: the renderer passes casters
// and receivers together). The fit:
//   d̂ = normalize(direction) (the way the light travels), c = box centre,
//   R = half the box diagonal (the bounding sphere's radius), but at least
//   1e-6·max(1, |c.x|, |c.y|, |c.z|) (a box of one point keeps a size that
//   double can resolve at its position),
//   view = glm::lookAt(c − R·d̂, c, light_up(d̂));
//   transform the 8 corners of the box by view: l, r = min, max of x; b, t =
//   min, max of y; near = −(max z), far = −(min z) (view looks down −z);
//   pad every range by pad = 1e-3·R on both sides (so a surface
//   exactly on the box is not clipped and a flat box has near < far);
//   proj = S_z·glm::ortho(l, r, b, t, near, far) (= Lab 2's m_ortho with
//   z = −near, −far); clip = proj·view; fill l, r, b, t, near, far; fovy = 0.
// Why the box and not the view frustum: a tighter box means more texels per
// metre (resolution is the notes' "Quality depends on shadow map resolution");
// the box of what is visible + what casts onto it is the smallest that still
// contains every occluder between the light and a visible receiver.
// Errors: InputError("directional_light_camera", …) when direction is zero or
// not finite, or the box is not finite or lo > hi on an axis.
// Tests: against GLM (lookAt and ortho as above); all 8 corners land inside
// [0,1]³ and the fit is tight (each face of [0,1]² and the depth range is
// touched by a corner within the pad); a flat box; a vertical light.
LightCamera directional_light_camera(const glm::dvec3& direction, const Box& box);

// ============================================================================
// Lab8.T2 — spot light: a perspective camera with the cone's outer angle
// ============================================================================

// Lab8.T2 — the light's camera for a spot light at `position` shining along
// `direction`, with KHR_lights_punctual's outer cone angle (half angle, radians).
// 「… › Pass1: Render from Light」: a light at a point sees in perspective.
//   d̂ = normalize(direction);
//   view = glm::lookAt(position, position + d̂, light_up(d̂));
//   fovy = 2·outer_cone (the cone fits the square map's inscribed circle);
//   proj = S_z·glm::perspective(fovy, 1, near, far); clip = proj·view.
// Errors: InputError("spot_light_camera", …) when direction is zero or not
// finite, position not finite, outer_cone not in (0, 1.55] (a cone of 89° or
// more cannot be one perspective image: use the point light's cube), or not
// 0 < near < far (finite).
// Tests: against GLM; the benchmark's light matrix perspective(90°, 1, 1, 20)·
// lookAt((3,5,2), (0,0.5,0), (0,1,0)) is spot_light_camera with a 45° cone;
// the cone's edge lands on the map's edge.
LightCamera spot_light_camera(const glm::dvec3& position, const glm::dvec3& direction, double outer_cone, double near,
                              double far);

// ============================================================================
// Lab8.T3 — point light: a cube of six 90° faces
// ============================================================================

// The faces of a cube shadow map, in OpenGL's cube-map order.
enum CubeFace : int { pos_x = 0, neg_x = 1, pos_y = 2, neg_y = 3, pos_z = 4, neg_z = 5 };

// Each face's view axis and up vector (OpenGL's cube-map convention):
//   +X: axis (1,0,0),  up (0,−1,0)     −X: axis (−1,0,0), up (0,−1,0)
//   +Y: axis (0,1,0),  up (0,0,1)      −Y: axis (0,−1,0), up (0,0,−1)
//   +Z: axis (0,0,1),  up (0,−1,0)     −Z: axis (0,0,−1), up (0,−1,0)
inline constexpr std::array<std::array<double, 6>, 6> kCubeFaces{{
    {1, 0, 0, 0, -1, 0},
    {-1, 0, 0, 0, -1, 0},
    {0, 1, 0, 0, 0, 1},
    {0, -1, 0, 0, 0, -1},
    {0, 0, 1, 0, -1, 0},
    {0, 0, -1, 0, -1, 0},
}};

// Lab8.T3a — which face of the cube a direction d (from the light to the
// point) falls on: the axis of the largest |component| (the major axis), its
// sign giving + or −. Ties (d on an edge or a corner of the cube): X wins over
// Y, Y over Z, i.e. X when |x| ≥ |y| and |x| ≥ |z|, else Y when |y| ≥ |z|,
// else Z. Sign: negative when the component is < 0, positive otherwise.
// d = 0 or not finite → −1 (no face: the caller treats the point as lit).
// 「… › Pass1」 (a point light sees in every direction: six 90° perspectives
// whose frusta tile the sphere of directions).
// Tests: the six axes; edges and corners by the tie rule; every direction
// projects inside [0,1]² of the face chosen; zero and NaN → −1.
int cube_face(const glm::dvec3& d);

// Lab8.T3b — the camera of one cube face: view = glm::lookAt(position,
// position + axis, up) from kCubeFaces[face], fovy = π/2, aspect 1,
// proj = S_z·glm::perspective(π/2, 1, near, far).
// Errors: InputError("point_light_face_camera", …) for a face outside 0..5,
// position not finite, or not 0 < near < far (finite).
// Tests: against GLM per face; a point on face f's axis lands at sc.xy =
// (½, ½) of face f; the six frusta cover every direction (with T3a).
LightCamera point_light_face_camera(const glm::dvec3& position, int face, double near, double far);

// ============================================================================
// Lab8.T4 — pass 2B: project a point into the light's depth image
// ============================================================================

struct ShadowCoord {
    glm::dvec3 sc{0.0};   // (map x, map y, window depth), see the file comment
    bool inside = false;  // w > 0, all finite and sc ∈ [0,1]³ (inclusive)
};

// Lab8.T4 — c = clip·(P, 1); when c.w > 0: sc = (c.x/c.w·½ + ½, c.y/c.w·½ + ½,
// (1 − c.z/c.w)·½), inside = every component finite and in [0, 1]. c.w ≤ 0
// or not finite: inside = false (sc then unspecified).
// 「… › 步骤 › Pass2B: Project to light」: "Project visible points in eye
// view back to light source".
// Tests: the near and far planes give sc.z = 0 and 1; the frustum's corners;
// against the benchmark's formula with GLM's matrix; behind the light and
// NaN → not inside.
ShadowCoord shadow_coord(const glm::dmat4& clip, const glm::dvec3& P);

// ============================================================================
// The depth image of pass 1 (filled by depth_pass.hpp)
// ============================================================================

// A depth image seen from a light: width × height floats, window depth (near
// 0, far 1), depth[j·width + i] = texel (i, j), row 0 = bottom. Cleared to 1.
struct ShadowMap {
    LightCamera camera;
    int width = 0, height = 0;
    std::vector<float> depth;
    float at(int i, int j) const { return depth[static_cast<std::size_t>(j) * static_cast<std::size_t>(width) + static_cast<std::size_t>(i)]; }
};

// ============================================================================
// Lab8.T5 — depth bias (深度偏移): constant and slope-scaled
// ============================================================================

// The bias of a comparison, in window-depth units of the light's map (the
// same units as sc.z: for an orthographic light one unit is far − near scene
// units; for a perspective light depth is a hyperbola in distance, so a
// constant bias is a distance that grows with the square of the distance).
struct ShadowBias {
    float constant = 0.005f;  // c
    float slope = 0.0f;       // s: times tan θ, θ = the angle between the normal and the light
    float max = 0.05f;        // the clamp
};

// Lab8.T5 — bias = min(max, c + s·tan θ), cos θ = n·l (unit normal, unit
// direction to the light), tan θ = √(1 − cos²θ)/cos θ.
// 「… › 问题 › 数值精度问题」: "Involves equality comparison of floating point
// depth values means issues of scale, bias, tolerance". A surface compared
// with its own depth image differs from the stored depth by up to about half
// a texel times the depth slope, which is tan θ times the texel size: the
// slope-scaled term removes 自遮挡 (shadow acne) at grazing light with a small
// c; too large a bias detaches the shadow from its caster (peter-panning).
// cos θ ≤ 0 (the surface faces away from the light, or is exactly grazing) or
// NaN → max. cos θ > 1 (rounding) counts as 1.
// Errors: InputError("depth_bias", …) when c, s or max is negative or not
// finite, or max < c.
// Tests: s = 0 gives c; tan 45° = 1 gives c + s; the clamp at grazing angles;
// facing away and NaN → max [extreme].
float depth_bias(const ShadowBias& bias, double cos_theta);

// ============================================================================
// Lab8.T6 — the single-tap comparison (the notes' hard shadow)
// ============================================================================

// Lab8.T6 — visibility of a point with shadow coordinate s: 1 = lit, 0 = in
// shadow.
// 「… › Pass2B: Project to light」: the point is lit when its depth seen from
// the light is not farther than what the light saw there:
//   not s.inside → 1 (the outside rule);
//   texel i = min(W − 1, floor(sc.x·W)), j = min(H − 1, floor(sc.y·H))
//   (nearest: GL_NEAREST; sc.x = 1 is the last texel);
//   vis = (sc.z − bias > map.at(i, j)) ? 0 : 1, in double.
// Tests: a map of one depth: points in front, behind and within the bias;
// texel selection at texel edges and at sc = 1; outside → 1; a 1×1 map
// [extreme].
float shadow_test(const ShadowMap& map, const ShadowCoord& s, float bias);

// ============================================================================
// Lab8.T7 — percentage-closer filtering (PCF)
// ============================================================================

// Lab8.T7 — PCF k×k (k odd, 1..7): the FRACTION of the k² texels around the
// point that pass T6's comparison (not the comparison of an averaged depth:
// averaging depths across an edge gives a depth no surface has).
//   not s.inside → 1;
//   (i, j) as T6, r = (k − 1)/2; for every (i + a, j + b), a, b ∈ [−r, r],
//   the texel index clamped to [0, W − 1] × [0, H − 1] (clamp to edge);
//   vis = (number of taps with NOT (sc.z − bias > depth)) / k².
// k = 1 is T6. Result in [0, 1], in steps of 1/k².
// PCF is NOT a penumbra (半影): the notes' shadow mapping gives "只能点光源、
// 硬阴影"; PCF blurs the hard edge by a fixed number of TEXELS, whatever the
// distance between caster and receiver and whatever the light's size. A real
// area light's penumbra widens with that distance.
// Errors: InputError("pcf", …) when k is not 1, 3, 5 or 7.
// Tests: on a straight shadow edge (a map whose left columns are occluded)
// the value equals the analytic coverage fraction (lit columns)/k at every
// offset from the edge; monotone across the edge; k = 1 equals T6; edges of
// the map; invalid k.
float pcf(const ShadowMap& map, const ShadowCoord& s, float bias, int k);

}  // namespace rasterlab::lab8

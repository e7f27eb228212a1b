#pragma once
// Lab 2 — viewing (观测变换 and 投影变换): the contract.
//
// Read this file top to bottom: it is the whole task. Every function below is
// yours to write in labs/02_viewing/viewing.cpp; each opens with
//   * its contract (inputs, outputs, and what it does on edge cases),
//   * the section of the lecture notes it follows (「chapter › heading」),
//   * a task tag `Lab2.Tn` (the handout docs/labs/02-viewing.md and the TODOs in
//     viewing.cpp use the same tags — grep for them),
//   * what the tests check.
//
// The chain this lab builds (every matrix acts on column vectors, right to left):
//
//   p_screen = M_viewport · (1/w) · M_clip · M_view · M_model · p_local
//
// Conventions (docs/conventions.md explains each; the tests pin each):
//   * FLOAT types (glm::mat4, glm::vec3): the renderer of Lab 3 uses these
//     matrices in float. Compute however you like (double inside is fine); the
//     tests compare with double-precision GLM references and allow for float
//     rounding (about 1e-6 relative), except where a test says otherwise.
//   * GLM matrices are COLUMN-major: M[c][r] is column c, row r. The maths
//     "M_ij" (row i, column j) is M[j][i]. glm::mat4 m(1.0f) is the identity.
//   * Right-handed world. The camera sits at the origin, looks down −Z, up is +Y
//     (notes: "The origin, up at Y, look at −Z").
//   * n and f are the z COORDINATES of the near and far planes, as in the notes:
//     both negative, n > f ("越远z值越小"). For a camera with near distance 0.1
//     and far distance 100 pass n = −0.1, f = −100.
//   * NDC is [−1, 1]³ with the NEAR plane at z = +1 and the far plane at −1 (the
//     notes' matrices; OpenGL/GLM put near at −1: see m_clip for the exact
//     relation). So in NDC and screen space a LARGER z is CLOSER to the camera.
//   * Bad input (a zero vector, n ≥ 0, fovY outside (0, π), a NaN) throws
//     rasterlab::InputError whose where() is the function's name and whose
//     reason says what is wrong ("gaze is parallel to up"). Never return NaN.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "rasterlab/scene.hpp"

namespace rasterlab::lab2 {

// ============================================================================
// Part A — model and view (观测变换: Model 变换, View 变换)
// ============================================================================

// Lab2.T1 — the model matrix of a glTF node (局部坐标系 → 世界坐标系).
// 「Viewing（观测）变换 › Model（模型）变形」
//
// model_matrix(t, q, s) = T(t) · R(q) · S(s): scale first, then rotate, then
// translate (glTF's order; the notes: 先线性变换再平移). R(q) is the rotation of
// the quaternion q = (w, x, y, z) — write it with your Lab 1 quat_to_matrix
// (rasterlab::lab1, double precision); q need not be unit (Lab 1's formula
// handles any non-zero q), the zero quaternion throws (Lab 1's InputError).
// A zero scale component is allowed (glTF uses it to hide a node); the result
// is then singular, not an error.
// model_matrix(node) returns node.matrix when the file gave one (glTF: a node
// has either a matrix or TRS), otherwise model_matrix(translation, rotation,
// scale). This is the node's LOCAL matrix; a child's world matrix is
// parent_world · model_matrix(child) (the renderer walks the tree).
// Non-finite translation / rotation / scale → InputError("model_matrix", …).
// Tests: vs glm::translate · glm::mat4_cast · glm::scale; the order (a point is
// scaled before it is rotated, rotated before it is translated); a node's own
// matrix is returned unchanged; several scene-like nodes (hidden).
glm::mat4 model_matrix(const glm::vec3& translation, const glm::quat& rotation, const glm::vec3& scale);
glm::mat4 model_matrix(const Node& node);

// Lab2.T2 — the view matrix (视图变换): move the camera to the origin, looking
// down −Z with +Y up, and every object with it.
// 「Viewing（观测）变换 › view（视图）变换」 and 「相机摆放通用做法」
//
// eye = camera position e, gaze = look-at direction g (any length), up = t (any
// length, need not be perpendicular to g). Follow the notes exactly:
//   M_view = R_view · T_view,   T_view = translate(−e)
//   ĝ = g/‖g‖;  t̂ = normalise(t − (t·ĝ)ĝ)   (Gram–Schmidt: the notes assume t ⟂ g;
//                                             real cameras give "world up")
//   R_view is hard to write (难以写出), its inverse is easy (先写逆变换): R_view⁻¹
//   takes X → ĝ×t̂, Y → t̂, Z → −ĝ, so its COLUMNS are ĝ×t̂, t̂, −ĝ. A rotation's
//   inverse is its transpose (正交矩阵): R_view = (R_view⁻¹)ᵀ.
// Then M_view maps e → origin, e + g → (0, 0, −‖g‖), ĝ → −Z, t̂ → +Y, ĝ×t̂ → +X.
// Errors (InputError "view_matrix"): gaze = 0 → "gaze is the zero vector";
// up = 0 → "up is the zero vector"; gaze parallel or antiparallel to up — the
// part of t̂ perpendicular to ĝ has length ‖ĝ×t̂‖ < kParallelSine (the angle
// between them is below ~1e-6 rad, or within it of π) → "gaze is parallel to
// up"; a NaN or infinity anywhere → "… is not finite".
// Relation to GLM (tested): view_matrix(e, g, t) == glm::lookAtRH(e, e + g, t).
// Tests: the images of e, e + g, the camera axes; orthonormal rotation block
// with det +1; an up that is not perpendicular to gaze; vs glm::lookAtRH;
// parallel, antiparallel, nearly parallel (1e-8 rad) and zero vectors throw
// with a clear message [extreme]; 1e-3 rad from parallel still works.
inline constexpr float kParallelSine = 1e-6f;
glm::mat4 view_matrix(const glm::vec3& eye, const glm::vec3& gaze, const glm::vec3& up);

// ============================================================================
// Part B — projection (投影变换)
// ============================================================================

// Lab2.T3 — orthographic projection (正交投影).
// 「Projection (投影) 变换 › 正交投影」
//
// Maps the cuboid [l, r] × [b, t] × [f, n] to the canonical cube [−1, 1]³:
// x = l → −1, x = r → +1, y = b → −1, y = t → +1, z = n (near) → +1,
// z = f (far) → −1. Write it in the notes' two-factor form
//   M_ortho = Scale(2/(r−l), 2/(t−b), 2/(n−f)) · Translate(−(r+l)/2, −(t+b)/2, −(n+f)/2)
// (centre the cuboid, then scale it). Its last row is (0, 0, 0, 1): w stays 1.
// Requires finite l < r, b < t, f < n (any signs; an orthographic camera may
// have n = 0). Otherwise InputError("m_ortho", "need l < r" / …).
// Relation to GLM (tested): m_ortho(l, r, b, t, n, f)
//   == diag(1, 1, −1, 1) · glm::orthoRH_NO(l, r, b, t, −n, −f)
// (same x, y; z negated, because GLM maps the near plane to −1).
// Tests: hand-derived entries; the 8 corners of the cuboid land on the 8 corners
// of the cube; the identity above; empty or inverted ranges throw.
glm::mat4 m_ortho(float l, float r, float b, float t, float n, float f);

// Lab2.T4 — the squish (挤压) of the frustum (视锥) into the cuboid.
// 「Projection (投影) 变换 › 透视投影 › M_persp→ortho 推导」
//
//   M_persp→ortho = [ n 0  0   0  ]
//                   [ 0 n  0   0  ]
//                   [ 0 0 n+f −nf ]
//                   [ 0 0  1   0  ]
// (rows as printed; in GLM, m[3][2] = −nf and m[2][3] = 1). After dividing by
// w = z it maps (x, y, z) to (n·x/z, n·y/z, n + f − n·f/z) (相似三角形):
//   (1) every point of the near plane is unchanged (近平面不变),
//   (2) every point of the far plane keeps z = f (远平面z值不变),
//   (3) the far plane's centre (0, 0, f) is unchanged (远平面中点不变).
// The third row (0, 0, A, B) follows from (1) A·n + B = n² and (2) A·f + B = f².
// ERRATUM (docs/errata.md): the notes solve it "通过(2),(3)", but for this row
// (2) and (3) are the same equation; (1) is the one that pins A = n + f.
// Requires finite f < n < 0 (InputError "m_persp_to_ortho": "n must be
// negative (the z of the near plane; the camera looks down −z)", "need f < n").
// Tests: rules (1)–(3) on several points; the image of a general point.
glm::mat4 m_persp_to_ortho(float n, float f);

// Lab2.T4 — where the squish takes a point's z, after the division by w:
//   z' = n + f − n·f / z.
// The notes' open question (进行挤压后在近平面和远平面之间的点会怎么移动？待补) —
// the answer, derived in the handout: z' − z = −(z − n)(z − f)/z, which is < 0
// for every f < z < n < 0, so EVERY point strictly between the planes moves
// toward the FAR plane; z' = z exactly at z = n and z = f; the largest move,
// (√|f| − √|n|)², happens at z = −√(n·f). The map is increasing (dz'/dz =
// nf/z² > 0), so the depth order survives the squish.
// In double: this is the analysis tool of the figures, not the pipeline.
// Requires finite z ≠ 0 and finite f < n < 0 (InputError "squished_z").
// z outside [f, n] is allowed (the formula holds for any z ≠ 0).
// Tests: z' = z at n and f exactly; z' < z strictly inside, on a fine grid;
// a hand value; monotone, and the maximum move (hidden).
double squished_z(double z, double n, double f);

// Lab2.T5 — perspective projection (透视投影): squish, then orthographic.
// 「Projection (投影) 变换 › 透视投影」: M_persp = M_ortho · M_persp→ortho
//
// l, r, b, t bound the frustum's cross-section ON THE NEAR PLANE (z = n).
// Build it as that product of your T3 and T4 matrices (the notes' form).
// Then the 8 corners of the frustum — (l|r, b|t, n) on the near plane and
// (f/n)·(l|r, b|t, n) on the far plane — land on the 8 corners of [−1, 1]³,
// near → z = +1, far → z = −1 (after dividing by w).
// Careful: the homogeneous w of M_persp·(x, y, z, 1) is z itself, NEGATIVE for
// every point in front of the camera. The division gives the right NDC, but a
// clipper that tests −w ≤ x ≤ w needs w > 0: use m_clip (T7) in the pipeline.
// Input policy: as m_ortho and m_persp_to_ortho (an InputError from whichever
// check fails first; its where() may name m_persp or the function it calls).
// Relation to GLM (tested): m_persp(l, r, b, t, n, f)
//   == −diag(1, 1, −1, 1) · glm::frustumRH_NO(l, r, b, t, −n, −f)
//   == diag(−1, −1, 1, −1) · glm::frustumRH_NO(…)
// Tests: the hand-derived product for [−1,1]² at n = −1, f = −3; the corners,
// also of off-centre frusta; the identity above.
glm::mat4 m_persp(float l, float r, float b, float t, float n, float f);

// Lab2.T6 — the frustum from the field of view (视场角 fovY) and the aspect
// ratio (宽高比) — 「光栅化 › 透视投影补充」.
//
// fovY is the full vertical angle in radians, aspect = width / height. The
// frustum is symmetric: on the near plane z = n (negative),
//   t = |n|·tan(fovY/2), b = −t, r = aspect·t, l = −r.
// Requires finite 0 < fovY < π, finite aspect > 0, finite n < 0
// (InputError "frustum_from_fovy").
// Tests: hand values at 90° and 60°; fovY 1e-3 rad and 179°, aspect 1e-3 and
// 1e3 stay finite and exact to float rounding [extreme]; bad input throws.
struct Frustum {
    float l = 0, r = 0, b = 0, t = 0;
};
Frustum frustum_from_fovy(float fovy, float aspect, float n);

// Lab2.T6 — m_persp of the symmetric frustum frustum_from_fovy(fovy, aspect, n).
// Input policy: frustum_from_fovy's, then m_persp's (f < n).
// Relation to GLM (tested): m_persp(fovy, aspect, n, f)
//   == diag(−1, −1, 1, −1) · glm::perspectiveRH_NO(fovy, aspect, −n, −f):
// every point gets the same NDC x and y as with glm::perspective, and the
// NEGATED NDC z (GLM: near → −1; here near → +1).
glm::mat4 m_persp(float fovy, float aspect, float n, float f);

// Lab2.T7 — the clip matrix the pipeline uses: m_clip = −1 · m_persp(fovy, aspect, n, f).
// 「Projection (投影) 变换 › 透视投影」 (homogeneous coordinates: (x,y,z,w) and
// (−x,−y,−z,−w) are the same point, 齐次坐标)
//
// Multiplying a projective matrix by −1 changes no NDC point, but it makes
// w = −z = the distance in front of the camera, POSITIVE for visible points.
// With it, "inside the view volume" is −w ≤ x, y, z ≤ w with w > 0 — the test
// Lab 3's clipper uses — and points behind the camera have w < 0.
// (An orthographic camera needs no such fix: m_ortho leaves w = 1.)
// Input policy: m_persp's.
// Relation to GLM (tested): m_clip(fovy, aspect, n, f)
//   == diag(1, 1, −1, 1) · glm::perspectiveRH_NO(fovy, aspect, −n, −f):
// GLM's clip x, y and w exactly, and GLM's clip z negated.
// Tests: w > 0 in front, < 0 behind; same NDC as m_persp; the identity above;
// the inside test on points just inside and just outside each plane.
glm::mat4 m_clip(float fovy, float aspect, float n, float f);

// ============================================================================
// Part C — viewport (视口变换)
// ============================================================================

// Lab2.T8 — NDC → screen. 「光栅化 › viewport transform」
//
// Maps [−1, 1]² to [0, width] × [0, height]; z passes through unchanged
// (Irrelevant to z: screen z = NDC z, near = +1):
//   M_viewport = [ w/2  0   0  w/2 ]
//                [  0  h/2  0  h/2 ]
//                [  0   0   1   0  ]
//                [  0   0   0   1  ]
// Screen space: y grows UPWARD, (0, 0) is the bottom-left corner of the image,
// pixel (x, y) is the unit square [x, x+1] × [y, y+1] with its CENTRE at
// (x + 0.5, y + 0.5). (Image row 0 is the bottom row; files are flipped once,
// at I/O.) Requires width ≥ 1 and height ≥ 1 (InputError "m_viewport").
// Tests: NDC corners → image corners; pixel centres ↔ NDC; z unchanged.
glm::mat4 m_viewport(int width, int height);

}  // namespace rasterlab::lab2

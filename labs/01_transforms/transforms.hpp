#pragma once
// Lab 1 — transforms (变换): the contract.
//
// Read this file top to bottom: it is the whole task. Every function below is
// yours to write in labs/01_transforms/transforms.cpp; each opens with
//   * its contract (inputs, outputs, and what it does on edge cases),
//   * the section of the lecture notes it follows (「chapter › heading」),
//   * a task tag `Lab1.Tn` (the handout docs/labs/01-transforms.md and the TODOs
//     in transforms.cpp use the same tags — grep for them),
//   * what the tests check.
//
// Conventions used everywhere in this lab
//   * Double precision GLM types (aliases below). GLM matrices are COLUMN-major:
//     M[c][r] is column c, row r. The maths "M_ij" (row i, column j) is M[j][i].
//   * Column vectors, transforms applied right to left: M = A·B applies B first.
//   * Right-handed coordinates. In 2D, z points out of the screen towards you,
//     so counter-clockwise (逆时针) is the positive sense of rotation.
//   * Angles are in radians.
//   * Bad input (a zero axis, w = 0 where a point is needed) throws
//     rasterlab::InputError whose where() is the function's name.
//   * Quaternions are glm::dquat. Careful: GLM's constructor takes the scalar
//     part FIRST, dquat(w, x, y, z), although it stores x, y, z, w in memory.
//     q = (cos(θ/2), sin(θ/2)·n) rotates by θ about the unit axis n.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace rasterlab::lab1 {

using Vec2 = glm::dvec2;
using Vec3 = glm::dvec3;
using Vec4 = glm::dvec4;
using Mat3 = glm::dmat3;
using Mat4 = glm::dmat4;
using Quat = glm::dquat;

// ============================================================================
// Part A — vectors (向量与线性代数)
// ============================================================================
// Argument order (the notes' names): the notes call the vector being asked
// about b and the vector it is measured against a — "projection of b onto a",
// "给定前向向量a, 与向量b的点乘" (the forward vector a, the vector b),
// "判断向量a与向量b的关系". Every query below takes the vector asked about
// FIRST and the reference SECOND, and reads like its sentence:
//   project_onto(b, a)   "b projected onto a"
//   decompose(b, a)      "b split along a and across a"
//   facing(b, forward)   "is b forward or backward of forward?"
//   side_of(b, a)        "on which side of a is b?"
//   point_in_triangle(p, a, b, c)   "is p inside (a, b, c)?"

// Lab1.T1 — angle between two vectors, robustly.
// 「向量与线性代数 › Dot Product in Graphics › Find angle between two vectors」
//
// Returns the angle θ ∈ [0, π] between a and b, as atan2(‖a×b‖, a·b).
// Why not acos(a·b / (‖a‖‖b‖)) (the notes' 余弦定理 form)? Near θ = 0 and θ = π
// the cosine is flat: cos θ ≈ 1 − θ²/2, so a rounding error of 1e-16 in the
// cosine becomes an error of ~1e-8 in θ. The cross product carries sin θ, which
// is steep exactly there, and atan2 uses whichever of sin/cos is better.
// Edge case: if a or b is the zero vector the angle is undefined; this function
// returns 0 (atan2(0, 0) = 0 — no NaN, no exception). Inputs need not be unit.
// Tests: right angles and 60° vs analysis; nearly parallel and antiparallel
// vectors (θ = 1e-8, π − 1e-8) accurate to a few ulp relative [extreme]; zero
// vectors give 0 [extreme].
double angle_between(const Vec3& a, const Vec3& b);

// Lab1.T1 — the same angle by the textbook form acos(a·b / (‖a‖‖b‖)).
// Kept so the lab can SHOW its error (tests and the figure
// angle_error_acos_vs_atan2). Clamp the cosine to [−1, 1] first: rounding can
// push it to 1.0000000000000002 and acos would return NaN.
// Edge case: a zero vector gives 0 (guard it: 0/0 would be NaN).
// Tests: equals angle_between to 1e-12 at moderate angles; never NaN for
// parallel vectors; at θ = 1e-8 its error is at least 1e-10 relative, i.e.
// visibly wrong, while angle_between is right [extreme].
double angle_between_acos(const Vec3& a, const Vec3& b);

// Lab1.T2 — projection of b onto a.
// 「向量与线性代数 › Find projection of one vector on another」
//
// Returns k·â with k = ‖b‖cos θ = b·â, i.e. (a·b / a·a)·a. (The notes call this
// b⊥ — beware: below, "perpendicular" means the OTHER part.)
// Edge case: a = 0 has no direction; the projection is the zero vector.
// Tests: vs hand-derived values; the result is parallel to a.
Vec3 project_onto(const Vec3& b, const Vec3& a);

// Lab1.T2 — decompose b into a part along a and a part perpendicular to a.
// 「向量与线性代数 › Decompose a vector」 (利用点乘投影)
// parallel = project_onto(b, a); perpendicular = b − parallel, so
// parallel + perpendicular == b and perpendicular·a ≈ 0.
// Edge case: a = 0 gives parallel = 0, perpendicular = b.
struct Decomposition {
    Vec3 parallel;
    Vec3 perpendicular;
};
Decomposition decompose(const Vec3& b, const Vec3& a);

// Lab1.T3 — is b forward or backward of the direction `forward`?
// 「向量与线性代数 › Determine forward or backward」 (the notes' a is `forward`)
// b·forward > 0 ⇒ forward, < 0 ⇒ backward, exactly 0 (including a zero vector)
// ⇒ perpendicular. No tolerance: the sign of the dot product is the whole test.
// Tests: the camera's gaze (0, 0, −1) against vectors in front, behind and
// across; a zero vector; only the sign matters, not the lengths.
enum class Facing { forward, backward, perpendicular };
Facing facing(const Vec3& b, const Vec3& forward);

// Lab1.T4 — the z component of the 2D cross product, a.x·b.y − a.y·b.x
// (the cross product of (a, 0) and (b, 0) is (0, 0, cross2d(a, b))).
// 「向量与线性代数 › Cross Product in Graphics」
double cross2d(const Vec2& a, const Vec2& b);

// Lab1.T4 — on which side of a does b lie? (b first, a second: see Part A.)
// 「向量与线性代数 › Cross Product in Graphics › Determine left/right」
// In the plane with z out of the screen: cross2d(a, b) > 0 ⇒ b is LEFT of a
// (a counter-clockwise turn takes a to b); < 0 ⇒ right; 0 ⇒ collinear (parallel,
// antiparallel, or a zero vector).
// ERRATUM (docs/errata.md): the notes' summary says "a×b toward +z ⇒ a is left of
// b". It is the other way round: a = x̂, b = ŷ gives a×b = +z, and b (= ŷ) is left
// of a (= x̂). Test lab1.errata.cross_left_right pins this.
enum class Side { left, right, collinear };
Side side_of(const Vec2& b, const Vec2& a);

// Lab1.T5 — is p inside triangle (a, b, c)?
// 「向量与线性代数 › Cross Product in Graphics › Determine inside/outside」
// p is inside when it is on the same side of all three edges a→b, b→c, c→a.
// Must work for BOTH windings (counter-clockwise and clockwise).
// Edge policy (the notes: 边界上要么不处理要么特殊处理): report it — a point ON an
// edge (one of the three cross products exactly 0, the others agreeing) or AT a
// vertex returns on_edge. Lab 3 replaces this with a top-left fill rule.
// A degenerate triangle (zero area) covers nothing: every p is outside.
// Tests: both windings; on edges and vertices with exact (dyadic) coordinates
// [extreme]; points on an edge's extension are outside; degenerate triangles.
enum class Coverage { inside, outside, on_edge };
Coverage point_in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c);

// ============================================================================
// Part B — homogeneous coordinates (齐次坐标)
// ============================================================================

// Lab1.T6 — a 2D point is (x, y, 1); a 2D vector is (x, y, 0).
// 「变换（二维与三维） › Homogeneous Coordinates (齐次坐标) › 齐次坐标定义」
// Why: with w = 1 a translation moves the point; with w = 0 it cannot move a
// direction. And w keeps the bookkeeping (w坐标的意义): point − point = vector
// (w = 0), point + vector = point (w = 1), point + point has w = 2, which
// from_homogeneous turns into the midpoint.
Vec3 homogeneous_point(const Vec2& p);
Vec3 homogeneous_vector(const Vec2& v);
Vec4 homogeneous_point(const Vec3& p);   // 3D: (x, y, z, 1)
Vec4 homogeneous_vector(const Vec3& v);  // 3D: (x, y, z, 0)

// Lab1.T6 — the point a homogeneous coordinate stands for: (x/w, y/w).
// 「… › 齐次坐标 (x, y, w)ᵀ 代表的2D点为 (x/w, y/w, 1)ᵀ, w ≠ 0」
// w == 0 is a direction, not a point: throws rasterlab::InputError
// ("from_homogeneous", …). (Tiny but non-zero w is divided as given.)
// Tests: (2, 4, 2) → (1, 2); midpoint via point + point; w = 0 throws [extreme].
Vec2 from_homogeneous(const Vec3& h);
Vec3 from_homogeneous(const Vec4& h);  // 3D: (x/w, y/w, z/w); same policy

// ============================================================================
// Part C — 2D transforms as 3×3 homogeneous matrices (2D变换)
// ============================================================================

// Lab1.T7 — the linear 2D transforms (线性变换：缩放、对称、错切、旋转) and the
// translation, each as a 3×3 homogeneous matrix.
// 「变换（二维与三维） › 2D变换」 and 「… › 仿射变换」
//   scale2d(sx, sy):  (x, y) → (sx·x, sy·y)
//   shear2d_x(k):     (x, y) → (x + k·y, y)       horizontal shear
//   shear2d_y(k):     (x, y) → (x, y + k·x)       vertical shear
//   reflect2d_x():    (x, y) → (x, −y)            reflection ABOUT the x axis
//   reflect2d_y():    (x, y) → (−x, y)            reflection ABOUT the y axis
//   rotate2d(θ):      COUNTER-CLOCKWISE by θ: x̂ → (cos θ, sin θ)
//   translate2d(t):   (x, y) → (x + t.x, y + t.y); moves points, not vectors
// ERRATUM (docs/errata.md): the notes print the "counter-clockwise" rotation as
// [[cos, sin], [−sin, cos]] — that matrix turns CLOCKWISE (it maps x̂ to
// (cos θ, −sin θ)). The correct one is [[cos, −sin], [sin, cos]].
// Test lab1.errata.rotate2d_counter_clockwise pins this.
// Tests: images of x̂, ŷ and a point vs hand-derived values; GLM's
// gtx/matrix_transform_2d (hidden); rotations compose additively.
Mat3 scale2d(double sx, double sy);
Mat3 shear2d_x(double k);
Mat3 shear2d_y(double k);
Mat3 reflect2d_x();
Mat3 reflect2d_y();
Mat3 rotate2d(double theta);
Mat3 translate2d(const Vec2& t);

// Lab1.T8 — rotation by α (counter-clockwise) about the point c.
// 「变换（二维与三维） › 变换的分解 › 绕任一点P旋转」
// = T(c) · R(α) · T(−c): move c to the origin, rotate, move back (read right to
// left). Compose it from your T7 functions.
// Tests: c is fixed; a point at distance r from c stays at distance r and turns
// by α; the order matters (T(−c)·R·T(c) is different).
Mat3 rotate2d_about(const Vec2& c, double alpha);

// Apply a homogeneous 2D transform to a point or a vector (helpers, not graded;
// they call your T6 functions).
inline Vec2 transform_point(const Mat3& m, const Vec2& p) {
    return from_homogeneous(m * homogeneous_point(p));
}
inline Vec2 transform_vector(const Mat3& m, const Vec2& v) {
    return Vec2(m * homogeneous_vector(v));
}

// ============================================================================
// Part D — 3D rotations (3D变换)
// ============================================================================

// Lab1.T9 — rotations about the x, y and z axes (绕x,y,z轴旋转, 右手系), 4×4.
// 「变换（二维与三维） › 3D变换 › 3D旋转」
// Each turns counter-clockwise when you look down the axis towards the origin
// (right-hand rule: thumb along the axis, fingers curl in the positive sense).
// Why is R_y "the other way round" (为什么y的旋转矩阵是反的)? The cyclic order
// is x→y→z→x: x×y = z, y×z = x, but z×x = y. R_x turns y towards z and R_z turns
// x towards y: the axis the turn starts from comes first in the matrix, so −sin
// sits above the diagonal. R_y turns z towards x, but the matrix lists x before
// z, so −sin lands BELOW the diagonal (row 2, column 0) and +sin above it.
// Tests: vs glm::rotate(dmat4(1), α, axis) and the images of the unit axes.
Mat4 rotate_x(double alpha);
Mat4 rotate_y(double alpha);
Mat4 rotate_z(double alpha);

// Lab1.T10 — Rodrigues' rotation formula (罗德里格旋转公式): rotation by α about
// an axis through the origin.
// 「变换（二维与三维） › 3D变换 › Rodrigues' Rotation Formula」
//   R = cos α · I + (1 − cos α) · n nᵀ + sin α · N,   N = [n]× (n×v = N v)
// n = axis / ‖axis‖ (the axis need not be unit). A zero axis has no direction:
// throws rasterlab::InputError ("rodrigues", …).
// Tiny angles: write 1 − cos α as 2 sin²(α/2). For α = 1e-8, cos α rounds to
// exactly 1, so the naive 1 − cos α is 0 instead of 5e-17 and R loses the
// second-order term (relative error ~1e-9 in R − I).
// Tests: vs glm::rotate and vs rotate_x/y/z; non-unit axis; α = π gives
// 2nnᵀ − I; α = 1e-8 matches the series α·N + (α²/2)·(nnᵀ − I) to 1e-12
// relative [extreme]; zero axis throws [extreme].
Mat3 rodrigues(const Vec3& axis, double alpha);

// ============================================================================
// Part E — Euler angles and gimbal lock (roll, pitch, yaw; 万向结死锁)
// ============================================================================

// The convention of this course (pinned by the tests; matches
// glm::eulerAngleZYX(yaw, pitch, roll)):
//   R = R_z(yaw) · R_y(pitch) · R_x(roll)
// i.e. first roll about x, then pitch about y, then yaw about z, all about the
// FIXED world axes (equivalently: yaw, then pitch, then roll about the body's
// moving axes). Ranges returned by matrix_to_euler: pitch ∈ [−π/2, π/2],
// roll and yaw ∈ (−π, π].
struct EulerAngles {
    double roll = 0;   // about x
    double pitch = 0;  // about y
    double yaw = 0;    // about z
};

// Lab1.T11 — Euler angles → rotation matrix, R = R_z(yaw)·R_y(pitch)·R_x(roll).
// 「变换（二维与三维） › 3D变换 › roll, pitch, yaw」
// Tests: vs glm::eulerAngleZYX(yaw, pitch, roll).
Mat3 euler_to_matrix(const EulerAngles& e);

// Lab1.T11 — rotation matrix → Euler angles, with gimbal lock detected.
// 「四元数和万向结死锁 › 万向结死锁」
// R must be a rotation (orthonormal, det +1); it is not checked.
// From R = R_z·R_y·R_x:  R_20 = −sin(pitch), R_00 = cos(pitch)cos(yaw),
// R_10 = cos(pitch)sin(yaw), R_21 = cos(pitch)sin(roll), R_22 = cos(pitch)cos(roll).
// Use atan2 throughout (pitch = atan2(−R_20, √(R_00² + R_10²))), never asin/acos.
// Gimbal lock (万向节死锁): when |cos(pitch)| = √(R_00² + R_10²) < kGimbalLockCos,
// pitch = ±π/2 and the matrix depends only on yaw − roll (pitch = +π/2) or
// yaw + roll (pitch = −π/2): one degree of freedom is lost, and infinitely many
// (roll, yaw) give R. Policy: set gimbal_lock = true, pitch = ±π/2 exactly,
// roll = 0, and put the whole remaining turn into yaw (= atan2(−R_01, R_11)).
// Tests: euler_to_matrix(matrix_to_euler(R).angles) == R for random rotations,
// the angles come back when in range; at pitch = ±90° the flag is set, roll = 0,
// and the matrix still comes back [extreme]; 1e-3 away from 90° it is not set.
inline constexpr double kGimbalLockCos = 1e-7;
struct EulerDecomposition {
    EulerAngles angles;
    bool gimbal_lock = false;
};
EulerDecomposition matrix_to_euler(const Mat3& r);

// ============================================================================
// Part F — quaternions (四元数; the notes say 待补 — this lab fills the gap)
// ============================================================================
// A unit quaternion q = (w, v) = (cos(θ/2), sin(θ/2)·n) is the rotation by θ
// about n. q and −q are the SAME rotation (a double cover), which is why slerp
// must pick the shorter of the two arcs. Unlike Euler angles a quaternion has no
// gimbal lock, and unlike a matrix it is cheap to renormalise and interpolate.
// Input policy, function by function:
//   * quat_to_axis_angle, quat_to_matrix, quat_rotate, nlerp, slerp take their
//     quaternions as ROTATIONS: any non-zero q stands for the rotation q/‖q‖
//     (quat_to_matrix gets there through s = 2/‖q‖², the others normalise
//     first), and the zero quaternion throws rasterlab::InputError whose
//     where() is the function's name. Their results are unit (nlerp, slerp) or
//     exact rotations.
//   * quat_multiply is the algebra's product: it uses its inputs AS GIVEN (no
//     normalisation, no throw — the product of unit quaternions is unit up to
//     rounding, and a zero factor gives zero).
//   * quat_from_axis_angle takes an axis (a zero axis throws) and
//     matrix_to_quat a rotation matrix (not checked).

// Lab1.T12 — axis-angle → quaternion: (cos(α/2), sin(α/2)·axis/‖axis‖).
// A zero axis throws rasterlab::InputError ("quat_from_axis_angle", …).
// Tests: vs glm::angleAxis.
Quat quat_from_axis_angle(const Vec3& axis, double alpha);

// Lab1.T12 — quaternion → axis-angle with angle ∈ [0, π] (flip q to w ≥ 0 first,
// the same rotation), angle = 2·atan2(‖v‖, w) (the T1 lesson again: stable near
// 0 and π). The identity (v = 0) returns axis (1, 0, 0), angle 0.
struct AxisAngle {
    Vec3 axis;
    double angle = 0;
};
AxisAngle quat_to_axis_angle(const Quat& q);

// Lab1.T13 — quaternion → rotation matrix (compare glm::mat3_cast).
// With s = 2/‖q‖² the formula is a rotation for any non-zero q, no separate
// normalisation needed; the zero quaternion throws ("quat_to_matrix", …):
//   [1 − s(y²+z²)   s(xy − wz)     s(xz + wy)  ]
//   [s(xy + wz)     1 − s(x²+z²)   s(yz − wx)  ]
//   [s(xz − wy)     s(yz + wx)     1 − s(x²+y²)]
Mat3 quat_to_matrix(const Quat& q);

// Lab1.T13 — rotation matrix → quaternion, numerically stable (Shepperd 1978).
// The naive w = √(1 + trace)/2, x = (R_21 − R_12)/(4w)… divides by ~0 when the
// angle is near π (trace → −1): 0/0 = NaN at exactly π. Instead find the
// largest of 4w², 4x², 4y², 4z² (= 1 + trace, 1 + 2R_00 − trace,
// 1 + 2R_11 − trace, 1 + 2R_22 − trace), take that component from it,
// c = ½·√(4c²), and get the other three from the off-diagonal pairs, each of
// which is 4c times one of them: R_21 − R_12 = 4wx, R_02 − R_20 = 4wy,
// R_10 − R_01 = 4wz, R_01 + R_10 = 4xy, R_02 + R_20 = 4xz, R_12 + R_21 = 4yz.
// So divide the pair by 4c (not by the square root 2c, which gives twice the
// answer). The four squares sum to 4, so the largest is ≥ 1: c ≥ ½ and the
// divisor 4c ≥ 2.
// Sign policy: the result has w ≥ 0 (at w = 0 either sign is the same rotation).
// R must be a rotation; it is not checked.
// Tests: mat3_cast of the result equals R; vs glm::quat_cast up to sign; the
// angle exactly π about several axes, and π − 1e-9 [extreme].
Quat matrix_to_quat(const Mat3& r);

// Lab1.T14 — the Hamilton product a·b = (w_a w_b − v_a·v_b, w_a v_b + w_b v_a + v_a×v_b).
// As rotations: first b, then a (like matrices). Not commutative.
// Inputs are used as given: no normalisation, no throw (see the policy above).
// Tests: vs glm's operator*; mat(a·b) == mat(a)·mat(b).
Quat quat_multiply(const Quat& a, const Quat& b);

// Lab1.T14 — rotate v by q: the vector part of q·(0, v)·q*, q normalised first;
// the zero quaternion throws ("quat_rotate", …).
// Tests: vs glm's q * v and vs quat_to_matrix(q) * v; a non-unit q; zero q throws.
Vec3 quat_rotate(const Quat& q, const Vec3& v);

// Lab1.T15 — normalised linear interpolation along the shorter arc:
// normalise((1 − t)·a + t·b'), with a and b normalised first and b' = b or −b,
// whichever has a·b' ≥ 0. A zero a or b throws ("nlerp", …).
// Cheap and never NaN, but its angular speed is not constant (fast in the middle).
// Tests: endpoints; unit result; shortest path; non-unit inputs give the same
// result as unit ones; a zero input throws.
Quat nlerp(const Quat& a, const Quat& b, double t);

// Lab1.T15 — spherical linear interpolation along the shorter arc.
//   slerp = sin((1 − t)Ω)/sin Ω · a + sin(tΩ)/sin Ω · b',
// a and b normalised first (a zero one throws ("slerp", …)), Ω the angle
// between the unit 4-vectors a and b' (b' as for nlerp); constant
// angular speed, and t ∈ [0, 1] gives the rotation a·(fraction t of a⁻¹b').
// Stability: compute Ω as 2·atan2(‖b' − a‖, ‖b' + a‖), not acos(a·b') (the T1
// lesson, once more). Below Ω < kSlerpNlerpBelow use nlerp: sin Ω → 0 makes the
// formula 0/0, and there nlerp's deviation from slerp, O(Ω³), is below rounding.
// slerp(q, −q, t) is q for every t (same rotation; no NaN).
// Tests: vs glm::slerp; constant angular speed; non-unit inputs; a zero input
// throws; q vs −q [extreme]; Ω = 1e-9 [extreme].
inline constexpr double kSlerpNlerpBelow = 1e-6;
Quat slerp(const Quat& a, const Quat& b, double t);

// Lab1.T16 — back to a rotation by Gram–Schmidt, for matrices that drifted.
// Multiplying many rotations accumulates rounding error: RᵀR drifts from I and
// the "rotation" starts to scale and shear. Repair it:
//   c0 = normalise(R column 0)
//   c1 = normalise(column 1 − (column 1 · c0) c0)
//   c2 = c0 × c1                                  (so det = +1 always)
// Column 0 keeps its direction; column 1 stays in the plane of columns 0 and 1.
// This is A nearby rotation, not THE nearest one: the rotation nearest to R in
// the Frobenius norm is the orthogonal polar factor of R (U·Vᵀ from the SVD
// R = U·Σ·Vᵀ, when det R > 0), which spreads the correction over all three
// columns instead of leaving column 0 untouched. For R within δ of a rotation
// both results are within O(δ) of R (and of each other); after rounding drift
// (δ ~ 1e-13) the difference does not matter, and Gram–Schmidt is cheaper.
// Throws rasterlab::InputError ("reorthonormalize", …) if column 0 is zero or
// column 1's part perpendicular to c0 has norm ≤ 1e-12·‖column 1‖ (rank < 2).
// Tests: after 10⁶ composed rotations by 1e-3 rad (re-orthonormalised every
// 1000 steps) max|RᵀR − I| ≤ 1e-14 and R is the expected rotation to 1e-9
// [extreme]; a perturbed rotation is repaired; rank-deficient input throws.
Mat3 reorthonormalize(const Mat3& r);

}  // namespace rasterlab::lab1

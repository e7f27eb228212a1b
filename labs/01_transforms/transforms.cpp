// This file is yours to edit: fill in the function bodies marked TODO.
// It was generated from the reference by `./lab sync` (tools/skelgen.py);
// instructors: edit solutions/01_transforms/transforms.cpp instead, never this file.
// Lab 1 — transforms: the function bodies. The contract of every function (what
// it must do, its edge cases, what the tests check) is in
// labs/01_transforms/transforms.hpp; the handout is docs/labs/01-transforms.md.
//
// solutions/01_transforms/transforms.cpp is the one source of the reference and
// of the student skeleton: tools/skelgen.py replaces every solution block in a
// body with the student lines that follow it, writing labs/01_transforms/.
#include "01_transforms/transforms.hpp"

#include <cmath>
#include <numbers>

#include "rasterlab/error.hpp"

namespace rasterlab::lab1 {

// ---------------------------------------------------------------- Part A: vectors

double angle_between(const Vec3& a, const Vec3& b) {
    // TODO(Lab1.T1): 向量与线性代数 › Find angle between two vectors.
    // Use atan2(|a×b|, a·b); zero vectors give 0.
    throw rasterlab::NotImplemented("lab 1: angle_between");
}

double angle_between_acos(const Vec3& a, const Vec3& b) {
    // TODO(Lab1.T1): the textbook form acos(a·b / (|a||b|)).
    // Clamp the cosine to [-1, 1]; a zero vector gives 0.
    throw rasterlab::NotImplemented("lab 1: angle_between_acos");
}

Vec3 project_onto(const Vec3& b, const Vec3& a) {
    // TODO(Lab1.T2): 向量与线性代数 › Find projection of one vector on another.
    // k = |b| cos θ = b·â; the projection is k·â. a = 0 gives the zero vector.
    throw rasterlab::NotImplemented("lab 1: project_onto");
}

Decomposition decompose(const Vec3& b, const Vec3& a) {
    // TODO(Lab1.T2): 向量与线性代数 › Decompose a vector (利用点乘投影).
    throw rasterlab::NotImplemented("lab 1: decompose");
}

Facing facing(const Vec3& b, const Vec3& forward) {
    // TODO(Lab1.T3): 向量与线性代数 › Determine forward or backward (sign of a dot product).
    throw rasterlab::NotImplemented("lab 1: facing");
}

double cross2d(const Vec2& a, const Vec2& b) {
    // TODO(Lab1.T4): 向量与线性代数 › Cross Product in Graphics (z of (a,0)×(b,0)).
    throw rasterlab::NotImplemented("lab 1: cross2d");
}

Side side_of(const Vec2& b, const Vec2& a) {
    // TODO(Lab1.T4): 向量与线性代数 › Determine left/right. Mind the erratum in the header.
    throw rasterlab::NotImplemented("lab 1: side_of");
}

Coverage point_in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
    // TODO(Lab1.T5): 向量与线性代数 › Determine inside/outside.
    // Same side of all three edges; both windings; on an edge → on_edge; zero area → outside.
    throw rasterlab::NotImplemented("lab 1: point_in_triangle");
}

// ---------------------------------------------------------------- Part B: homogeneous coordinates

Vec3 homogeneous_point(const Vec2& p) {
    // TODO(Lab1.T6): 齐次坐标定义: 2D point = (x, y, 1).
    throw rasterlab::NotImplemented("lab 1: homogeneous_point");
}

Vec3 homogeneous_vector(const Vec2& v) {
    // TODO(Lab1.T6): 齐次坐标定义: 2D vector = (x, y, 0).
    throw rasterlab::NotImplemented("lab 1: homogeneous_vector");
}

Vec4 homogeneous_point(const Vec3& p) {
    // TODO(Lab1.T6): the 3D point (x, y, z, 1).
    throw rasterlab::NotImplemented("lab 1: homogeneous_point");
}

Vec4 homogeneous_vector(const Vec3& v) {
    // TODO(Lab1.T6): the 3D vector (x, y, z, 0).
    throw rasterlab::NotImplemented("lab 1: homogeneous_vector");
}

Vec2 from_homogeneous(const Vec3& h) {
    // TODO(Lab1.T6): (x, y, w) stands for (x/w, y/w); w == 0 throws rasterlab::InputError.
    throw rasterlab::NotImplemented("lab 1: from_homogeneous");
}

Vec3 from_homogeneous(const Vec4& h) {
    // TODO(Lab1.T6): (x, y, z, w) stands for (x/w, y/w, z/w); w == 0 throws.
    throw rasterlab::NotImplemented("lab 1: from_homogeneous");
}

// ---------------------------------------------------------------- Part C: 2D transforms
// GLM is column-major: Mat3(c0, c1, c2) takes COLUMNS. Each matrix below is
// written as its three columns, i.e. the images of x̂, ŷ and the origin.

Mat3 scale2d(double sx, double sy) {
    // TODO(Lab1.T7): 2D变换 › scale. Remember: Mat3(c0, c1, c2) takes columns.
    throw rasterlab::NotImplemented("lab 1: scale2d");
}

Mat3 shear2d_x(double k) {
    // TODO(Lab1.T7): 2D变换 › shear: (x, y) → (x + k·y, y).
    throw rasterlab::NotImplemented("lab 1: shear2d_x");
}

Mat3 shear2d_y(double k) {
    // TODO(Lab1.T7): 2D变换 › shear: (x, y) → (x, y + k·x).
    throw rasterlab::NotImplemented("lab 1: shear2d_y");
}

Mat3 reflect2d_x() {
    // TODO(Lab1.T7): 2D变换 › 对称 (reflection) about the x axis: (x, y) → (x, −y).
    throw rasterlab::NotImplemented("lab 1: reflect2d_x");
}

Mat3 reflect2d_y() {
    // TODO(Lab1.T7): 2D变换 › 对称 (reflection) about the y axis: (x, y) → (−x, y).
    throw rasterlab::NotImplemented("lab 1: reflect2d_y");
}

Mat3 rotate2d(double theta) {
    // TODO(Lab1.T7): 2D变换 › 2D旋转变换矩阵（逆时针）. The notes' matrix turns clockwise (erratum)!
    throw rasterlab::NotImplemented("lab 1: rotate2d");
}

Mat3 translate2d(const Vec2& t) {
    // TODO(Lab1.T7): 仿射变换 › translation lives in the third column.
    throw rasterlab::NotImplemented("lab 1: translate2d");
}

Mat3 rotate2d_about(const Vec2& c, double alpha) {
    // TODO(Lab1.T8): 变换的分解 › 绕任一点P旋转: T(c)·R(α)·T(−c).
    throw rasterlab::NotImplemented("lab 1: rotate2d_about");
}

// ---------------------------------------------------------------- Part D: 3D rotations

Mat4 rotate_x(double alpha) {
    // TODO(Lab1.T9): 3D旋转 › R_x(α). Mat4 takes columns.
    throw rasterlab::NotImplemented("lab 1: rotate_x");
}

Mat4 rotate_y(double alpha) {
    // TODO(Lab1.T9): 3D旋转 › R_y(α). Why are its signs "reversed"? (z×x = y)
    throw rasterlab::NotImplemented("lab 1: rotate_y");
}

Mat4 rotate_z(double alpha) {
    // TODO(Lab1.T9): 3D旋转 › R_z(α).
    throw rasterlab::NotImplemented("lab 1: rotate_z");
}

Mat3 rodrigues(const Vec3& axis, double alpha) {
    // TODO(Lab1.T10): Rodrigues' Rotation Formula: R = cos α I + (1 − cos α) n nᵀ + sin α N.
    // Normalise the axis (zero → rasterlab::InputError); write 1 − cos α as 2 sin²(α/2).
    throw rasterlab::NotImplemented("lab 1: rodrigues");
}

// ---------------------------------------------------------------- Part E: Euler angles

Mat3 euler_to_matrix(const EulerAngles& e) {
    // TODO(Lab1.T11): roll, pitch, yaw: R = R_z(yaw)·R_y(pitch)·R_x(roll).
    throw rasterlab::NotImplemented("lab 1: euler_to_matrix");
}

EulerDecomposition matrix_to_euler(const Mat3& r) {
    // TODO(Lab1.T11): 万向结死锁. Read the angles off R with atan2; detect |cos pitch| < kGimbalLockCos.
    throw rasterlab::NotImplemented("lab 1: matrix_to_euler");
}

// ---------------------------------------------------------------- Part F: quaternions

Quat quat_from_axis_angle(const Vec3& axis, double alpha) {
    // TODO(Lab1.T12): q = (cos(α/2), sin(α/2)·n), n = axis/|axis|; zero axis → rasterlab::InputError.
    throw rasterlab::NotImplemented("lab 1: quat_from_axis_angle");
}

AxisAngle quat_to_axis_angle(const Quat& q) {
    // TODO(Lab1.T12): angle = 2·atan2(|v|, w) after flipping to w ≥ 0; identity → axis (1,0,0).
    throw rasterlab::NotImplemented("lab 1: quat_to_axis_angle");
}

Mat3 quat_to_matrix(const Quat& q) {
    // TODO(Lab1.T13): the matrix of q (formula in the header); s = 2/|q|².
    throw rasterlab::NotImplemented("lab 1: quat_to_matrix");
}

Quat matrix_to_quat(const Mat3& r) {
    // TODO(Lab1.T13): Shepperd's method: largest of 4w², 4x², 4y², 4z²; result with w ≥ 0.
    throw rasterlab::NotImplemented("lab 1: matrix_to_quat");
}

Quat quat_multiply(const Quat& a, const Quat& b) {
    // TODO(Lab1.T14): Hamilton product (w_a w_b − v_a·v_b, w_a v_b + w_b v_a + v_a×v_b).
    throw rasterlab::NotImplemented("lab 1: quat_multiply");
}

Vec3 quat_rotate(const Quat& q, const Vec3& v) {
    // TODO(Lab1.T14): the vector part of q·(0, v)·q*, q normalised first.
    throw rasterlab::NotImplemented("lab 1: quat_rotate");
}

Quat nlerp(const Quat& a, const Quat& b, double t) {
    // TODO(Lab1.T15): normalise((1 − t)a + t b'), b' = ±b with a·b' ≥ 0.
    throw rasterlab::NotImplemented("lab 1: nlerp");
}

Quat slerp(const Quat& a, const Quat& b, double t) {
    // TODO(Lab1.T15): slerp on the shorter arc; Ω = 2·atan2(|b'−a|, |b'+a|); nlerp below kSlerpNlerpBelow.
    throw rasterlab::NotImplemented("lab 1: slerp");
}

Mat3 reorthonormalize(const Mat3& r) {
    // TODO(Lab1.T16): Gram–Schmidt on columns 0 and 1, column 2 = c0 × c1.
    throw rasterlab::NotImplemented("lab 1: reorthonormalize");
}

}  // namespace rasterlab::lab1

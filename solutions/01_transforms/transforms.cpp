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
    // BEGIN SOLUTION
    // ‖a×b‖ = ‖a‖‖b‖ sin θ and a·b = ‖a‖‖b‖ cos θ: atan2 needs no normalisation,
    // and atan2(0, 0) = 0 gives the documented answer for zero vectors.
    return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b));
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T1): 向量与线性代数 › Find angle between two vectors.
    // STUDENT: // Use atan2(|a×b|, a·b); zero vectors give 0.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: angle_between");
}

double angle_between_acos(const Vec3& a, const Vec3& b) {
    // BEGIN SOLUTION
    const double lengths = glm::length(a) * glm::length(b);
    if (lengths == 0.0) return 0.0;  // 0/0 would be NaN
    // Rounding can leave the cosine just outside [-1, 1]; acos would give NaN.
    const double c = glm::clamp(glm::dot(a, b) / lengths, -1.0, 1.0);
    return std::acos(c);
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T1): the textbook form acos(a·b / (|a||b|)).
    // STUDENT: // Clamp the cosine to [-1, 1]; a zero vector gives 0.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: angle_between_acos");
}

Vec3 project_onto(const Vec3& b, const Vec3& a) {
    // BEGIN SOLUTION
    const double aa = glm::dot(a, a);
    if (aa == 0.0) return Vec3(0.0);  // no direction to project on
    return (glm::dot(a, b) / aa) * a;
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T2): 向量与线性代数 › Find projection of one vector on another.
    // STUDENT: // k = |b| cos θ = b·â; the projection is k·â. a = 0 gives the zero vector.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: project_onto");
}

Decomposition decompose(const Vec3& b, const Vec3& a) {
    // BEGIN SOLUTION
    const Vec3 parallel = project_onto(b, a);
    return {parallel, b - parallel};
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T2): 向量与线性代数 › Decompose a vector (利用点乘投影).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: decompose");
}

Facing facing(const Vec3& b, const Vec3& forward) {
    // BEGIN SOLUTION
    const double d = glm::dot(b, forward);
    if (d > 0.0) return Facing::forward;
    if (d < 0.0) return Facing::backward;
    return Facing::perpendicular;
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T3): 向量与线性代数 › Determine forward or backward (sign of a dot product).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: facing");
}

double cross2d(const Vec2& a, const Vec2& b) {
    // BEGIN SOLUTION
    return a.x * b.y - a.y * b.x;
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T4): 向量与线性代数 › Cross Product in Graphics (z of (a,0)×(b,0)).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: cross2d");
}

Side side_of(const Vec2& b, const Vec2& a) {
    // BEGIN SOLUTION
    // Positive z: the turn from a to b is counter-clockwise, so b is on a's left.
    const double z = cross2d(a, b);
    if (z > 0.0) return Side::left;
    if (z < 0.0) return Side::right;
    return Side::collinear;
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T4): 向量与线性代数 › Determine left/right. Mind the erratum in the header.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: side_of");
}

Coverage point_in_triangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
    // BEGIN SOLUTION
    double area2 = cross2d(b - a, c - a);  // twice the signed area; > 0 ⇔ counter-clockwise
    if (area2 == 0.0) return Coverage::outside;
    // For a clockwise triangle every edge test flips sign; flip them back.
    const double s = area2 > 0.0 ? 1.0 : -1.0;
    const double e0 = s * cross2d(b - a, p - a);
    const double e1 = s * cross2d(c - b, p - b);
    const double e2 = s * cross2d(a - c, p - c);
    if (e0 < 0.0 || e1 < 0.0 || e2 < 0.0) return Coverage::outside;  // right of some edge
    if (e0 == 0.0 || e1 == 0.0 || e2 == 0.0) return Coverage::on_edge;
    return Coverage::inside;
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T5): 向量与线性代数 › Determine inside/outside.
    // STUDENT: // Same side of all three edges; both windings; on an edge → on_edge; zero area → outside.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: point_in_triangle");
}

// ---------------------------------------------------------------- Part B: homogeneous coordinates

Vec3 homogeneous_point(const Vec2& p) {
    // BEGIN SOLUTION
    return Vec3(p, 1.0);
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T6): 齐次坐标定义: 2D point = (x, y, 1).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: homogeneous_point");
}

Vec3 homogeneous_vector(const Vec2& v) {
    // BEGIN SOLUTION
    return Vec3(v, 0.0);
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T6): 齐次坐标定义: 2D vector = (x, y, 0).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: homogeneous_vector");
}

Vec4 homogeneous_point(const Vec3& p) {
    // BEGIN SOLUTION
    return Vec4(p, 1.0);
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T6): the 3D point (x, y, z, 1).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: homogeneous_point");
}

Vec4 homogeneous_vector(const Vec3& v) {
    // BEGIN SOLUTION
    return Vec4(v, 0.0);
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T6): the 3D vector (x, y, z, 0).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: homogeneous_vector");
}

Vec2 from_homogeneous(const Vec3& h) {
    // BEGIN SOLUTION
    if (h.z == 0.0)
        throw InputError("from_homogeneous", "w = 0: a direction (vector), not a point");
    return Vec2(h.x, h.y) / h.z;
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T6): (x, y, w) stands for (x/w, y/w); w == 0 throws rasterlab::InputError.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: from_homogeneous");
}

Vec3 from_homogeneous(const Vec4& h) {
    // BEGIN SOLUTION
    if (h.w == 0.0)
        throw InputError("from_homogeneous", "w = 0: a direction (vector), not a point");
    return Vec3(h.x, h.y, h.z) / h.w;
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T6): (x, y, z, w) stands for (x/w, y/w, z/w); w == 0 throws.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: from_homogeneous");
}

// ---------------------------------------------------------------- Part C: 2D transforms
// GLM is column-major: Mat3(c0, c1, c2) takes COLUMNS. Each matrix below is
// written as its three columns, i.e. the images of x̂, ŷ and the origin.

Mat3 scale2d(double sx, double sy) {
    // BEGIN SOLUTION
    return Mat3(Vec3(sx, 0, 0), Vec3(0, sy, 0), Vec3(0, 0, 1));
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T7): 2D变换 › scale. Remember: Mat3(c0, c1, c2) takes columns.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: scale2d");
}

Mat3 shear2d_x(double k) {
    // BEGIN SOLUTION
    return Mat3(Vec3(1, 0, 0), Vec3(k, 1, 0), Vec3(0, 0, 1));  // ŷ → (k, 1)
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T7): 2D变换 › shear: (x, y) → (x + k·y, y).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: shear2d_x");
}

Mat3 shear2d_y(double k) {
    // BEGIN SOLUTION
    return Mat3(Vec3(1, k, 0), Vec3(0, 1, 0), Vec3(0, 0, 1));  // x̂ → (1, k)
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T7): 2D变换 › shear: (x, y) → (x, y + k·x).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: shear2d_y");
}

Mat3 reflect2d_x() {
    // BEGIN SOLUTION
    return scale2d(1, -1);
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T7): 2D变换 › 对称 (reflection) about the x axis: (x, y) → (x, −y).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: reflect2d_x");
}

Mat3 reflect2d_y() {
    // BEGIN SOLUTION
    return scale2d(-1, 1);
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T7): 2D变换 › 对称 (reflection) about the y axis: (x, y) → (−x, y).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: reflect2d_y");
}

Mat3 rotate2d(double theta) {
    // BEGIN SOLUTION
    const double c = std::cos(theta), s = std::sin(theta);
    // x̂ → (c, s), ŷ → (−s, c): counter-clockwise. (The notes' matrix is the transpose.)
    return Mat3(Vec3(c, s, 0), Vec3(-s, c, 0), Vec3(0, 0, 1));
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T7): 2D变换 › 2D旋转变换矩阵（逆时针）. The notes' matrix turns clockwise (erratum)!
    // STUDENT: throw rasterlab::NotImplemented("lab 1: rotate2d");
}

Mat3 translate2d(const Vec2& t) {
    // BEGIN SOLUTION
    return Mat3(Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(t, 1));
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T7): 仿射变换 › translation lives in the third column.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: translate2d");
}

Mat3 rotate2d_about(const Vec2& c, double alpha) {
    // BEGIN SOLUTION
    return translate2d(c) * rotate2d(alpha) * translate2d(-c);
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T8): 变换的分解 › 绕任一点P旋转: T(c)·R(α)·T(−c).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: rotate2d_about");
}

// ---------------------------------------------------------------- Part D: 3D rotations

Mat4 rotate_x(double alpha) {
    // BEGIN SOLUTION
    const double c = std::cos(alpha), s = std::sin(alpha);
    // Columns: x̂ fixed, ŷ → (0, c, s), ẑ → (0, −s, c).
    return Mat4(Vec4(1, 0, 0, 0), Vec4(0, c, s, 0), Vec4(0, -s, c, 0), Vec4(0, 0, 0, 1));
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T9): 3D旋转 › R_x(α). Mat4 takes columns.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: rotate_x");
}

Mat4 rotate_y(double alpha) {
    // BEGIN SOLUTION
    const double c = std::cos(alpha), s = std::sin(alpha);
    // z×x = y: R_y turns ẑ towards x̂, so x̂ → (c, 0, −s) and ẑ → (s, 0, c).
    return Mat4(Vec4(c, 0, -s, 0), Vec4(0, 1, 0, 0), Vec4(s, 0, c, 0), Vec4(0, 0, 0, 1));
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T9): 3D旋转 › R_y(α). Why are its signs "reversed"? (z×x = y)
    // STUDENT: throw rasterlab::NotImplemented("lab 1: rotate_y");
}

Mat4 rotate_z(double alpha) {
    // BEGIN SOLUTION
    const double c = std::cos(alpha), s = std::sin(alpha);
    return Mat4(Vec4(c, s, 0, 0), Vec4(-s, c, 0, 0), Vec4(0, 0, 1, 0), Vec4(0, 0, 0, 1));
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T9): 3D旋转 › R_z(α).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: rotate_z");
}

Mat3 rodrigues(const Vec3& axis, double alpha) {
    // BEGIN SOLUTION
    const double len = glm::length(axis);
    if (len == 0.0) throw InputError("rodrigues", "zero rotation axis");
    const Vec3 n = axis / len;
    const double c = std::cos(alpha), s = std::sin(alpha);
    const double h = std::sin(0.5 * alpha);
    const double one_minus_c = 2.0 * h * h;  // = 1 − cos α without cancellation
    // Cross-product matrix N (columns): N v = n × v.
    const Mat3 cross_n(Vec3(0, n.z, -n.y), Vec3(-n.z, 0, n.x), Vec3(n.y, -n.x, 0));
    return c * Mat3(1.0) + one_minus_c * glm::outerProduct(n, n) + s * cross_n;
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T10): Rodrigues' Rotation Formula: R = cos α I + (1 − cos α) n nᵀ + sin α N.
    // STUDENT: // Normalise the axis (zero → rasterlab::InputError); write 1 − cos α as 2 sin²(α/2).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: rodrigues");
}

// ---------------------------------------------------------------- Part E: Euler angles

Mat3 euler_to_matrix(const EulerAngles& e) {
    // BEGIN SOLUTION
    return Mat3(rotate_z(e.yaw) * rotate_y(e.pitch) * rotate_x(e.roll));
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T11): roll, pitch, yaw: R = R_z(yaw)·R_y(pitch)·R_x(roll).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: euler_to_matrix");
}

EulerDecomposition matrix_to_euler(const Mat3& r) {
    // BEGIN SOLUTION
    // Maths indices: R_ij = r[j][i] (GLM is column-major).
    auto R = [&r](int i, int j) { return r[j][i]; };
    const double cos_pitch = std::hypot(R(0, 0), R(1, 0));
    EulerDecomposition out;
    if (cos_pitch < kGimbalLockCos) {
        // pitch = ±90°: only yaw ∓ roll is determined. Policy: roll = 0.
        out.gimbal_lock = true;
        out.angles.pitch = std::copysign(std::numbers::pi / 2, -R(2, 0));
        out.angles.roll = 0.0;
        out.angles.yaw = std::atan2(-R(0, 1), R(1, 1));
        return out;
    }
    out.angles.pitch = std::atan2(-R(2, 0), cos_pitch);
    out.angles.yaw = std::atan2(R(1, 0), R(0, 0));
    out.angles.roll = std::atan2(R(2, 1), R(2, 2));
    return out;
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T11): 万向结死锁. Read the angles off R with atan2; detect |cos pitch| < kGimbalLockCos.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: matrix_to_euler");
}

// ---------------------------------------------------------------- Part F: quaternions

Quat quat_from_axis_angle(const Vec3& axis, double alpha) {
    // BEGIN SOLUTION
    const double len = glm::length(axis);
    if (len == 0.0) throw InputError("quat_from_axis_angle", "zero rotation axis");
    const Vec3 v = std::sin(0.5 * alpha) / len * axis;
    return Quat(std::cos(0.5 * alpha), v.x, v.y, v.z);
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T12): q = (cos(α/2), sin(α/2)·n), n = axis/|axis|; zero axis → rasterlab::InputError.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: quat_from_axis_angle");
}

AxisAngle quat_to_axis_angle(const Quat& q) {
    // BEGIN SOLUTION
    const double len = glm::length(q);
    if (len == 0.0) throw InputError("quat_to_axis_angle", "zero quaternion");
    Quat u = q / len;
    if (u.w < 0.0) u = -u;  // same rotation; makes the angle ≤ π
    const Vec3 v(u.x, u.y, u.z);
    const double s = glm::length(v);
    if (s == 0.0) return {Vec3(1, 0, 0), 0.0};
    return {v / s, 2.0 * std::atan2(s, u.w)};
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T12): angle = 2·atan2(|v|, w) after flipping to w ≥ 0; identity → axis (1,0,0).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: quat_to_axis_angle");
}

Mat3 quat_to_matrix(const Quat& q) {
    // BEGIN SOLUTION
    const double n2 = glm::dot(q, q);
    if (n2 == 0.0) throw InputError("quat_to_matrix", "zero quaternion");
    const double s = 2.0 / n2;
    const double w = q.w, x = q.x, y = q.y, z = q.z;
    // Columns of the matrix in the header (column j = image of axis j).
    return Mat3(Vec3(1 - s * (y * y + z * z), s * (x * y + w * z), s * (x * z - w * y)),
                Vec3(s * (x * y - w * z), 1 - s * (x * x + z * z), s * (y * z + w * x)),
                Vec3(s * (x * z + w * y), s * (y * z - w * x), 1 - s * (x * x + y * y)));
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T13): the matrix of q (formula in the header); s = 2/|q|².
    // STUDENT: throw rasterlab::NotImplemented("lab 1: quat_to_matrix");
}

Quat matrix_to_quat(const Mat3& r) {
    // BEGIN SOLUTION
    auto R = [&r](int i, int j) { return r[j][i]; };
    const double trace = R(0, 0) + R(1, 1) + R(2, 2);
    // 4w² − 1 = trace, 4x² − 1 = 2R_00 − trace, and so on. Take the largest.
    const double cand[4] = {trace, 2 * R(0, 0) - trace, 2 * R(1, 1) - trace, 2 * R(2, 2) - trace};
    int k = 0;
    for (int i = 1; i < 4; ++i)
        if (cand[i] > cand[k]) k = i;
    const double big = 0.5 * std::sqrt(1.0 + cand[k]);  // ≥ 1/2: a safe divisor
    const double f = 0.25 / big;
    double w, x, y, z;
    switch (k) {
        case 0:
            w = big;
            x = (R(2, 1) - R(1, 2)) * f;
            y = (R(0, 2) - R(2, 0)) * f;
            z = (R(1, 0) - R(0, 1)) * f;
            break;
        case 1:
            x = big;
            w = (R(2, 1) - R(1, 2)) * f;
            y = (R(0, 1) + R(1, 0)) * f;
            z = (R(0, 2) + R(2, 0)) * f;
            break;
        case 2:
            y = big;
            w = (R(0, 2) - R(2, 0)) * f;
            x = (R(0, 1) + R(1, 0)) * f;
            z = (R(1, 2) + R(2, 1)) * f;
            break;
        default:
            z = big;
            w = (R(1, 0) - R(0, 1)) * f;
            x = (R(0, 2) + R(2, 0)) * f;
            y = (R(1, 2) + R(2, 1)) * f;
            break;
    }
    const Quat q(w, x, y, z);
    return w < 0.0 ? -q : q;  // sign policy: w ≥ 0
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T13): Shepperd's method: largest of 4w², 4x², 4y², 4z²; result with w ≥ 0.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: matrix_to_quat");
}

Quat quat_multiply(const Quat& a, const Quat& b) {
    // BEGIN SOLUTION
    const Vec3 va(a.x, a.y, a.z), vb(b.x, b.y, b.z);
    const Vec3 v = a.w * vb + b.w * va + glm::cross(va, vb);
    return Quat(a.w * b.w - glm::dot(va, vb), v.x, v.y, v.z);
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T14): Hamilton product (w_a w_b − v_a·v_b, w_a v_b + w_b v_a + v_a×v_b).
    // STUDENT: throw rasterlab::NotImplemented("lab 1: quat_multiply");
}

Vec3 quat_rotate(const Quat& q, const Vec3& v) {
    // BEGIN SOLUTION
    const double len = glm::length(q);
    if (len == 0.0) throw InputError("quat_rotate", "zero quaternion");
    const Quat u = q / len;
    const Quat conj(u.w, -u.x, -u.y, -u.z);
    const Quat r = quat_multiply(quat_multiply(u, Quat(0.0, v.x, v.y, v.z)), conj);
    return Vec3(r.x, r.y, r.z);
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T14): the vector part of q·(0, v)·q*, q normalised first.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: quat_rotate");
}

Quat nlerp(const Quat& a, const Quat& b, double t) {
    // BEGIN SOLUTION
    const double la = glm::length(a), lb = glm::length(b);
    if (la == 0.0 || lb == 0.0) throw InputError("nlerp", "zero quaternion");
    const Quat ua = a / la;
    Quat ub = b / lb;
    if (glm::dot(ua, ub) < 0.0) ub = -ub;  // the shorter arc
    // With a·b ≥ 0 the chord never passes through 0, so the norm is ≥ 1/√2.
    const Quat m = (1.0 - t) * ua + t * ub;
    return m / glm::length(m);
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T15): normalise((1 − t)a + t b'), b' = ±b with a·b' ≥ 0.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: nlerp");
}

Quat slerp(const Quat& a, const Quat& b, double t) {
    // BEGIN SOLUTION
    const double la = glm::length(a), lb = glm::length(b);
    if (la == 0.0 || lb == 0.0) throw InputError("slerp", "zero quaternion");
    const Quat ua = a / la;
    Quat ub = b / lb;
    if (glm::dot(ua, ub) < 0.0) ub = -ub;  // q and −q: take the shorter arc
    // ‖b − a‖ = 2 sin(Ω/2), ‖b + a‖ = 2 cos(Ω/2): accurate for every Ω, unlike acos.
    const double omega = 2.0 * std::atan2(glm::length(ub - ua), glm::length(ub + ua));
    if (omega < kSlerpNlerpBelow) return nlerp(ua, ub, t);
    const double s = std::sin(omega);
    const Quat m = (std::sin((1.0 - t) * omega) / s) * ua + (std::sin(t * omega) / s) * ub;
    return m / glm::length(m);  // unit up to rounding; renormalise so errors do not pile up
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T15): slerp on the shorter arc; Ω = 2·atan2(|b'−a|, |b'+a|); nlerp below kSlerpNlerpBelow.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: slerp");
}

Mat3 reorthonormalize(const Mat3& r) {
    // BEGIN SOLUTION
    const double l0 = glm::length(r[0]);
    if (l0 == 0.0) throw InputError("reorthonormalize", "column 0 is zero");
    const Vec3 c0 = r[0] / l0;
    const Vec3 perp = r[1] - glm::dot(r[1], c0) * c0;
    const double l1 = glm::length(perp);
    if (l1 <= 1e-12 * glm::length(r[1]) || l1 == 0.0)
        throw InputError("reorthonormalize", "columns 0 and 1 are parallel (rank < 2)");
    const Vec3 c1 = perp / l1;
    return Mat3(c0, c1, glm::cross(c0, c1));
    // END SOLUTION
    // STUDENT: // TODO(Lab1.T16): Gram–Schmidt on columns 0 and 1, column 2 = c0 × c1.
    // STUDENT: throw rasterlab::NotImplemented("lab 1: reorthonormalize");
}

}  // namespace rasterlab::lab1

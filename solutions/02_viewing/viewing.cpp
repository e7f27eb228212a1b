// Lab 2 — viewing: the reference bodies.
//
// This file is the ONE source of both the solution and the student skeleton:
// tools/skelgen.py replaces each reference block (between the solution markers)
// with the student lines that follow it and writes labs/02_viewing/viewing.cpp.
// The contract of every function is in labs/02_viewing/viewing.hpp.
#include "02_viewing/viewing.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "01_transforms/transforms.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab::lab2 {

namespace {

// Input checks shared by the functions below; `where` names the caller.
// (Helpers outside function bodies are copied into the skeleton unchanged:
// students may use them.)
[[maybe_unused]] bool finite(double v) { return std::isfinite(v); }
[[maybe_unused]] bool finite(const glm::vec3& v) { return finite(v.x) && finite(v.y) && finite(v.z); }

[[maybe_unused]] void require(bool ok, const char* where, const std::string& reason) {
    if (!ok) throw InputError(where, reason);
}

// n and f are the z of the near and far planes: f < n < 0 (the camera looks down −z).
[[maybe_unused]] void require_near_far(const char* where, double n, double f) {
    require(finite(n) && finite(f), where, "n and f must be finite");
    require(n < 0, where, "n must be negative (the z of the near plane; the camera looks down -z)");
    require(f < n, where, "need f < n (the far plane is further down -z than the near plane)");
}

}  // namespace

// ---------------------------------------------------------------- Part A: model and view

glm::mat4 model_matrix(const glm::vec3& translation, const glm::quat& rotation, const glm::vec3& scale) {
    // BEGIN SOLUTION
    require(finite(translation) && finite(scale) && finite(rotation.w) && finite(rotation.x) &&
                finite(rotation.y) && finite(rotation.z),
            "model_matrix", "translation, rotation and scale must be finite");
    // Lab 1 gives the rotation (double precision, any non-zero quaternion).
    const glm::dmat3 r = lab1::quat_to_matrix(glm::dquat(rotation));
    // T·R·S written out: column j of R·S is s_j times column j of R; the last
    // column is the translation (先线性变换再平移).
    glm::dmat4 m(1.0);
    for (int c = 0; c < 3; ++c) m[c] = glm::dvec4(r[c] * double(scale[c]), 0.0);
    m[3] = glm::dvec4(glm::dvec3(translation), 1.0);
    return glm::mat4(m);
    // END SOLUTION
    // STUDENT: // TODO(Lab2.T1): 「Viewing（观测）变换 › Model（模型）变形」 T·R·S; use lab1::quat_to_matrix.
    // STUDENT: throw rasterlab::NotImplemented("lab 2: model_matrix");
}

glm::mat4 model_matrix(const Node& node) {
    // BEGIN SOLUTION
    if (node.matrix) return *node.matrix;  // glTF: a node has either a matrix or TRS
    return model_matrix(node.translation, node.rotation, node.scale);
    // END SOLUTION
    // STUDENT: // TODO(Lab2.T1): the node's own matrix if it has one, else T·R·S.
    // STUDENT: throw rasterlab::NotImplemented("lab 2: model_matrix(Node)");
}

glm::mat4 view_matrix(const glm::vec3& eye, const glm::vec3& gaze, const glm::vec3& up) {
    // BEGIN SOLUTION
    require(finite(eye), "view_matrix", "eye is not finite");
    require(finite(gaze), "view_matrix", "gaze is not finite");
    require(finite(up), "view_matrix", "up is not finite");
    // In double: the Gram–Schmidt step loses digits when up is nearly parallel to gaze.
    const glm::dvec3 e(eye), g(gaze), t(up);
    require(glm::length(g) > 0, "view_matrix", "gaze is the zero vector");
    require(glm::length(t) > 0, "view_matrix", "up is the zero vector");
    const glm::dvec3 gh = glm::normalize(g);
    const glm::dvec3 th0 = glm::normalize(t);
    // |ĝ × t̂| = sin of the angle between them: 0 for parallel AND antiparallel.
    require(glm::length(glm::cross(gh, th0)) >= double(kParallelSine), "view_matrix",
            "gaze is parallel to up (no unique camera orientation)");
    const glm::dvec3 th = glm::normalize(th0 - glm::dot(th0, gh) * gh);  // t ⟂ g
    const glm::dvec3 x = glm::cross(gh, th);
    // R_view⁻¹ takes the axes X, Y, Z to ĝ×t̂, t̂, −ĝ: those are its columns.
    const glm::dmat4 r_inv(glm::dvec4(x, 0), glm::dvec4(th, 0), glm::dvec4(-gh, 0), glm::dvec4(0, 0, 0, 1));
    const glm::dmat4 r_view = glm::transpose(r_inv);  // orthogonal: inverse = transpose
    glm::dmat4 t_view(1.0);
    t_view[3] = glm::dvec4(-e, 1.0);
    return glm::mat4(r_view * t_view);
    // END SOLUTION
    // STUDENT: // TODO(Lab2.T2): 「Viewing（观测）变换 › view（视图）变换」 M_view = R_view · T_view.
    // STUDENT: // Write R_view⁻¹ (columns ĝ×t̂, t̂, −ĝ; t made ⟂ g), transpose it. Errors: see the header.
    // STUDENT: throw rasterlab::NotImplemented("lab 2: view_matrix");
}

// ---------------------------------------------------------------- Part B: projection

glm::mat4 m_ortho(float l, float r, float b, float t, float n, float f) {
    // BEGIN SOLUTION
    require(finite(l) && finite(r) && finite(b) && finite(t) && finite(n) && finite(f), "m_ortho",
            "l, r, b, t, n, f must be finite");
    require(l < r, "m_ortho", "need l < r");
    require(b < t, "m_ortho", "need b < t");
    require(f < n, "m_ortho", "need f < n (the far plane is further down -z)");
    // The notes' two factors, in double, rounded once at the end.
    glm::dmat4 scale(1.0), centre(1.0);
    scale[0][0] = 2.0 / (double(r) - l);
    scale[1][1] = 2.0 / (double(t) - b);
    scale[2][2] = 2.0 / (double(n) - f);
    centre[3] = glm::dvec4(-(double(r) + l) / 2, -(double(t) + b) / 2, -(double(n) + f) / 2, 1.0);
    return glm::mat4(scale * centre);
    // END SOLUTION
    // STUDENT: // TODO(Lab2.T3): 「Projection (投影) 变换 › 正交投影」 Scale · Translate (centre, then scale).
    // STUDENT: throw rasterlab::NotImplemented("lab 2: m_ortho");
}

glm::mat4 m_persp_to_ortho(float n, float f) {
    // BEGIN SOLUTION
    require_near_far("m_persp_to_ortho", n, f);
    glm::mat4 m(0.0f);  // column-major: m[column][row]
    m[0][0] = n;
    m[1][1] = n;
    m[2][2] = n + f;
    m[3][2] = -(n * f);
    m[2][3] = 1.0f;  // w' = z: the division by z makes far things smaller (近大远小)
    return m;
    // END SOLUTION
    // STUDENT: // TODO(Lab2.T4): 「Projection (投影) 变换 › 透视投影」 the squish; see the handout.
    // STUDENT: throw rasterlab::NotImplemented("lab 2: m_persp_to_ortho");
}

double squished_z(double z, double n, double f) {
    // BEGIN SOLUTION
    require_near_far("squished_z", n, f);
    require(finite(z) && z != 0, "squished_z", "z must be finite and non-zero");
    return n + f - n * f / z;
    // END SOLUTION
    // STUDENT: // TODO(Lab2.T4): the third row of M_persp→ortho, divided by w = z.
    // STUDENT: throw rasterlab::NotImplemented("lab 2: squished_z");
}

glm::mat4 m_persp(float l, float r, float b, float t, float n, float f) {
    // BEGIN SOLUTION
    require_near_far("m_persp", n, f);
    return m_ortho(l, r, b, t, n, f) * m_persp_to_ortho(n, f);
    // END SOLUTION
    // STUDENT: // TODO(Lab2.T5): 「Projection (投影) 变换 › 透视投影」 M_persp = M_ortho · M_persp→ortho.
    // STUDENT: throw rasterlab::NotImplemented("lab 2: m_persp");
}

Frustum frustum_from_fovy(float fovy, float aspect, float n) {
    // BEGIN SOLUTION
    require(finite(fovy) && fovy > 0 && fovy < std::numbers::pi, "frustum_from_fovy",
            "fovy must be in (0, pi) radians");
    require(finite(aspect) && aspect > 0, "frustum_from_fovy", "aspect must be positive");
    require(finite(n) && n < 0, "frustum_from_fovy",
            "n must be negative (the z of the near plane; the camera looks down -z)");
    const double t = -double(n) * std::tan(double(fovy) / 2);
    const double r = double(aspect) * t;
    return Frustum{float(-r), float(r), float(-t), float(t)};
    // END SOLUTION
    // STUDENT: // TODO(Lab2.T6): 「光栅化 › 透视投影补充」 t = |n| tan(fovY/2), r = aspect · t.
    // STUDENT: throw rasterlab::NotImplemented("lab 2: frustum_from_fovy");
}

glm::mat4 m_persp(float fovy, float aspect, float n, float f) {
    // BEGIN SOLUTION
    const Frustum fr = frustum_from_fovy(fovy, aspect, n);
    return m_persp(fr.l, fr.r, fr.b, fr.t, n, f);
    // END SOLUTION
    // STUDENT: // TODO(Lab2.T6): m_persp of frustum_from_fovy(fovy, aspect, n).
    // STUDENT: throw rasterlab::NotImplemented("lab 2: m_persp(fovy)");
}

glm::mat4 m_clip(float fovy, float aspect, float n, float f) {
    // BEGIN SOLUTION
    // (x, y, z, w) and −(x, y, z, w) are the same projective point; the minus
    // makes w = −z, the (positive) distance in front of the camera.
    return -m_persp(fovy, aspect, n, f);
    // END SOLUTION
    // STUDENT: // TODO(Lab2.T7): −1 · m_persp, so that w > 0 in front of the camera.
    // STUDENT: throw rasterlab::NotImplemented("lab 2: m_clip");
}

// ---------------------------------------------------------------- Part C: viewport

glm::mat4 m_viewport(int width, int height) {
    // BEGIN SOLUTION
    require(width >= 1 && height >= 1, "m_viewport", "width and height must be at least 1");
    const float hw = float(width) / 2, hh = float(height) / 2;  // exact: w, h < 2^24
    glm::mat4 m(1.0f);
    m[0][0] = hw;
    m[1][1] = hh;
    m[3][0] = hw;
    m[3][1] = hh;
    return m;
    // END SOLUTION
    // STUDENT: // TODO(Lab2.T8): 「光栅化 › viewport transform」 [−1,1]² → [0,w]×[0,h], z unchanged.
    // STUDENT: throw rasterlab::NotImplemented("lab 2: m_viewport");
}

}  // namespace rasterlab::lab2

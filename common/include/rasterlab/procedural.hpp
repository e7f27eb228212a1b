#pragma once
// Procedural meshes and the standard benchmark scene. All triangles are
// counter-clockwise seen from outside (from +y for the plane); normals and
// uvs follow the conventions of scene.hpp (uv (0,0) = bottom-left of a texture).
#include "rasterlab/scene.hpp"

namespace rasterlab {

// Plane y = 0 over x, z in [-half_size, half_size], cells x cells quads.
// Vertex (k, l), k, l = 0..cells, has index l*(cells+1) + k, position
// (-h + 2h*k/cells, 0, -h + 2h*l/cells) computed in float in that order,
// normal (0,1,0), uv = (x, z) * uv_per_unit. Cell (k, l) with a = (k,l),
// b = (k+1,l), c = (k,l+1), d = (k+1,l+1) gives triangles (a,c,d), (a,d,b).
Mesh make_plane(float half_size = 1.0f, int cells = 1, float uv_per_unit = 1.0f, int material = -1);

// Axis-aligned cube centred at the origin with edge `size`: 24 vertices (4 per
// face, so each face has its own normal), 12 triangles. Each face's uvs run
// (0,0)..(1,1) with v up as seen from outside, faces in the order +x -x +y -y +z -z.
Mesh make_cube(float size = 1.0f, int material = -1);

// UV sphere: vertex (i, j), i = 0..rings, j = 0..segments, index
// i*(segments+1) + j; theta = pi*i/rings, phi = 2*pi*j/segments (in double);
// n = (sin theta cos phi, cos theta, sin theta sin phi) rounded to float,
// position centre + radius*n, uv = (j/segments, i/rings) in float. Cell (i, j)
// with a = (i,j), b = (i,j+1), c = (i+1,j), d = (i+1,j+1) gives triangles
// (a,d,c), (a,b,d). The 2*segments triangles touching the poles have zero (or,
// at the south pole where sin(pi) != 0 in double, ~1e-17) area and are kept,
// as in the benchmark spec. The seam column j = segments repeats j = 0 with u = 1.
Mesh make_uv_sphere(int segments, int rings, float radius = 1.0f, glm::vec3 centre = glm::vec3(0.0f),
                    int material = -1);

// The checkerboard of the benchmark: size x size RGBA8, cells of `cell` texels.
// Texel (s, t) is A = (235,235,235,255) if ((s/cell) xor (t/cell)) & 1, else
// B = (50,90,200,255), stored at Image8::at(s, t): the spec's t = 0 is OpenGL's
// first uploaded row, which is v = 0, which is our row 0 (the bottom row).
Image8 make_checker_image(int size = 1024, int cell = 8);

// The standard benchmark scene of shared/bench/llvmpipe/README.md, exactly:
//   meshes:   0 "sphere" (centre (0,1,0), r 1, 256 x 128), 1 "ground" (64 x 64
//             cells over [-10,10]^2, uv = (x/2, z/2)); both use material 0.
//   material: 0 "checker": base colour factor 1, texture 0, metallic 0,
//             roughness 1, single-sided (back faces are culled in variants a-e).
//   texture:  0 -> image 0 "checker" (1024^2, 8-texel cells), REPEAT/REPEAT,
//             mag LINEAR, min LINEAR_MIPMAP_LINEAR.
//   camera:   0 perspective, yfov 45 deg, aspect 1920/1080, znear 0.1, zfar 100,
//             on node 2 at eye (0,1.5,4) rotated to look at (0,0.5,0) with up +y
//             (the node's world matrix is the inverse of gluLookAt's).
//   light:    0 point light, colour (1,1,1), intensity 30 (E = 30/d^2 as in the
//             spec's shading), on node 3 at (3,5,2).
//   nodes:    0 sphere, 1 ground, 2 camera, 3 light; roots 0 1 2 3, so the
//             draw order is sphere then ground.
// The Blinn-Phong constants of the spec (ambient 0.05, kd 0.7, ks 0.4,
// shininess 64) are not glTF material data; the benchmark code states them.
Scene make_benchmark_scene();

}  // namespace rasterlab

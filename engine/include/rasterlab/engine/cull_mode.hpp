#pragma once
// Which triangles setup drops by their winding (Lab 3's setup_triangle, the render plan).

namespace rasterlab {

enum class CullMode { none, back };

}  // namespace rasterlab

#pragma once
// Every work counter of the renderers, declared once. Code names the constant
// (`report.add_count(counters::triangles_in, n)`), so a misspelt counter does not
// build, and tests check a counter by the same constant. The identifier is the
// counter's stable id (machine-readable output: `rasterlab_render --counters`); the
// text is what `--stats` prints.
#include "rasterlab/report.hpp"

namespace rasterlab::counters {

// The front end: vertex processing, clipping, culling, setup, binning (Lab 3's draw).
RASTERLAB_COUNTER(triangles_in, "triangles in");
RASTERLAB_COUNTER(triangles_clipped, "triangles clipped (partly visible)");
RASTERLAB_COUNTER(triangles_outside, "triangles outside the view volume");
RASTERLAB_COUNTER(triangles_culled, "triangles culled (back faces)");
RASTERLAB_COUNTER(triangles_degenerate, "triangles of zero area (after snapping)");
RASTERLAB_COUNTER(triangles_offscreen, "triangles off screen");
RASTERLAB_COUNTER(triangles_rasterized, "triangles rasterized");
RASTERLAB_COUNTER(bin_entries, "bin entries");
RASTERLAB_COUNTER(draws_culled, "draws culled (bounding box outside the view frustum)");
RASTERLAB_COUNTER(triangles_submitted, "triangles submitted");
RASTERLAB_COUNTER(triangles_reaching_setup, "triangles reaching setup");

// Sampling, depth and shading (Labs 4 and 5).
RASTERLAB_COUNTER(samples_per_pixel, "samples per pixel");
RASTERLAB_COUNTER(samples_covered, "samples covered");
RASTERLAB_COUNTER(sample_buffer_bytes, "sample buffer bytes (per worker, one tile)");
RASTERLAB_COUNTER(depth_buffer_allocations, "depth buffer allocations");
RASTERLAB_COUNTER(fragments, "fragments");
RASTERLAB_COUNTER(fragments_rejected_early, "fragments rejected by the depth test (not shaded: early depth test)");
RASTERLAB_COUNTER(shader_invocations, "shader invocations");
RASTERLAB_COUNTER(shader_invocations_late_depth, "shader invocations with a late depth test");
RASTERLAB_COUNTER(non_finite_values, "non-finite values in the picture");

// The scene's shading inputs (Labs 6 and 7), built once per scene.
RASTERLAB_COUNTER(vertices_lit, "vertices through Vertex Processing (lit draws)");
RASTERLAB_COUNTER(normals_computed, "vertex normals computed or repaired (lit draws)");
RASTERLAB_COUNTER(tangents_from_file, "tangents from the file (vertices)");
RASTERLAB_COUNTER(tangents_computed, "tangents computed (vertices)");
RASTERLAB_COUNTER(textures_decoded, "textures decoded");
RASTERLAB_COUNTER(textures_reused, "textures reused from an earlier frame (the view's cache)");
RASTERLAB_COUNTER(normal_maps_decoded, "normal maps decoded");
RASTERLAB_COUNTER(mipmaps_built, "mipmaps built");
RASTERLAB_COUNTER(ripmaps_built, "ripmaps built");
RASTERLAB_COUNTER(summed_area_tables_built, "summed-area tables built");
RASTERLAB_COUNTER(environment_lookups, "environment lookups (pixels)");

// Per-fragment work of the scene shader (labs/apps/work_counters.hpp).
RASTERLAB_COUNTER(uv_interpolations, "uv interpolations (fragments)");
RASTERLAB_COUNTER(fragments_lit, "fragments lit (lighting evaluated)");
RASTERLAB_COUNTER(fragments_unlit, "fragments unlit (base colour only)");
RASTERLAB_COUNTER(normal_map_lookups, "normal-map lookups (fragments)");
RASTERLAB_COUNTER(reflection_lookups, "environment lookups (reflections)");

// Shadows (Lab 8).
RASTERLAB_COUNTER(shadow_passes, "shadow passes");
RASTERLAB_COUNTER(shadow_triangles_rasterized, "shadow triangles rasterized");
RASTERLAB_COUNTER(shadow_fragments_rasterized, "shadow fragments rasterized");
RASTERLAB_COUNTER(shadow_fragments_stored, "shadow fragments stored");
RASTERLAB_COUNTER(shadow_depth_buffer_allocations, "shadow depth buffer allocations");
RASTERLAB_COUNTER(shadow_colour_pixels_allocated, "shadow colour pixels allocated");
RASTERLAB_COUNTER(shadow_faces_skipped, "shadow map faces skipped (no visible receiver)");
RASTERLAB_COUNTER(shadow_maps_reused, "shadow maps reused from an earlier frame (the view's cache)");
RASTERLAB_COUNTER(lights_skipped_by_shadow_rule, "lights skipped by the shadow rule");

}  // namespace rasterlab::counters

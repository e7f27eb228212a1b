#pragma once
// engine::resolve — Lab4.T3's resolve as the renderer calls it.
//
// A fast path: where Lab 4 is built from the reference solution and
// RASTERLAB_FAST_PATHS is on (the release build: ./lab render, ./lab bench, the
// figures), CMake defines RASTERLAB_FAST_LAB04 for every user of the lab, and the
// engine's SSE2 version (fast/resolve_sse2.hpp) runs instead of lab4::resolve:
// the same bits as the plain reference, which tests/engine/fast_paths.cpp
// checks. A lab built from a student's files never has the define, so a
// student's build always runs the student's own code; the grader's trees turn
// fast paths off, so the reference's run time shown beside a student's is the
// plain reference's. (engine::depth_test_tile in zbuffer.hpp is the other one.)
#include <span>

#include <glm/glm.hpp>

#include "04_antialiasing/antialiasing.hpp"

#if RASTERLAB_FAST_LAB04 && defined(__SSE2__)
#define RASTERLAB_FAST_RESOLVE 1
#include "rasterlab/engine/fast/resolve_sse2.hpp"
#endif

namespace rasterlab::engine {

// The mean of a pixel's samples (Lab4.T3).
inline glm::vec4 resolve(std::span<const glm::vec4> samples) {
#if RASTERLAB_FAST_RESOLVE
    return fast::resolve_sse2(samples);
#else
    return lab4::resolve(samples);
#endif
}

}  // namespace rasterlab::engine

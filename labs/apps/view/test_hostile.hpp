#pragma once
// A hostile Lab 6 for rasterlab_view's browser test (not a lab file): the
// reference Lab 6 with this call at the top of ambient_term (labs/apps/CMakeLists.txt
// writes that copy), so the worker built with it crashes or hangs on chosen
// inputs, as student code might: an ambient coefficient of red 0.125
// dereferences an invalid pointer (SIGSEGV), 0.375 never returns.
#include <atomic>
#include <cstdint>

namespace rasterlab::view {

inline void hostile_ambient(float red) {
    if (red == 0.125f) {
        volatile int* p = reinterpret_cast<volatile int*>(std::uintptr_t{16});
        *p = 1;
    }
    if (red == 0.375f) {
        std::atomic<unsigned long> i{0};
        for (;;) i.fetch_add(1, std::memory_order_relaxed);
    }
}

}  // namespace rasterlab::view

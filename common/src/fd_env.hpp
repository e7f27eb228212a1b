#pragma once
// A file the grader's sandbox opened for the test and passed as a descriptor number in
// an environment variable (grader/sandbox.py, PASSED_FILES): its /proc/self/fd/N path.
#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>

#include "rasterlab/error.hpp"

namespace rasterlab {

// Empty when `name` is not set; Error naming it when it is not a descriptor number.
inline std::optional<std::string> passed_fd_path(const char* name) {
    const char* v = std::getenv(name);
    if (!v || !*v) return std::nullopt;
    const std::string n(v);
    if (n.size() > 9 || !std::all_of(n.begin(), n.end(), [](char c) { return c >= '0' && c <= '9'; }))
        throw Error(std::string("rasterlab: ") + name + "='" + n + "' is not a descriptor number");
    return "/proc/self/fd/" + n;
}

}  // namespace rasterlab

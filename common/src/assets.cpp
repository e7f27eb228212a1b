#include "rasterlab/assets.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace rasterlab {

// RASTERLAB_ASSETS_FD: a descriptor of the assets folder that the grader's sandbox opened
// for a test whose uid may not reach the repository (a tree under a 0700 folder); the
// folder is then read through /proc/self/fd/N. Otherwise the folder of this build's tree.
std::filesystem::path assets_dir() {
    if (const char* fd = std::getenv("RASTERLAB_ASSETS_FD"); fd && *fd) {
        const std::string n(fd);
        if (n.size() <= 9 && std::all_of(n.begin(), n.end(), [](char c) { return c >= '0' && c <= '9'; }))
            return "/proc/self/fd/" + n;
    }
    return RASTERLAB_ASSETS_DIR;
}

}  // namespace rasterlab

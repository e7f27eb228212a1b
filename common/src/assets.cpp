#include "rasterlab/assets.hpp"

#include "fd_env.hpp"

namespace rasterlab {

// RASTERLAB_ASSETS_FD: a descriptor of the assets folder that the grader's sandbox opened
// for a test whose uid may not reach the repository (a tree under a 0700 folder); the
// folder is then read through /proc/self/fd/N. Otherwise the folder of this build's tree.
std::filesystem::path assets_dir() {
    if (auto passed = passed_fd_path("RASTERLAB_ASSETS_FD")) return *passed;
    return RASTERLAB_ASSETS_DIR;
}

}  // namespace rasterlab

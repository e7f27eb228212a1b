// The folder of the course's assets (common/assets: photos and textures the figures and
// studies read). Given as a function, not a macro: the repository's absolute path lives
// in one object of rasterlab_common and is never compiled into a lab's (or a
// student's) code.
#pragma once

#include <filesystem>

namespace rasterlab {

std::filesystem::path assets_dir();

}  // namespace rasterlab

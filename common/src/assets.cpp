#include "rasterlab/assets.hpp"

namespace rasterlab {

std::filesystem::path assets_dir() { return RASTERLAB_ASSETS_DIR; }

}  // namespace rasterlab

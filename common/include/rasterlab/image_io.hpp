#pragma once
// Image files (OpenImageIO underneath, loaded on first use: common/codec/codec.hpp;
// nothing of it leaks into this header).
//
//  * Rows are flipped exactly once, here: an Image's row 0 is the bottom row,
//    a file's first scanline is the top row.
//  * Colour is linear float inside. 8/16-bit files hold sRGB codes for colour
//    (Encoding::srgb) or plain unorm data for normal/height maps
//    (Encoding::linear: code / 255 or code / 65535, no curve). Alpha (the last
//    channel of a 2- or 4-channel image) is always linear. Float files (EXR, HDR)
//    are always linear and read unchanged.
//  * Every failure throws rasterlab::InputError("PATH", "reason"): missing file,
//    not an image, corrupt or truncated data, unsupported channel count (1-4 are
//    supported), a missing output directory, a failed write. Directories are not
//    created on write: a missing one is reported.
#include <filesystem>
#include <vector>

#include "rasterlab/image.hpp"

namespace rasterlab {

enum class Encoding {
    srgb,    // colour: 8/16-bit codes are sRGB-encoded
    linear,  // data: codes are unorm values, no transfer curve
};

struct PngOptions {
    int bits = 8;                    // 8 or 16
    Encoding enc = Encoding::srgb;   // linear: clamp to [0, 1], no curve
    int compression = -1;            // 0..9: that zlib level and no row filter (quick); -1: OpenImageIO's defaults.
                                     // The same pixels either way; only -1 gives write_png's usual bytes.
};

// Any format OpenImageIO reads (PNG, JPEG, EXR, HDR, ...), to linear float.
ImageF read_image(const std::filesystem::path& path, Encoding enc = Encoding::srgb);

// The raw 8-bit codes of an 8-bit file, no conversion. Other bit depths are
// rejected (InputError) rather than silently rescaled.
Image8 read_image8(const std::filesystem::path& path);

void write_png(const std::filesystem::path& path, const ImageF& img, const PngOptions& opt = {});
// The bytes write_png would write (the same encoder and settings), in memory.
std::vector<unsigned char> encode_png(const ImageF& img, const PngOptions& opt = {});
// An animated GIF (looping forever) of 8-bit sRGB frames of one size, 1..100 frames per second.
void write_gif(const std::filesystem::path& path, const std::vector<Image8>& frames, int frames_per_second);
void write_png8(const std::filesystem::path& path, const Image8& img);
// Full 32-bit float channels (never half), lossless compression: bit-exact round trip.
void write_exr(const std::filesystem::path& path, const ImageF& img);

}  // namespace rasterlab

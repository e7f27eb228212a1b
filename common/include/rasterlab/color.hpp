#pragma once
// Colour encoding: the sRGB transfer functions (IEC 61966-2-1) and the
// quantisation of linear floats to 8 and 16 bits.
//
// Inside the renderer colour is linear float. Files are sRGB-encoded (8-bit
// PNG) so that quantisation steps are spread evenly in perceived brightness;
// normal and height maps are data, not colour, and use the plain `unorm`
// functions instead.
//
// Conventions, pinned by tests/common/test_color.cpp:
//  * Encoding clamps to [0, 1] and rounds to nearest (halves round up).
//  * NaN encodes to 0 (it is an error value, not a colour: black keeps it visible).
//  * Alpha is never sRGB-encoded: in the image helpers below, the last channel of a
//    2- or 4-channel image is alpha and is quantised linearly.
#include <cstdint>

#include "rasterlab/image.hpp"

namespace rasterlab {

// The exact piecewise curve: a linear toe below the breakpoint, a 2.4 power above.
// Computed in double and rounded once, so the functions are monotonic in float.
float srgb_to_linear(float encoded);
float linear_to_srgb(float linear);

// Decode of every 8-bit sRGB code, from a table built once.
float srgb8_to_linear(std::uint8_t code);
float srgb16_to_linear(std::uint16_t code);

// Linear float -> sRGB code (clamped, rounded to nearest; NaN -> 0).
std::uint8_t linear_to_srgb8(float linear);
std::uint16_t linear_to_srgb16(float linear);
// linear_to_srgb8 without a pow per value, for whole pictures (write_png):
// the 255 floats at which each code begins, found once by bisection on
// linear_to_srgb8 itself (monotonic), and the code at the start of each of 2048
// buckets of the float's top bits; a value takes its bucket's code and steps
// over the few starts between. The same code as linear_to_srgb8 for every float
// (tested at every step; checked once over all floats in [0, 1]).
std::uint8_t linear_to_srgb8_fast(float linear);

// Plain quantisation without a curve (data images, alpha): code = round(clamp(v) * max).
std::uint8_t to_unorm8(float v);
std::uint16_t to_unorm16(float v);
inline float from_unorm8(std::uint8_t c) { return static_cast<float>(c) / 255.0f; }
inline float from_unorm16(std::uint16_t c) { return static_cast<float>(c) / 65535.0f; }

// True when channel c of an image with `channels` channels is alpha (see above).
inline bool is_alpha_channel(int c, int channels) {
    return (channels == 2 || channels == 4) && c == channels - 1;
}

// Whole-image conversions (colour channels through the curve, alpha linear).
Image8 to_srgb8(const ImageF& linear);
Image16 to_srgb16(const ImageF& linear);
ImageF from_srgb8(const Image8& encoded);
ImageF from_srgb16(const Image16& encoded);

}  // namespace rasterlab

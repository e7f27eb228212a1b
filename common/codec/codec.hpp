#pragma once
// The image codec: OpenImageIO behind a narrow interface, in its own shared module
// (bin/librasterlab_image_codec.so), which common/src/image_io.cpp loads on the first
// read or write of an image file.
//
// Why a module: OpenImageIO brings about 260 shared libraries with it (its format
// plugins: EXR, TIFF, FFmpeg, GDAL, DICOM, ...). Linked into a program, the dynamic
// loader maps and relocates all of them at every start, about 0.3 s of CPU time, and a
// test program starts once per test case. Most test cases never touch an image file;
// loaded on demand, only those that do pay for it.
//
// Both sides are built in one tree by one compiler, so the table below uses C++ types.
// No exception crosses it: every entry returns the empty string on success and
// otherwise the reason, one line, for an InputError("PATH", reason) on the caller's side.
#include <string>
#include <vector>

namespace rasterlab::codec {

enum class Sample { u8, u16, f32 };

// Pixels as stored in a file: the top row first, channels interleaved.
struct Raw {
    int width = 0, height = 0, channels = 0;
    Sample type = Sample::u8;
    std::vector<unsigned char> bytes;
};

struct WriteSpec {
    const char* format = "png";      // the OpenImageIO writer ("png", "openexr"): not the extension
    int width = 0, height = 0, channels = 0;
    Sample type = Sample::u8;
    const void* rows = nullptr;      // top row first
    const char* colorspace = nullptr;  // "sRGB", "Linear", or none
    int compression = -1;            // PNG: 0..9 (that zlib level, no row filter); -1 the defaults
};

struct Api {
    int version;
    // Reads `path` (refused before allocating when it has more than max_pixels pixels,
    // or other than 1 to 4 channels). 8- and 16-bit files keep their type; any other
    // sample type is read as f32.
    std::string (*read)(const std::string& path, long long max_pixels, Raw& out);
    // Writes one image into the file `path` or, when memory is not null, into *memory
    // (path then only names it in messages).
    std::string (*write)(const std::string& path, const WriteSpec& spec, std::vector<unsigned char>* memory);
    // An animated GIF, looping forever: frames of `spec`'s size and channels (8-bit
    // sRGB), each `frame_rows[i]` top row first.
    std::string (*write_gif)(const std::string& path, const WriteSpec& spec,
                             const std::vector<const void*>& frame_rows, int frames_per_second);
};

inline constexpr int kApiVersion = 1;

// The caller's side (common/src/codec_module.cpp): the module beside the running
// program (/proc/self/exe's folder), or the descriptor RASTERLAB_IMAGE_CODEC_FD names
// (the grader's sandbox opens the module for a test whose user may not reach the
// tree), loaded once on the first call, thread-safe.
// Throws rasterlab::Error when it cannot be loaded: the build is incomplete.
const Api& module();
inline constexpr const char* kModuleName = "librasterlab_image_codec.so";
inline constexpr const char* kEntryPoint = "rasterlab_image_codec_api";

}  // namespace rasterlab::codec

// The module's one exported symbol.
extern "C" const rasterlab::codec::Api* rasterlab_image_codec_api();

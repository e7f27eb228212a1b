#include "rasterlab/image_io.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <vector>

#include "codec.hpp"
#include "rasterlab/color.hpp"
#include "rasterlab/error.hpp"

namespace rasterlab {

namespace fs = std::filesystem;

namespace {

// Larger images are refused before allocating: a corrupt header must not
// make us ask for terabytes.
constexpr long long kMaxPixels = 1LL << 28;

void check_readable(const fs::path& path) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (!fs::exists(st)) throw InputError(path.string(), "no such file");
    if (fs::is_directory(st)) throw InputError(path.string(), "is a directory, not an image file");
}

void check_writable(const fs::path& path) {
    fs::path dir = path.parent_path();
    if (dir.empty()) dir = ".";
    std::error_code ec;
    if (!fs::is_directory(dir, ec))
        throw InputError(path.string(), "cannot write: directory " + dir.string() + " does not exist");
}

// libpng prints "libpng error: ..." to stderr by itself before OpenImageIO hears of
// the error, so a damaged PNG would be noisy. We therefore check a PNG's chunk
// structure (every length within the file, every CRC, IHDR first, IEND last) before
// decoding: truncated or corrupted files then fail quietly with a clear reason.
// Damage that keeps valid CRCs (a bad deflate stream written by a buggy encoder)
// is still caught, by libpng, but may print its one line.
std::uint32_t crc32(const unsigned char* p, std::size_t n, std::uint32_t crc) {
    static const auto table = [] {
        std::array<std::uint32_t, 256> t{};
        for (std::uint32_t i = 0; i < 256; ++i) {
            std::uint32_t c = i;
            for (int k = 0; k < 8; ++k) c = (c & 1u) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
            t[i] = c;
        }
        return t;
    }();
    for (std::size_t i = 0; i < n; ++i) crc = table[(crc ^ p[i]) & 0xffu] ^ (crc >> 8);
    return crc;
}

std::uint32_t be32(const unsigned char* p) {
    return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
           std::uint32_t(p[3]);
}

// Empty when the file is not a PNG at all (OpenImageIO decides) or is well formed.
std::string png_structure_problem(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return "cannot open for reading";
    const std::vector<unsigned char> f((std::istreambuf_iterator<char>(in)),
                                       std::istreambuf_iterator<char>());
    static const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (f.size() < 8 || std::memcmp(f.data(), sig, 8) != 0) return {};
    std::size_t pos = 8;
    bool first = true;
    while (pos + 8 <= f.size()) {
        const std::uint32_t len = be32(&f[pos]);
        const std::string type(reinterpret_cast<const char*>(&f[pos + 4]), 4);
        if (first && type != "IHDR") return "corrupt PNG: first chunk is not IHDR";
        first = false;
        if (len > 0x7fffffffu || f.size() - pos - 8 < std::size_t(len) + 4)
            return "truncated PNG: chunk " + type + " at byte " + std::to_string(pos) +
                   " runs past the end of the file (" + std::to_string(f.size()) + " bytes)";
        const std::uint32_t crc = crc32(&f[pos + 4], std::size_t(len) + 4, 0xffffffffu) ^ 0xffffffffu;
        if (crc != be32(&f[pos + 8 + len]))
            return "corrupt PNG: CRC mismatch in chunk " + type + " at byte " + std::to_string(pos);
        if (type == "IEND") return {};
        pos += std::size_t(len) + 12;
    }
    return "truncated PNG: file ends before the IEND chunk";
}

using codec::Sample;

// Pixels as stored in the file (top row first): 8-bit, 16-bit or float samples.
codec::Raw read_raw(const fs::path& path) {
    check_readable(path);
    if (const std::string problem = png_structure_problem(path); !problem.empty())
        throw InputError(path.string(), problem);
    codec::Raw raw;
    if (std::string reason = codec::module().read(path.string(), kMaxPixels, raw); !reason.empty())
        throw InputError(path.string(), reason);
    return raw;
}

const char* sample_name(Sample s) { return s == Sample::u8 ? "uint8" : s == Sample::u16 ? "uint16" : "float"; }

// Copy file rows (top first) into an Image (bottom first), converting each value.
template <class Out, class In, class F>
Image<Out> from_file_rows(const codec::Raw& raw, F convert) {
    Image<Out> img(raw.width, raw.height, raw.channels);
    const auto* src = reinterpret_cast<const In*>(raw.bytes.data());
    const std::size_t row = static_cast<std::size_t>(raw.width) * raw.channels;
    for (int y = 0; y < raw.height; ++y) {
        const In* s = src + static_cast<std::size_t>(raw.height - 1 - y) * row;
        Out* d = img.pixel(0, y);
        for (std::size_t i = 0; i < row; ++i)
            d[i] = convert(s[i], static_cast<int>(i % static_cast<std::size_t>(raw.channels)));
    }
    return img;
}

// Image rows (bottom first) into file order (top first).
template <class T>
std::vector<T> to_file_rows(const Image<T>& img) {
    std::vector<T> out(img.size());
    const std::size_t row = static_cast<std::size_t>(img.width()) * img.channels();
    for (int y = 0; y < img.height(); ++y)
        std::memcpy(out.data() + static_cast<std::size_t>(img.height() - 1 - y) * row,
                    img.pixel(0, y), row * sizeof(T));
    return out;
}

template <class T>
void check_writable_image(const fs::path& path, const Image<T>& img) {
    if (img.empty()) throw InputError(path.string(), "cannot write an empty image");
    if (img.channels() < 1 || img.channels() > 4)
        throw InputError(path.string(), "cannot write " + std::to_string(img.channels()) +
                                            " channels (1 to 4 are supported)");
    check_writable(path);
}

// `format` names the OpenImageIO writer, so the file's extension does not pick it.
// `memory`: write into it instead of the file (path then only names it).
void write_raw(const fs::path& path, const char* format, int width, int height, int channels, Sample type,
               const void* file_rows, const char* colorspace, std::vector<unsigned char>* memory = nullptr,
               int compression = -1) {
    codec::WriteSpec spec;
    spec.format = format;
    spec.width = width;
    spec.height = height;
    spec.channels = channels;
    spec.type = type;
    spec.rows = file_rows;
    spec.colorspace = colorspace;
    spec.compression = compression;
    if (std::string reason = codec::module().write(path.string(), spec, memory); !reason.empty())
        throw InputError(path.string(), reason);
}

}  // namespace

ImageF read_image(const fs::path& path, Encoding enc) {
    const codec::Raw raw = read_raw(path);
    const bool srgb = enc == Encoding::srgb;
    const int ch = raw.channels;
    if (raw.type == Sample::u8)
        return from_file_rows<float, std::uint8_t>(raw, [&](std::uint8_t v, int c) {
            return srgb && !is_alpha_channel(c, ch) ? srgb8_to_linear(v) : from_unorm8(v);
        });
    if (raw.type == Sample::u16)
        return from_file_rows<float, std::uint16_t>(raw, [&](std::uint16_t v, int c) {
            return srgb && !is_alpha_channel(c, ch) ? srgb16_to_linear(v) : from_unorm16(v);
        });
    return from_file_rows<float, float>(raw, [](float v, int) { return v; });
}

Image8 read_image8(const fs::path& path) {
    const codec::Raw raw = read_raw(path);
    if (raw.type != Sample::u8)
        throw InputError(path.string(), std::string("is a ") + sample_name(raw.type) +
                                            " image; read_image8 expects 8-bit data");
    return from_file_rows<std::uint8_t, std::uint8_t>(raw, [](std::uint8_t v, int) { return v; });
}

namespace {

// write_png's encoding, into the file `path` or (proxy) into memory.
void png_out(const fs::path& path, const ImageF& img, const PngOptions& opt, std::vector<unsigned char>* memory) {
    if (opt.bits != 8 && opt.bits != 16)
        throw InputError(path.string(),
                         "PNG bit depth " + std::to_string(opt.bits) + " (8 or 16 are supported)");
    if (memory) {
        if (img.width() <= 0 || img.height() <= 0 || img.channels() < 1 || img.channels() > 4)
            throw InputError(path.string(), "cannot encode an image of " + std::to_string(img.width()) + "x" +
                                                std::to_string(img.height()) + "x" + std::to_string(img.channels()));
    } else {
        check_writable_image(path, img);
    }
    const bool srgb = opt.enc == Encoding::srgb;
    const char* cs = srgb ? "sRGB" : nullptr;  // data images carry no colour-space tag
    const int ch = img.channels();
    auto encode = [&](auto to_code, auto to_unorm) {
        using Code = decltype(to_unorm(0.0f));
        Image<Code> q(img.width(), img.height(), ch);
        for (std::size_t i = 0; i < img.size(); ++i) {
            const int c = static_cast<int>(i % static_cast<std::size_t>(ch));
            q.data()[i] = srgb && !is_alpha_channel(c, ch) ? to_code(img.data()[i])
                                                           : to_unorm(img.data()[i]);
        }
        return q;
    };
    if (opt.bits == 8) {
        const Image8 q = encode(linear_to_srgb8_fast, to_unorm8);
        const auto rows = to_file_rows(q);
        write_raw(path, "png", q.width(), q.height(), ch, Sample::u8, rows.data(), cs, memory, opt.compression);
    } else {
        const Image16 q = encode(linear_to_srgb16, to_unorm16);
        const auto rows = to_file_rows(q);
        write_raw(path, "png", q.width(), q.height(), ch, Sample::u16, rows.data(), cs, memory, opt.compression);
    }
}

}  // namespace

void write_png(const fs::path& path, const ImageF& img, const PngOptions& opt) { png_out(path, img, opt, nullptr); }

std::vector<unsigned char> encode_png(const ImageF& img, const PngOptions& opt) {
    std::vector<unsigned char> bytes;
    png_out("(PNG in memory)", img, opt, &bytes);
    return bytes;
}

void write_gif(const fs::path& path, const std::vector<Image8>& frames, int frames_per_second) {
    if (frames.empty()) throw InputError(path.string(), "no frames to write");
    if (frames_per_second < 1 || frames_per_second > 100)
        throw InputError(path.string(), "frames per second " + std::to_string(frames_per_second) + " (1 to 100)");
    for (const Image8& f : frames) {
        if (f.width() != frames[0].width() || f.height() != frames[0].height() || f.channels() != frames[0].channels())
            throw InputError(path.string(), "the frames differ in size or channels");
        check_writable_image(path, f);
    }
    std::vector<std::vector<std::uint8_t>> rows;
    std::vector<const void*> frame_rows;
    rows.reserve(frames.size());
    for (const Image8& f : frames) frame_rows.push_back(rows.emplace_back(to_file_rows(f)).data());
    codec::WriteSpec spec;
    spec.width = frames[0].width();
    spec.height = frames[0].height();
    spec.channels = frames[0].channels();
    if (std::string reason = codec::module().write_gif(path.string(), spec, frame_rows, frames_per_second);
        !reason.empty())
        throw InputError(path.string(), reason);
}

void write_png8(const fs::path& path, const Image8& img) {
    check_writable_image(path, img);
    const auto rows = to_file_rows(img);
    write_raw(path, "png", img.width(), img.height(), img.channels(), Sample::u8,
              rows.data(), nullptr);
}

void write_exr(const fs::path& path, const ImageF& img) {
    check_writable_image(path, img);
    const auto rows = to_file_rows(img);
    write_raw(path, "openexr", img.width(), img.height(), img.channels(), Sample::f32,
              rows.data(), "Linear");
}

}  // namespace rasterlab

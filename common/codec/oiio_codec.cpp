// The image codec module on OpenImageIO (codec.hpp says why it is a module).
// Nothing here throws out: OpenImageIO reports errors through return values and
// per-object and per-thread queues, which are always emptied (so it never prints
// "pending error" warnings at exit) and folded into the returned reason, one line.
#include "codec.hpp"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>

#include <cstring>
#include <exception>
#include <memory>
#include <string>
#include <vector>

namespace {

using rasterlab::codec::Raw;
using rasterlab::codec::Sample;
using rasterlab::codec::WriteSpec;

std::string tidy(std::string msg) {
    while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
    for (char& c : msg)
        if (c == '\n') c = ' ';
    return msg;
}

std::string with_detail(const std::string& reason, const std::string& detail) {
    const std::string d = tidy(detail);
    return d.empty() ? reason : reason + " (" + d + ")";
}

OIIO::TypeDesc type_of(Sample s) {
    switch (s) {
        case Sample::u8: return OIIO::TypeDesc::UINT8;
        case Sample::u16: return OIIO::TypeDesc::UINT16;
        case Sample::f32: break;
    }
    return OIIO::TypeDesc::FLOAT;
}

std::size_t size_of(Sample s) { return s == Sample::u8 ? 1 : s == Sample::u16 ? 2 : 4; }

std::string read_file(const std::string& path, long long max_pixels, Raw& raw) {
    OIIO::geterror();  // drop any stale message of this thread
    OIIO::ImageSpec config;
    // Keep alpha as stored: OpenImageIO would otherwise premultiply on read.
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in) return with_detail("not a readable image", OIIO::geterror());
    const OIIO::ImageSpec spec = in->spec();
    auto fail = [&](const std::string& reason) {
        in->geterror();
        in->close();
        return reason;
    };
    if (spec.width <= 0 || spec.height <= 0 || spec.depth != 1)
        return fail("unsupported image size " + std::to_string(spec.width) + "x" +
                    std::to_string(spec.height) + "x" + std::to_string(spec.depth));
    if (static_cast<long long>(spec.width) * spec.height > max_pixels)
        return fail("image too large (" + std::to_string(spec.width) + "x" + std::to_string(spec.height) + ")");
    if (spec.nchannels < 1 || spec.nchannels > 4)
        return fail("unsupported channel count " + std::to_string(spec.nchannels) + " (1 to 4 are supported)");
    raw.width = spec.width;
    raw.height = spec.height;
    raw.channels = spec.nchannels;
    raw.type = spec.format == OIIO::TypeDesc::UINT8    ? Sample::u8
               : spec.format == OIIO::TypeDesc::UINT16 ? Sample::u16
                                                       : Sample::f32;  // half/float files, and anything else
    raw.bytes.resize(static_cast<std::size_t>(raw.width) * raw.height * raw.channels * size_of(raw.type));
    if (!in->read_image(0, 0, 0, raw.channels, type_of(raw.type), raw.bytes.data())) {
        const std::string detail = in->geterror();
        in->close();
        return with_detail("corrupt or truncated image data", detail);
    }
    in->close();
    in->geterror();
    return {};
}

OIIO::ImageSpec spec_of(const WriteSpec& w) {
    OIIO::ImageSpec spec(w.width, w.height, w.channels, type_of(w.type));
    if (w.channels == 1) spec.channelnames = {"Y"};
    if (w.channels == 2) {
        spec.channelnames = {"Y", "A"};
        spec.alpha_channel = 1;
    }
    spec.attribute("oiio:UnassociatedAlpha", 1);  // write alpha as given, no un-premultiply
    if (w.colorspace) spec.attribute("oiio:ColorSpace", w.colorspace);
    if (std::strcmp(w.format, "openexr") == 0) spec.attribute("compression", "zip");  // lossless
    if (w.compression >= 0 && std::strcmp(w.format, "png") == 0) {  // quick: a zlib level, no row filter
        spec.attribute("png:compressionLevel", w.compression < 9 ? w.compression : 9);
        spec.attribute("png:filter", 8);  // PNG_FILTER_NONE
    }
    return spec;
}

std::string write_file(const std::string& path, const WriteSpec& w, std::vector<unsigned char>* memory) {
    OIIO::geterror();
    auto out = OIIO::ImageOutput::create(w.format);
    if (!out) return with_detail(std::string("no ") + w.format + " writer", OIIO::geterror());
    std::unique_ptr<OIIO::Filesystem::IOVecOutput> proxy;
    if (memory) {
        proxy = std::make_unique<OIIO::Filesystem::IOVecOutput>(*memory);
        if (!out->supports("ioproxy") || !out->set_ioproxy(proxy.get()))
            return std::string("the ") + w.format + " writer cannot write to memory";
    }
    if (!out->open(path, spec_of(w))) return with_detail("cannot open for writing", out->geterror());
    const bool wrote = out->write_image(type_of(w.type), w.rows);
    const std::string write_detail = wrote ? std::string() : out->geterror();
    const bool closed = out->close();
    if (!wrote || !closed) return with_detail("write failed", wrote ? out->geterror() : write_detail);
    return {};
}

std::string write_gif_file(const std::string& path, const WriteSpec& w, const std::vector<const void*>& frames,
                           int frames_per_second) {
    OIIO::geterror();
    auto out = OIIO::ImageOutput::create("gif");
    if (!out) return with_detail("no gif writer", OIIO::geterror());
    if (!out->supports("multiimage") || !out->supports("appendsubimage"))
        return "this OpenImageIO's gif writer cannot write an animation";
    OIIO::ImageSpec spec(w.width, w.height, w.channels, OIIO::TypeDesc::UINT8);
    const int fps[2] = {frames_per_second, 1};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, fps);
    spec.attribute("oiio:LoopCount", 0);  // forever
    spec.attribute("oiio:ColorSpace", "sRGB");
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const bool opened = i == 0 ? out->open(path, spec) : out->open(path, spec, OIIO::ImageOutput::AppendSubimage);
        if (!opened) return with_detail("cannot open for writing", out->geterror());
        if (!out->write_image(OIIO::TypeDesc::UINT8, frames[i])) return with_detail("write failed", out->geterror());
    }
    if (!out->close()) return with_detail("write failed", out->geterror());
    return {};
}

// The entries: no exception leaves the module (an allocation failure becomes a reason).
template <class F>
std::string guarded(F f) noexcept {
    try {
        return f();
    } catch (const std::exception& e) {
        return with_detail("image codec failed", e.what());
    } catch (...) {
        return "image codec failed";
    }
}

std::string read_entry(const std::string& path, long long max_pixels, Raw& out) {
    return guarded([&] { return read_file(path, max_pixels, out); });
}
std::string write_entry(const std::string& path, const WriteSpec& spec, std::vector<unsigned char>* memory) {
    return guarded([&] { return write_file(path, spec, memory); });
}
std::string gif_entry(const std::string& path, const WriteSpec& spec, const std::vector<const void*>& frames,
                      int frames_per_second) {
    return guarded([&] { return write_gif_file(path, spec, frames, frames_per_second); });
}

constexpr rasterlab::codec::Api kApi{rasterlab::codec::kApiVersion, read_entry, write_entry, gif_entry};

}  // namespace

extern "C" __attribute__((visibility("default"))) const rasterlab::codec::Api* rasterlab_image_codec_api() {
    return &kApi;
}

// Image files: round trips, the one row flip (checked against OpenCV's own
// reader/writer), alpha handling, and every bad-input path.
#include "support/catch.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "rasterlab/color.hpp"
#include "rasterlab/error.hpp"
#include "rasterlab/image_io.hpp"
#include "support/support.hpp"

using namespace rasterlab;
namespace fs = std::filesystem;

namespace {

fs::path image_scratch(const std::string& name) { return test::scratch_dir("common/image_io") / name; }

// sRGB code of a linear value, from the standard's formula (not color.cpp).
int ref_srgb8(double l) {
    const double e = l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
    return static_cast<int>(std::floor(e * 255.0 + 0.5));
}

// Runs f with stderr redirected to a file; returns what was printed.
std::string capture_stderr(const std::function<void()>& f) {
    const fs::path log = image_scratch("stderr.log");
    std::fflush(stderr);
    const int saved = dup(2);
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 2);
    close(fd);
    try {
        f();
    } catch (...) {
        std::fflush(stderr);
        dup2(saved, 2);
        close(saved);
        throw;
    }
    std::fflush(stderr);
    dup2(saved, 2);
    close(saved);
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// f must throw InputError whose message names `path`, and print nothing itself.
void require_input_error(const std::function<void()>& f, const fs::path& path) {
    std::string what, printed;
    bool thrown = false;
    printed = capture_stderr([&] {
        try {
            f();
        } catch (const InputError& e) {
            thrown = true;
            what = e.what();
        }
    });
    INFO("what(): " << what);
    INFO("stderr: " << printed);
    REQUIRE(thrown);
    CHECK(what.find(path.string()) != std::string::npos);
    CHECK(printed.empty());
}

void write_bytes(const fs::path& p, const std::string& bytes) {
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out << bytes;
}

std::string read_bytes(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace

TEST_CASE("common.image_io.png8.srgb_roundtrip", "[common]") {
    // Values that are exactly decodable codes survive write + read bit for bit.
    ImageF img(16, 16, 3);
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            for (int c = 0; c < 3; ++c)
                img.at(x, y, c) = srgb8_to_linear(static_cast<std::uint8_t>((y * 16 + x + 85 * c) % 256));
    const fs::path p = image_scratch("rt8.png");
    write_png(p, img);
    const ImageF back = read_image(p);
    CHECK(back == img);
    // The codes in the file, read by OpenCV (BGR, top row first), are the sRGB codes.
    const cv::Mat m = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
    REQUIRE(m.type() == CV_8UC3);
    REQUIRE(m.rows == 16);
    int bad = 0;
    for (int y = 0; y < 16; ++y)
        for (int x = 0; x < 16; ++x)
            for (int c = 0; c < 3; ++c) {
                const int code = (y * 16 + x + 85 * c) % 256;
                if (m.at<cv::Vec3b>(15 - y, x)[2 - c] != code) ++bad;
            }
    CHECK(bad == 0);
}

TEST_CASE("common.image_io.png8.quantisation_error", "[common]") {
    // Arbitrary linear values come back within half an 8-bit sRGB step.
    ImageF img(64, 1, 1);
    for (int x = 0; x < 64; ++x) img.at(x, 0) = static_cast<float>(x) / 63.0f;
    const fs::path p = image_scratch("q8.png");
    write_png(p, img);
    const Image8 codes = read_image8(p);
    for (int x = 0; x < 64; ++x) CHECK(codes.at(x, 0) == ref_srgb8(x / 63.0));
}

TEST_CASE("common.image_io.png16.linear_roundtrip", "[common]") {
    ImageF img(32, 8, 4);
    for (std::size_t i = 0; i < img.size(); ++i)
        img.data()[i] = static_cast<float>((i * 2654435761u) % 65536u) / 65535.0f;
    const fs::path p = image_scratch("rt16.png");
    write_png(p, img, PngOptions{16, Encoding::linear});
    const ImageF back = read_image(p, Encoding::linear);
    CHECK(back == img);  // codes / 65535 are reproduced exactly
    // Values between codes: within half a step (1/65535 / 2).
    ImageF odd(7, 3, 1);
    for (std::size_t i = 0; i < odd.size(); ++i) odd.data()[i] = static_cast<float>(i) * 0.0471f;
    write_png(p, odd, PngOptions{16, Encoding::linear});
    const ImageF b2 = read_image(p, Encoding::linear);
    for (std::size_t i = 0; i < odd.size(); ++i)
        CHECK(std::fabs(b2.data()[i] - odd.data()[i]) <= 0.5f / 65535.0f + 1e-7f);
    // The file really holds 16-bit codes.
    const cv::Mat m = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
    CHECK(m.depth() == CV_16U);
    // Image pixel (2, 0) is on the bottom row: the file's last scanline, row 2.
    CHECK(m.at<std::uint16_t>(2, 2) ==
          static_cast<int>(std::floor(static_cast<double>(odd.at(2, 0)) * 65535 + 0.5)));
}

TEST_CASE("common.image_io.png16.srgb_roundtrip", "[common]") {
    ImageF img(256, 1, 3);
    for (std::size_t i = 0; i < img.size(); ++i)
        img.data()[i] = srgb16_to_linear(static_cast<std::uint16_t>(i * 85));
    const fs::path p = image_scratch("rt16s.png");
    write_png(p, img, PngOptions{16, Encoding::srgb});
    CHECK(read_image(p) == img);
}

TEST_CASE("common.image_io.png8.linear_data", "[common]") {
    // Normal/height maps: codes / 255, no curve.
    Image8 codes(3, 2, 3);
    for (std::size_t i = 0; i < codes.size(); ++i) codes.data()[i] = static_cast<std::uint8_t>(i * 40);
    const fs::path p = image_scratch("data8.png");
    write_png8(p, codes);
    CHECK(read_image8(p) == codes);
    const ImageF lin = read_image(p, Encoding::linear);
    for (std::size_t i = 0; i < codes.size(); ++i)
        CHECK(lin.data()[i] == static_cast<float>(codes.data()[i]) / 255.0f);
}

TEST_CASE("common.image_io.png.alpha_unassociated", "[common]") {
    // Colour under alpha 0 must survive (no premultiply on read or write), and
    // alpha is stored linearly.
    ImageF img(2, 1, 4);
    const float px0[4] = {0.5f, 0.2f, 1.0f, 0.0f};
    const float px1[4] = {0.2f, 0.2f, 0.2f, 0.5f};
    for (int c = 0; c < 4; ++c) {
        img.at(0, 0, c) = px0[c];
        img.at(1, 0, c) = px1[c];
    }
    const fs::path p = image_scratch("alpha.png");
    write_png(p, img);
    const cv::Mat m = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
    REQUIRE(m.type() == CV_8UC4);
    const cv::Vec4b a = m.at<cv::Vec4b>(0, 0), b = m.at<cv::Vec4b>(0, 1);
    CHECK(a[2] == ref_srgb8(0.5));  // OpenCV order is B G R A
    CHECK(a[1] == ref_srgb8(0.2));
    CHECK(a[0] == 255);
    CHECK(a[3] == 0);
    CHECK(b[2] == ref_srgb8(0.2));
    CHECK(b[3] == 128);
    const Image8 raw = read_image8(p);
    CHECK(raw.at(0, 0, 0) == ref_srgb8(0.5));
    CHECK(raw.at(1, 0, 3) == 128);
    // Grey + alpha.
    ImageF ga(1, 1, 2);
    ga.at(0, 0, 0) = 0.5f;
    ga.at(0, 0, 1) = 0.0f;
    write_png(p, ga);
    const Image8 r2 = read_image8(p);
    REQUIRE(r2.channels() == 2);
    CHECK(r2.at(0, 0, 0) == ref_srgb8(0.5));
    CHECK(r2.at(0, 0, 1) == 0);
}

TEST_CASE("common.image_io.exr.float_bit_exact", "[common]") {
    for (int ch = 1; ch <= 4; ++ch) {
        ImageF img(9, 5, ch);
        for (std::size_t i = 0; i < img.size(); ++i)
            img.data()[i] = (static_cast<float>(i) - 20.0f) * 0.37f + 1e-3f * static_cast<float>(i % 7);
        img.data()[0] = 12345.678f;
        img.data()[1] = -1e-30f;
        img.data()[2] = 3.4e38f;
        img.data()[3] = 1.0f / 3.0f;
        const fs::path p = image_scratch("float" + std::to_string(ch) + ".exr");
        write_exr(p, img);
        const ImageF back = read_image(p, Encoding::srgb);  // float files ignore the encoding
        REQUIRE(back.width() == 9);
        REQUIRE(back.height() == 5);
        REQUIRE(back.channels() == ch);
        CHECK(std::memcmp(back.data(), img.data(), img.size() * sizeof(float)) == 0);
    }
}

TEST_CASE("common.image_io.orientation.write_flips_once", "[common]") {
    // Image row 0 is the bottom: the FILE's last scanline must be red.
    ImageF img(4, 3, 3, 0.0f);
    for (int x = 0; x < 4; ++x) {
        img.at(x, 0, 0) = 1.0f;  // bottom row red
        img.at(x, 2, 2) = 1.0f;  // top row blue
    }
    const fs::path p = image_scratch("orient.png");
    write_png(p, img);
    const cv::Mat m = cv::imread(p.string(), cv::IMREAD_UNCHANGED);
    REQUIRE(m.rows == 3);
    REQUIRE(m.cols == 4);
    for (int x = 0; x < 4; ++x) {
        CHECK(m.at<cv::Vec3b>(2, x) == cv::Vec3b(0, 0, 255));  // last scanline: red (BGR)
        CHECK(m.at<cv::Vec3b>(0, x) == cv::Vec3b(255, 0, 0));  // first scanline: blue
        CHECK(m.at<cv::Vec3b>(1, x) == cv::Vec3b(0, 0, 0));
    }
}

TEST_CASE("common.image_io.orientation.read_flips_once", "[common]") {
    // A file written by OpenCV with a green FIRST scanline reads as a green TOP row.
    cv::Mat m(5, 2, CV_8UC3, cv::Scalar(0, 0, 0));
    m.row(0).setTo(cv::Scalar(0, 255, 0));
    const fs::path p = image_scratch("orient_cv.png");
    REQUIRE(cv::imwrite(p.string(), m));
    const Image8 img = read_image8(p);
    REQUIRE(img.height() == 5);
    CHECK(img.at(1, 4, 1) == 255);  // top row (y = h-1) green
    CHECK(img.at(1, 0, 1) == 0);
    const ImageF f = read_image(p);
    CHECK(f.at(0, 4, 1) == 1.0f);
    // And EXR through our own writer and reader keeps row 0 at the bottom.
    ImageF e(1, 2, 1);
    e.at(0, 0) = -2.0f;
    e.at(0, 1) = 5.0f;
    write_exr(image_scratch("orient.exr"), e);
    CHECK(read_image(image_scratch("orient.exr")) == e);
}

TEST_CASE("common.image_io.jpeg.reads", "[common]") {
    cv::Mat m(8, 8, CV_8UC3, cv::Scalar(200, 100, 50));
    const fs::path p = image_scratch("flat.jpg");
    REQUIRE(cv::imwrite(p.string(), m));
    const ImageF img = read_image(p);
    REQUIRE(img.channels() == 3);
    REQUIRE(img.width() == 8);
    // A flat JPEG decodes to (nearly) its colour: R = 50, G = 100, B = 200 codes.
    CHECK(img.at(3, 3, 0) == Approx(srgb8_to_linear(50)).margin(0.01));
    CHECK(img.at(3, 3, 2) == Approx(srgb8_to_linear(200)).margin(0.01));
}

TEST_CASE("common.image_io.bad.missing_file", "[common][extreme]") {
    const fs::path p = image_scratch("does_not_exist.png");
    fs::remove(p);
    require_input_error([&] { (void)read_image(p); }, p);
    require_input_error([&] { (void)read_image8(p); }, p);
}

TEST_CASE("common.image_io.bad.directory_as_file", "[common][extreme]") {
    const fs::path p = test::scratch_dir("common/image_io/a_directory.png");
    require_input_error([&] { (void)read_image(p); }, p);
}

TEST_CASE("common.image_io.bad.garbage_png", "[common][extreme]") {
    const fs::path p = image_scratch("garbage.png");
    std::string junk(300, '\0');
    for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<char>((i * 37 + 11) & 0xff);
    write_bytes(p, junk);
    require_input_error([&] { (void)read_image(p); }, p);
}

TEST_CASE("common.image_io.bad.text_renamed_png", "[common][extreme]") {
    const fs::path p = image_scratch("text.png");
    write_bytes(p, "this is a text file, not a picture\n");
    require_input_error([&] { (void)read_image(p); }, p);
}

TEST_CASE("common.image_io.bad.truncated_png", "[common][extreme]") {
    ImageF img(64, 64, 3);
    for (std::size_t i = 0; i < img.size(); ++i)
        img.data()[i] = static_cast<float>((i * 7919) % 1000) / 1000.0f;  // incompressible-ish
    const fs::path good = image_scratch("whole.png");
    write_png(good, img);
    const std::string bytes = read_bytes(good);
    REQUIRE(bytes.size() > 200);
    const fs::path p = image_scratch("truncated.png");
    write_bytes(p, bytes.substr(0, bytes.size() / 2));
    require_input_error([&] { (void)read_image(p); }, p);
    // Only the signature and part of the header.
    write_bytes(p, bytes.substr(0, 20));
    require_input_error([&] { (void)read_image(p); }, p);
    write_bytes(p, "");
    require_input_error([&] { (void)read_image(p); }, p);
}

TEST_CASE("common.image_io.bad.damaged_png", "[common][extreme]") {
    const fs::path good = image_scratch("whole2.png");
    write_png(good, ImageF(32, 32, 3, 0.3f));
    std::string bytes = read_bytes(good);
    REQUIRE(bytes.size() > 100);
    const fs::path p = image_scratch("damaged.png");
    bytes[bytes.size() - 20] = static_cast<char>(bytes[bytes.size() - 20] ^ 0x5a);  // inside IDAT
    write_bytes(p, bytes);
    require_input_error([&] { (void)read_image(p); }, p);
    // A valid signature followed by junk.
    write_bytes(p, bytes.substr(0, 8) + std::string(64, 'x'));
    require_input_error([&] { (void)read_image(p); }, p);
}

TEST_CASE("common.image_io.bad.truncated_jpeg", "[common][extreme]") {
    cv::Mat m(64, 64, CV_8UC3);
    cv::randu(m, 0, 255);
    const fs::path good = image_scratch("whole.jpg");
    REQUIRE(cv::imwrite(good.string(), m));
    const std::string bytes = read_bytes(good);
    const fs::path p = image_scratch("truncated.jpg");
    write_bytes(p, bytes.substr(0, 100));
    require_input_error([&] { (void)read_image(p); }, p);
}

TEST_CASE("common.image_io.bad.read_image8_on_16bit", "[common][extreme]") {
    const fs::path p = image_scratch("sixteen.png");
    write_png(p, ImageF(2, 2, 1, 0.5f), PngOptions{16, Encoding::linear});
    require_input_error([&] { (void)read_image8(p); }, p);
}

TEST_CASE("common.image_io.bad.write_missing_directory", "[common][extreme]") {
    const fs::path dir = image_scratch("no_such_dir");
    fs::remove_all(dir);
    const fs::path p = dir / "out.png";
    require_input_error([&] { write_png(p, ImageF(2, 2, 3)); }, p);
    require_input_error([&] { write_png8(p, Image8(2, 2, 3)); }, p);
    const fs::path e = dir / "out.exr";
    require_input_error([&] { write_exr(e, ImageF(2, 2, 3)); }, e);
    CHECK_FALSE(fs::exists(dir));  // not created behind the caller's back
}

TEST_CASE("common.image_io.bad.unwritable_images", "[common][extreme]") {
    const fs::path p = image_scratch("bad_write.png");
    require_input_error([&] { write_png(p, ImageF(2, 2, 5)); }, p);    // 5 channels
    require_input_error([&] { write_png(p, ImageF()); }, p);           // empty
    require_input_error([&] { write_png(p, ImageF(0, 3, 3)); }, p);    // 0 wide
    require_input_error([&] { write_png(p, ImageF(1, 1, 3), PngOptions{12, Encoding::srgb}); }, p);
    require_input_error([&] { write_exr(image_scratch("bad.exr"), ImageF(3, 3, 6)); }, image_scratch("bad.exr"));
}

TEST_CASE("common.image_io.extreme.one_pixel_and_non_finite", "[common][extreme]") {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const float inf = std::numeric_limits<float>::infinity();
    ImageF img(1, 1, 4);
    img.at(0, 0, 0) = nan;   // encodes to 0
    img.at(0, 0, 1) = inf;   // clamps to 1
    img.at(0, 0, 2) = -inf;  // clamps to 0
    img.at(0, 0, 3) = nan;   // alpha NaN -> 0
    const fs::path p = image_scratch("nonfinite.png");
    write_png(p, img);
    const Image8 q = read_image8(p);
    CHECK(q.at(0, 0, 0) == 0);
    CHECK(q.at(0, 0, 1) == 255);
    CHECK(q.at(0, 0, 2) == 0);
    CHECK(q.at(0, 0, 3) == 0);
    // EXR stores non-finite floats as they are.
    const fs::path e = image_scratch("nonfinite.exr");
    write_exr(e, img);
    const ImageF back = read_image(e);
    CHECK(std::isnan(back.at(0, 0, 0)));
    CHECK(back.at(0, 0, 1) == inf);
    CHECK(back.at(0, 0, 2) == -inf);
}

// encode_png is write_png into memory: the same bytes with the default settings;
// a quick compression level gives other bytes but, read back (OpenCV, an
// independent PNG reader), the same pixels.
TEST_CASE("common.image_io.encode_png.same_as_write_png", "[common]") {
    ImageF img(37, 23, 4);
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            for (int c = 0; c < 4; ++c) img.at(x, y, c) = c == 3 ? 1.0f : static_cast<float>((x * 7 + y * 13 + c * 29) % 97) / 96.0f;
    const fs::path path = image_scratch("encode.png");
    write_png(path, img);
    std::ifstream f(path, std::ios::binary);
    const std::vector<unsigned char> file((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    CHECK(encode_png(img) == file);
    for (const int level : {0, 1, 9}) {
        const std::vector<unsigned char> quick = encode_png(img, PngOptions{8, Encoding::srgb, level});
        const cv::Mat a = cv::imdecode(cv::Mat(1, static_cast<int>(quick.size()), CV_8U, const_cast<unsigned char*>(quick.data())),
                                       cv::IMREAD_UNCHANGED);
        const cv::Mat b = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
        REQUIRE(a.size() == b.size());
        REQUIRE(a.type() == b.type());
        CAPTURE(level);
        CHECK(cv::norm(a, b, cv::NORM_INF) == 0.0);
    }
    CHECK_THROWS_AS(encode_png(ImageF(0, 0, 4)), InputError);
}

// write_gif: an animated GIF, one image per frame (OpenCV reads the first; the file has one
// graphic control block per frame), and bad frame lists are InputErrors naming the file.
TEST_CASE("common.image_io.write_gif", "[common]") {
    std::vector<Image8> frames;
    for (int k = 0; k < 3; ++k) {
        Image8 f(16, 8, 4);
        for (int y = 0; y < 8; ++y)
            for (int x = 0; x < 16; ++x) {
                f.at(x, y, 0) = static_cast<std::uint8_t>(80 * k);
                f.at(x, y, 1) = static_cast<std::uint8_t>(16 * x);
                f.at(x, y, 2) = static_cast<std::uint8_t>(30 * y);
                f.at(x, y, 3) = 255;
            }
        frames.push_back(f);
    }
    const fs::path path = image_scratch("anim.gif");
    write_gif(path, frames, 10);
    std::ifstream f(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    CHECK(bytes.rfind("GIF89a", 0) == 0);
    std::size_t gce = 0;
    for (std::size_t p = bytes.find("\x21\xf9\x04"); p != std::string::npos; p = bytes.find("\x21\xf9\x04", p + 1)) ++gce;
    CHECK(gce == 3);
    CHECK_THROWS_WITH(write_gif(path, {}, 10), Catch::Matchers::ContainsSubstring("anim.gif") && Catch::Matchers::ContainsSubstring("no frames"));
    CHECK_THROWS_WITH(write_gif(path, frames, 0), Catch::Matchers::ContainsSubstring("frames per second"));
    frames[1] = Image8(8, 8, 4);
    CHECK_THROWS_WITH(write_gif(path, frames, 10), Catch::Matchers::ContainsSubstring("differ in size"));
}

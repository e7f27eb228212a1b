// Lab4.S4 box_filter and Lab4.S5 convolve_dft: the convolution theorem, the
// box as a low-pass filter, the errata on blurring, and filter-then-sample.
// References: direct spatial sums (sampling_util.hpp), OpenCV's cv::blur on a
// wrap-padded copy, the box's analytic frequency response sin(πkf)/(k·sin(πf)),
// and energies measured with cv::dft directly.
#include "support/catch.hpp"

#include <opencv2/imgproc.hpp>

#include "rasterlab/image_io.hpp"
#include "sampling_util.hpp"

using namespace lab4test;

namespace {

// OpenCV's box filter on a wrap-padded copy, cropped back: an independent
// periodic box (cv::blur's default anchor is k/2, the contract's window).
ImageF box_opencv(const ImageF& img, int k) {
    cv::Mat padded, blurred;
    cv::copyMakeBorder(to_mat(img, CV_64F), padded, k, k, k, k, cv::BORDER_WRAP);
    cv::blur(padded, blurred, cv::Size(k, k), cv::Point(-1, -1), cv::BORDER_CONSTANT);
    return image_from_mat(blurred(cv::Rect(k, k, img.width(), img.height())));
}

// |DFT| at bin u of a one-row signal, as an amplitude (2|F|/N).
double amplitude(const ImageF& row, int u) { return 2.0 * std::abs(dft_bin(row, u, 0)) / row.width(); }

// Absolute spectral energy of the bins with max(|u|/W, |v|/H) in (lo, hi].
double band_energy(const ImageF& img, double lo, double hi) {
    cv::Mat f;
    cv::dft(to_mat(img, CV_64F), f, cv::DFT_COMPLEX_OUTPUT);
    double e = 0;
    for (int v = 0; v < f.rows; ++v)
        for (int u = 0; u < f.cols; ++u) {
            const int su = u <= f.cols / 2 ? u : u - f.cols, sv = v <= f.rows / 2 ? v : v - f.rows;
            const double r = std::max(std::abs(su) / double(f.cols), std::abs(sv) / double(f.rows));
            const cv::Vec2d z = f.at<cv::Vec2d>(v, u);
            if (r > lo && r <= hi) e += z[0] * z[0] + z[1] * z[1];
        }
    return e;
}

}  // namespace

TEST_CASE("lab4.filter.box_vs_direct", "[lab04][task:S4][points:2]") {
    const ImageF img = random_image(13, 9, 21, 2);
    for (int k : {1, 2, 3, 4, 5, 20}) {  // even k; k = 20 wraps more than once
        INFO("k = " << k);
        const ImageF got = box_filter(img, k);
        REQUIRE(got.width() == 13);
        REQUIRE(got.height() == 9);
        REQUIRE(got.channels() == 2);
        CHECK(max_abs_diff(got, box_direct(img, k)) < 1e-5);
    }
    CHECK(box_filter(img, 1) == img);
    // Against OpenCV (one channel).
    const ImageF g = random_image(31, 17, 22);
    for (int k : {3, 4, 7}) {
        INFO("k = " << k << " vs cv::blur");
        CHECK(max_abs_diff(box_filter(g, k), box_opencv(g, k)) < 1e-5);
    }
}

TEST_CASE("lab4.filter.convolution_theorem", "[lab04][task:S5][points:3]") {
    // 97x61 (both prime): option 1 (a direct sum in space) against option 2
    // (multiplying spectra), with an asymmetric 5x3 kernel so a flipped or
    // shifted kernel shows.
    const ImageF img = random_image(97, 61, 31);
    ImageF kernel = random_image(5, 3, 32);
    kernel.at(0, 0) = 3.0f;
    const ImageF got = convolve_dft(img, kernel);
    REQUIRE(got.width() == 97);
    REQUIRE(got.height() == 61);
    const double err = max_abs_diff(got, convolve_direct(img, kernel));
    INFO("max |spectra product − spatial sum| = " << err);
    CHECK(err < 1e-4);
    // A box kernel gives the box filter, odd and even sizes.
    for (int k : {4, 5}) {
        INFO("box k = " << k);
        const ImageF box(k, k, 1, 1.0f / (k * k));
        CHECK(max_abs_diff(convolve_dft(img, box), box_filter(img, k)) < 1e-5);
    }
    // A 1x1 kernel c scales.
    const ImageF c(1, 1, 1, 2.5f);
    const ImageF scaled = convolve_dft(img, c);
    double worst = 0;
    for (std::size_t i = 0; i < img.size(); ++i) worst = std::max(worst, std::abs(scaled.data()[i] - 2.5 * img.data()[i]));
    CHECK(worst < 1e-5);
}

TEST_CASE("lab4.filter.box_is_low_pass", "[lab04][task:S4][points:2]") {
    // A sinusoid at f = 0.1 cycles/pixel comes out multiplied by sin(πkf)/(k·sin(πf)):
    // k = 10 spans exactly one period and removes it; k = 15 flips its sign.
    const ImageF s = sinusoid(60, 40, 6, 0);
    for (int k : {1, 3, 5, 7, 10, 15}) {
        INFO("k = " << k << ", gain " << box_gain(k, 0.1));
        const ImageF got = box_filter(s, k);
        ImageF want = s;
        for (float& v : want.storage()) v = static_cast<float>(v * box_gain(k, 0.1));
        CHECK(max_abs_diff(got, want) < 1e-5);
    }
    // Wider kernels keep lower frequencies: of the energy that white noise has above
    // 0.25 cycles/pixel (along x or y), the part that survives the box falls as k grows.
    const ImageF noise = random_image(64, 64, 41);
    const double high_in = band_energy(noise, 0.25, 1);
    double prev = 1.0;
    for (int k : {1, 3, 5, 9, 15}) {
        const double kept = band_energy(box_filter(noise, k), 0.25, 1) / high_in;
        INFO("k = " << k << ": share of the energy above 0.25 cycles/px kept = " << kept);
        CHECK(kept < prev + (k == 1 ? 1e-9 : 0.0));
        prev = kept;
    }
    CHECK(prev < 1e-3);
}

TEST_CASE("lab4.errata.blur_is_low_pass", "[lab04][task:S4][points:1]") {
    // Errata: the notes say "对图像进行模糊就是对图像进行高通滤波" (blurring is high-pass
    // filtering) and "卷积核越大，低通部分越少". Blurring is LOW-pass: on a photo, a box
    // blur removes most energy above 0.25 cycles/pixel and keeps most below 0.05; a
    // larger kernel keeps LESS of the high frequencies (a narrower low-pass band).
    const ImageF photo = crop_ref(load_camera(), 128, 128, 128, 128);
    const ImageF b3 = box_filter(photo, 3), b7 = box_filter(photo, 7), b15 = box_filter(photo, 15);
    const double hi0 = band_energy(photo, 0.25, 1), lo0 = band_energy(photo, 0, 0.05);
    const double hi3 = band_energy(b3, 0.25, 1), lo3 = band_energy(b3, 0, 0.05);
    INFO("energy above 0.25: " << hi0 << " -> " << hi3 << "; below 0.05: " << lo0 << " -> " << lo3);
    CHECK(hi3 < 0.1 * hi0);
    CHECK(lo3 > 0.7 * lo0);
    const double mid3 = band_energy(b3, 0.1, 1), mid7 = band_energy(b7, 0.1, 1), mid15 = band_energy(b15, 0.1, 1);
    INFO("energy above 0.1 for k = 3, 7, 15: " << mid3 << ", " << mid7 << ", " << mid15);
    CHECK(mid7 < mid3);
    CHECK(mid15 < mid7);
}

TEST_CASE("lab4.prefilter.filter_then_sample", "[lab04][task:S4][points:2]") {
    // x = cos(2π·10n/240) + cos(2π·48n/240): f1 = 1/24 and f2 = 0.2 cycles/pixel.
    // Keeping every 4th sample (new Nyquist 0.125), f2 aliases to bin 12 of 60.
    //  * sample only:           f1 and the alias both at amplitude 1: half the energy aliased;
    //  * sample, then box 3 (先采样再滤波, blurred aliasing): both scaled, the alias stays:
    //    amplitudes H3(1/6) = 2/3 and H3(0.2) = 0.539;
    //  * box 4, then sample (先滤波再采样): the alias is cut BEFORE it forms:
    //    H4(1/24) = 0.958 and H4(0.2) = sin(0.8π)/(4·sin(0.2π)) = 1/4.
    ImageF x(240, 1, 1);
    for (int n = 0; n < 240; ++n) x.at(n, 0) = static_cast<float>(std::cos(2 * kPi * 10 * n / 240.0) + std::cos(2 * kPi * 48 * n / 240.0));
    const ImageF point = sample_image(x, 4, SampleMode::decimate);
    const ImageF sample_filter = box_filter(point, 3);
    const ImageF filter_sample = sample_image(box_filter(x, 4), 4, SampleMode::decimate);
    REQUIRE(point.width() == 60);
    REQUIRE(filter_sample.width() == 60);
    struct Row {
        const ImageF* img;
        double signal, alias;
    };
    const Row rows[] = {{&point, 1.0, 1.0},
                        {&sample_filter, box_gain(3, 1.0 / 6), box_gain(3, 0.2)},
                        {&filter_sample, box_gain(4, 1.0 / 24), 0.25}};
    double aliased[3];
    for (int i = 0; i < 3; ++i) {
        INFO((i == 0 ? "sample only" : i == 1 ? "sample then filter" : "filter then sample"));
        const double a1 = amplitude(*rows[i].img, 10), a2 = amplitude(*rows[i].img, 12);
        CHECK(a1 == Approx(std::abs(rows[i].signal)).margin(1e-4));
        CHECK(a2 == Approx(std::abs(rows[i].alias)).margin(1e-4));
        aliased[i] = a2 * a2 / (a1 * a1 + a2 * a2);
    }
    INFO("aliased share of the energy: sample only " << aliased[0] << ", sample then filter " << aliased[1]
                                                    << ", filter then sample " << aliased[2]);
    CHECK(aliased[0] == Approx(0.5).margin(1e-4));
    CHECK(aliased[1] > 0.35);  // blurring afterwards cannot separate the alias from the signal
    CHECK(aliased[2] < 0.07);
}

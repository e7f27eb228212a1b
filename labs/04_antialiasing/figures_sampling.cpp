// Lab 4 figures, sampling theory (频域, 滤波, 采样): spectra, sampling repeats the
// spectrum, moiré, jaggies, the wagon wheel, the convolution theorem, the box as
// a low-pass filter, filter-then-sample. They run YOUR Lab4.S* functions; each
// figure's numbers are asserted by the test named in its comment.
// `./lab figures 4` writes them to out/figures/lab04/.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "04_antialiasing/sampling.hpp"
#include "rasterlab/assets.hpp"
#include "rasterlab/figures.hpp"
#include "rasterlab/image_io.hpp"
#include "rasterlab/label.hpp"
#include "rasterlab/plot.hpp"

namespace {

using namespace rasterlab;
using namespace rasterlab::lab4;

constexpr double kPi = std::numbers::pi;

std::string asset(const char* name) { return (assets_dir() / name).string(); }

// A one-channel image scaled so that [lo, hi] maps to [0, 1] (for display).
ImageF normalised(const ImageF& img, float lo, float hi) {
    ImageF out = img;
    for (float& v : out.storage()) v = std::clamp((v - lo) / (hi - lo), 0.0f, 1.0f);
    return out;
}
ImageF normalised(const ImageF& img) {
    const auto [lo, hi] = std::minmax_element(img.storage().begin(), img.storage().end());
    return normalised(img, *lo, *hi > *lo ? *hi : *lo + 1.0f);
}

// Panels side by side on a white canvas, 8 px apart, bottoms aligned, each named
// above (rasterlab/label.hpp). Values are display values (written with the
// linear PNG encoding, so 0.5 is mid-grey).
ImageF row_of(const std::vector<ImageF>& bare, const std::vector<std::string>& labels) {
    int w = 8, h = 0;
    for (const ImageF& p : bare) w += p.width() + 8;
    const std::vector<ImageF> panels = labelled_panels(bare, labels, w, true);
    w = 8;
    for (const ImageF& p : panels) {
        w += p.width() + 8;
        h = std::max(h, p.height());
    }
    ImageF out(w, h + 16, 3, 1.0f);
    int x0 = 8;
    for (const ImageF& p : panels) {
        for (int y = 0; y < p.height(); ++y)
            for (int x = 0; x < p.width(); ++x)
                for (int c = 0; c < 3; ++c) out.at(x0 + x, 8 + y, c) = p.at(x, y, p.channels() == 1 ? 0 : c);
        x0 += p.width() + 8;
    }
    return out;
}

void write_display(const FigureContext& ctx, const ImageF& img) { write_png(ctx.png(), img, {8, Encoding::linear}); }

// The display of a spectrum: log(1 + |F|) centred, scaled to its own maximum.
ImageF spectrum_view(const ImageF& img, DftPadding pad = DftPadding::none) {
    return normalised(log_magnitude_centred(dft2d(img, pad)));
}

// Gamma-encode a linear image once for display next to spectra (which are data).
ImageF srgb_view(const ImageF& img) {
    ImageF out = img;
    for (float& v : out.storage()) {
        const float c = std::clamp(v, 0.0f, 1.0f);
        v = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1 / 2.4f) - 0.055f;
    }
    return out;
}

double ac_energy(const ImageF& img) {
    double mean = 0, e = 0;
    for (float v : img.storage()) mean += v;
    mean /= static_cast<double>(img.size());
    for (float v : img.storage()) e += (v - mean) * (v - mean);
    return e;
}

}  // namespace

// Test: lab4.spectrum.natural_photo, lab4.spectrum.log_centred.
RASTERLAB_FIGURE(spectra_log_magnitude, 4,
                 "Centred log-magnitude spectra log(1+|F|) (频域): the CC0 'camera' photo, a 299x199 crop of the "
                 "'coffee' photo padded with its mean to 300x200 (cv::getOptimalDFTSize), slanted stripes (two dots), "
                 "a disc (rings): most of a photo's energy is at low frequencies, edges make streaks") {
    const ImageF camera = to_gray(read_image(asset("camera.png")));
    const ImageF coffee = crop(to_gray(read_image(asset("coffee_300x200.png"))), 0, 0, 299, 199);
    ImageF stripes(200, 200, 1), disc(200, 200, 1);
    for (int y = 0; y < 200; ++y)
        for (int x = 0; x < 200; ++x) {
            stripes.at(x, y) = static_cast<float>(0.5 + 0.5 * std::cos(2 * kPi * (12.0 * x + 5.0 * y) / 200.0));
            disc.at(x, y) = (x - 99.5) * (x - 99.5) + (y - 99.5) * (y - 99.5) < 30.0 * 30.0 ? 1.0f : 0.0f;
        }
    const ImageF cam_half = sample_image(box_filter(camera, 2), 2, SampleMode::decimate);  // 256x256 for display
    const ImageF cam_spec = sample_image(spectrum_view(camera), 2, SampleMode::decimate);
    const ImageF coffee_spec = spectrum_view(coffee, DftPadding::optimal);
    write_display(ctx, row_of({srgb_view(cam_half), cam_spec, srgb_view(coffee), coffee_spec, stripes,
                               spectrum_view(stripes), disc, spectrum_view(disc)},
                              {"camera photo", "its spectrum", "coffee crop", "its spectrum (padded)", "slanted stripes",
                               "its spectrum", "disc", "its spectrum"}));
    ctx.notes.push_back(fmt::format("camera 512x512: {:.1f}% of the AC energy above 0.25 cycles/px",
                                    100 * energy_fraction_above(camera, 0.25)));
    ctx.notes.push_back(fmt::format("coffee crop 299x199 padded to {}x{} with its mean", coffee_spec.width(),
                                    coffee_spec.height()));
}

// Test: lab4.sampling.repeats_the_spectrum (the same signal and steps).
RASTERLAB_FIGURE(sampling_repeats_spectrum, 4,
                 "采样 = Repeating Frequency Contents: |F| of a band-limited signal (bins |u| <= 6 of 96) and of the "
                 "same signal times an impulse train: every 4th sample, copies every 24 bins stay apart; every 12th, "
                 "copies every 8 bins overlap (Aliasing = Mixed Frequency Contents)") {
    ImageF sig(96, 1, 1, 0.0f);
    for (int x = 0; x < 96; ++x)
        for (int k = 1; k <= 6; ++k) sig.at(x, 0) += static_cast<float>(std::cos(2 * kPi * k * x / 96.0 + 0.3 * k) / k);
    auto magnitude_plot = [](const ImageF& s, const std::string& title) {
        const ImageF f = dft2d(s);
        Plot p;
        p.title = title;
        p.xlabel = "bin u (cycles per 96 samples)";
        p.ylabel = "|F(u)|";
        p.yrange = "[0:60]";
        Series ser;
        ser.title = "|F|";
        ser.style = "impulses";
        ser.options = "lw 3 lc rgb '#1f77b4'";
        for (int u = -48; u < 48; ++u) {
            const int b = (u + 96) % 96;
            ser.x.push_back(u);
            ser.y.push_back(std::hypot(f.at(b, 0, 0), f.at(b, 0, 1)));
        }
        p.series.push_back(ser);
        return p;
    };
    write_plots(ctx.png(),
                {magnitude_plot(sig, "the signal: band |u| <= 6"),
                 magnitude_plot(sample_image(sig, 4, SampleMode::impulse_train), "every 4th sample: copies 24 apart"),
                 magnitude_plot(sample_image(sig, 12, SampleMode::impulse_train), "every 12th sample: copies 8 apart, overlapping")},
                1, 3, 1600, 480);
}

// Test: lab4.hidden.sampling.zone_plate_replicas (the same identity on a zone plate).
RASTERLAB_FIGURE(zone_plate_sampled_spectra, 4,
                 "A zone plate (local frequency 0 at the centre to 0.25 cycles/px at the edge) and its spectrum; "
                 "sampled every 2nd pixel (copies 64 bins apart: they just touch) and every 4th pixel (copies 32 apart: "
                 "they overlap, and the sampled picture shows false rings)") {
    const ImageF zp = zone_plate(128, 128, 0.25);
    const ImageF s2 = sample_image(zp, 2, SampleMode::impulse_train), s4 = sample_image(zp, 4, SampleMode::impulse_train);
    write_display(ctx, row_of({enlarge(zp, 2), enlarge(spectrum_view(zp), 2), enlarge(spectrum_view(s2), 2),
                               enlarge(spectrum_view(s4), 2),
                               enlarge(sample_image(zp, 4, SampleMode::decimate), 8)},
                              {"zone plate", "its spectrum", "spectrum, every 2nd px", "spectrum, every 4th px",
                               "every 4th px, shown 8x"}));
}

// Test: lab4.alias.moire (the grating), lab4.alias.frequency.
RASTERLAB_FIGURE(moire, 4,
                 "Moiré (摩尔纹) from undersampling: a 0.45 cycles/px grating kept every 2nd pixel shows stripes of "
                 "period 10 samples (alias of 0.9 is -0.1); a zone plate up to 0.5 cycles/px kept every 4th pixel "
                 "shows rings that are not there") {
    ImageF grating(240, 60, 1);
    for (int y = 0; y < 60; ++y)
        for (int x = 0; x < 240; ++x) grating.at(x, y) = static_cast<float>(0.5 + 0.5 * std::cos(2 * kPi * 0.45 * x));
    const ImageF g2 = sample_image(grating, 2, SampleMode::decimate);
    const ImageF zp = zone_plate(256, 256, 0.5);
    write_display(ctx, row_of({crop(grating, 0, 0, 240, 60), enlarge(g2, 2), zp,
                               enlarge(sample_image(zp, 4, SampleMode::decimate), 4)},
                              {"grating 0.45 cycles/px", "every 2nd px (2x)", "zone plate to 0.5", "every 4th px (4x)"}));
    const double a = alias_frequency(0.45 * 2, 1.0);
    ctx.notes.push_back(fmt::format("grating: 0.9 cycles/sample aliases to {:.2f}: period {:.0f} samples", a, 1 / std::abs(a)));
}

// Test: lab4.sampling.jaggies (the same edge).
RASTERLAB_FIGURE(jaggies, 4,
                 "Jaggies (锯齿): the edge y < 0.37x + 3.1 at 24x16 pixels, point-sampled (one sample per pixel: "
                 "0 or 1, a staircase) and box-filtered before sampling (the share of 64 sub-samples inside)") {
    const int f = 8, w = 24, h = 16;
    ImageF fine(w * f, h * f, 1);
    for (int y = 0; y < h * f; ++y)
        for (int x = 0; x < w * f; ++x) fine.at(x, y) = (y + 0.5) / f < 0.37 * (x + 0.5) / f + 3.1 ? 1.0f : 0.0f;
    const ImageF point = sample_image(fine, f, SampleMode::decimate);
    const ImageF smooth = sample_image(box_filter(fine, f), f, SampleMode::decimate);
    write_display(ctx, row_of({enlarge(point, 16), enlarge(srgb_view(smooth), 16)},
                              {"point-sampled (1 sample per pixel)", "box-filtered, then sampled"}));
    int grey = 0;
    for (float v : smooth.storage()) grey += v > 0 && v < 1;
    ctx.notes.push_back(fmt::format("{} edge pixels get an intermediate value after filtering; 0 without", grey));
}

// Test: lab4.alias.wagon_wheel (the same wheel, rates and frame rate).
RASTERLAB_FIGURE(wagon_wheel, 4,
                 "The wagon-wheel effect (倒着转的轮子, sampling in time): an 8-spoke wheel turning at 2.9 turns/s, "
                 "filmed at 24 frames/s; frames 0-7 left to right. It seems to turn BACKWARDS at 0.1 turn/s") {
    const int spokes = 8;
    const double fps = 24, rate = 2.9;
    std::vector<ImageF> frames, shown;
    for (int i = 0; i < 8; ++i) {
        frames.push_back(wheel_frame(96, spokes, 2 * kPi * rate * i / fps));
        ImageF marked = frames.back();
        // A cross-hair (not part of the wheel) so the turn is easy to read.
        for (int t = 0; t < 96; ++t) marked.at(t, 48) = marked.at(48, t) = 0.25f;
        shown.push_back(marked);
    }
    std::vector<std::string> names;
    for (int i = 0; i < 8; ++i) names.push_back(fmt::format("frame {}", i));
    write_display(ctx, row_of(shown, names));
    ctx.notes.push_back(fmt::format("true {} turns/s; alias_frequency predicts {:+.3f}; measured from the frames {:+.4f}",
                                    rate, alias_frequency(rate * spokes, fps) / spokes,
                                    measured_rotation_rate(frames, spokes, fps)));
}

// Test: lab4.alias.wagon_wheel.
RASTERLAB_FIGURE(wagon_wheel_rate, 4,
                 "Apparent against true rotation of an 8-spoke wheel at 24 frames/s: a sawtooth (alias_frequency of "
                 "8 x rate at 24 Hz, divided by 8); dots are measured from rendered frames") {
    const int spokes = 8;
    const double fps = 24;
    Series curve, dots;
    curve.title = "predicted (alias_frequency)";
    curve.options = "lw 2 lc rgb '#1f77b4'";
    dots.title = "measured from frames";
    dots.style = "points";
    dots.options = "pt 7 ps 1.2 lc rgb '#d62728'";
    for (int i = 0; i <= 600; ++i) {
        const double r = 8.0 * i / 600;
        curve.x.push_back(r);
        curve.y.push_back(alias_frequency(r * spokes, fps) / spokes);
    }
    for (double r = 0.25; r < 8; r += 0.5) {
        std::vector<ImageF> frames;
        for (int i = 0; i < 4; ++i) frames.push_back(wheel_frame(48, spokes, 2 * kPi * r * i / fps));
        dots.x.push_back(r);
        dots.y.push_back(measured_rotation_rate(frames, spokes, fps));
    }
    Plot p;
    p.title = "wagon wheel: 8 spokes, 24 frames/s";
    p.xlabel = "true rotation (turns/s)";
    p.ylabel = "apparent rotation (turns/s)";
    p.series = {curve, dots};
    p.extra = {"set grid", "set key top right"};
    write_plot(ctx.png(), p);
}

// Test: lab4.filter.convolution_theorem.
RASTERLAB_FIGURE(convolution_theorem, 4,
                 "The convolution theorem (卷积定理) checked: a 9x9 box filter in space (left), the inverse DFT of "
                 "the product of the spectra (middle), their difference x 1e6 (right), on a 299x199 crop") {
    const ImageF img = crop(to_gray(read_image(asset("coffee_300x200.png"))), 0, 0, 299, 199);
    const ImageF space = box_filter(img, 9);
    const ImageF freq = convolve_dft(img, ImageF(9, 9, 1, 1.0f / 81));
    ImageF diff(img.width(), img.height(), 1);
    double worst = 0;
    for (std::size_t i = 0; i < diff.size(); ++i) {
        const double d = std::abs(double(space.data()[i]) - freq.data()[i]);
        worst = std::max(worst, d);
        diff.data()[i] = static_cast<float>(d * 1e6);
    }
    write_display(ctx, row_of({srgb_view(space), srgb_view(freq), normalised(diff, 0, 1)},
                              {"9x9 box in space", "inverse DFT of the product", "|difference| x 1e6"}));
    ctx.notes.push_back(fmt::format("max |box in space - DFT product| = {:.2e} (float rounding)", worst));
}

// Test: lab4.filter.box_is_low_pass, lab4.errata.blur_is_low_pass.
RASTERLAB_FIGURE(box_lowpass, 4,
                 "Box Filter = Low Pass Filter; Wider Filter Kernel = Low Frequencies. Left: the k-box's response "
                 "sin(pi k f)/(k sin(pi f)), with dots measured by filtering sinusoids. Right: share of the camera "
                 "photo's energy above 0.25 cycles/px that survives a k x k box") {
    Plot resp;
    resp.title = "frequency response of the k-box";
    resp.xlabel = "frequency f (cycles/pixel)";
    resp.ylabel = "gain";
    resp.xrange = "[0:0.5]";
    resp.extra = {"set grid", "set key top right"};
    const char* colours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728"};
    int ci = 0;
    for (int k : {1, 3, 5, 9}) {
        Series s, m;
        s.title = fmt::format("k = {}", k);
        s.options = fmt::format("lw 2 lc rgb '{}'", colours[ci]);
        for (int i = 0; i <= 200; ++i) {
            const double f = 0.5 * i / 200;
            s.x.push_back(f);
            s.y.push_back(i == 0 ? 1.0 : std::sin(kPi * k * f) / (k * std::sin(kPi * f)));
        }
        m.title = "";
        m.style = "points";
        m.options = fmt::format("pt 7 ps 0.8 lc rgb '{}'", colours[ci]);
        for (int u = 0; u <= 30; u += 3) {  // sinusoids on bins of a 60-wide image
            ImageF sin_img(60, 1, 1);
            for (int x = 0; x < 60; ++x) sin_img.at(x, 0) = static_cast<float>(std::cos(2 * kPi * u * x / 60.0));
            const ImageF out = box_filter(sin_img, k);
            double num = 0, den = 0;
            for (int x = 0; x < 60; ++x) {
                num += double(out.at(x, 0)) * sin_img.at(x, 0);
                den += double(sin_img.at(x, 0)) * sin_img.at(x, 0);
            }
            m.x.push_back(u / 60.0);
            m.y.push_back(num / den);
        }
        resp.series.push_back(s);
        resp.series.push_back(m);
        ++ci;
    }
    const ImageF photo = crop(to_gray(read_image(asset("camera.png"))), 128, 128, 128, 128);
    Plot kept;
    kept.title = "camera crop: high-frequency energy kept";
    kept.xlabel = "box width k";
    kept.ylabel = "energy above 0.25 cycles/px, relative to the photo";
    kept.logy = true;
    kept.extra = {"set grid"};
    Series ks;
    ks.title = "measured";
    ks.style = "linespoints";
    ks.options = "lw 2 pt 7";
    // energy_fraction_above is a share of the AC energy; times the AC energy it is absolute.
    const double hi0 = energy_fraction_above(photo, 0.25) * ac_energy(photo);
    for (int k = 1; k <= 15; k += 2) {
        const ImageF b = box_filter(photo, k);
        ks.x.push_back(k);
        ks.y.push_back(energy_fraction_above(b, 0.25) * ac_energy(b) / hi0);
    }
    kept.series = {ks};
    write_plots(ctx.png(), {resp, kept}, 1, 2, 1400, 560);
}

// Test: lab4.prefilter.filter_then_sample (two tones), lab4.hidden.prefilter.zone_plate_aliased_energy
// (this zone plate, this step).
RASTERLAB_FIGURE(filter_then_sample, 4,
                 "先滤波再采样 vs 先采样再滤波: a zone plate (to 0.5 cycles/px) brought down 4x by point sampling, by "
                 "sampling then a 3x3 box (blurred aliasing), by a 4x4 box then sampling (antialiasing), and by an "
                 "ideal low-pass then sampling. Notes give the share of each result's energy that is aliased") {
    const int s = 4;
    const ImageF zp = zone_plate(128, 128, 0.5);
    const ImageF low = ideal_lowpass(zp, 0.5 / s);
    ImageF high = zp;
    for (std::size_t i = 0; i < high.size(); ++i) high.data()[i] -= low.data()[i];
    // Each method is linear, so what it makes of `high` (which no sampling at this
    // rate can represent) is exactly its aliased part.
    auto point = [&](const ImageF& x) { return sample_image(x, s, SampleMode::decimate); };
    auto sample_filter = [&](const ImageF& x) { return box_filter(sample_image(x, s, SampleMode::decimate), 3); };
    auto filter_sample = [&](const ImageF& x) { return sample_image(box_filter(x, s), s, SampleMode::decimate); };
    auto ideal = [&](const ImageF& x) { return sample_image(ideal_lowpass(x, 0.5 / s), s, SampleMode::decimate); };
    auto share = [&](auto&& method) { return ac_energy(method(high)) / ac_energy(method(zp)); };
    write_display(ctx, row_of({zp, enlarge(normalised(point(zp), 0, 1), s), enlarge(normalised(sample_filter(zp), 0, 1), s),
                               enlarge(normalised(filter_sample(zp), 0, 1), s),
                               enlarge(normalised(ideal(zp), 0, 1), s)},
                              {"zone plate", "point sampling", "sample, then 3x3 box", "4x4 box, then sample",
                               "ideal low-pass, then sample"}));
    ctx.notes.push_back(fmt::format("aliased share of the energy: point {:.3f}, sample then box {:.3f}, box then sample "
                                    "{:.3f}, ideal low-pass then sample {:.1e}",
                                    share(point), share(sample_filter), share(filter_sample), share(ideal)));
}

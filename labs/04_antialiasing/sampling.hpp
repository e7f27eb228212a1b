#pragma once
// Lab 4, part S — sampling theory (频域, 滤波, 采样): the contract.
//
// Read this file top to bottom: it is the whole task of this part. Every
// function tagged `Lab4.Sn` is yours to write in labs/04_antialiasing/sampling.cpp
// (the other part of the lab, the antialiasing methods, is in antialiasing.hpp).
// Each opens with its contract, the notes' section 「chapter › heading」, its tag
// and what the tests check. The functions under "Given" are written for you.
//
// What the part shows, in the notes' words:
//   * 走样 (aliasing): "高频信号采样不足 … 在给定的采样率下无法区分的两个频率称为走样"
//     → S6 alias_frequency, the wagon wheel and moiré figures;
//   * 频域 (the frequency domain): an image as a sum of sinusoids, seen through
//     its spectrum → S1 dft2d, S2 log_magnitude_centred;
//   * 采样 = Repeating Frequency Contents: multiplying by an impulse train (冲击函数)
//     copies the spectrum; sparse sampling packs the copies until they overlap
//     (Aliasing = Mixed Frequency Contents) → S3 sample_image;
//   * 滤波 = 卷积 (Filtering = Convolution = Averaging), the box filter, and the
//     卷积定理 (convolution in space = multiplication of spectra) → S4 box_filter,
//     S5 convolve_dft;
//   * 先滤波再采样 (filter, then sample) is antialiasing; 先采样再滤波 is
//     "blurred aliasing" → S3 + S4 composed (figure filter_then_sample).
//
// Conventions of this part
//   * Images are rasterlab::ImageF. Row 0 is the bottom row (as everywhere in
//     rasterlab); pixel (x, y) is column x of row y. Frequencies are counted
//     the same way: bin (u, v) of a W×H spectrum is u cycles across the width
//     and v cycles up the height, i.e. (u/W, v/H) cycles per pixel.
//   * The DFT is OpenCV's (cv::dft), unnormalised forward:
//       F(u, v) = Σ_x Σ_y f(x, y) · exp(−2πi (u·x/W + v·y/H)),
//     so F(0, 0) = Σ f (the DC term, 直流分量) and Parseval reads
//     Σ |F|² = W·H · Σ |f|². The inverse divides by W·H.
//   * A complex spectrum is an ImageF with 2 channels (real, imaginary) — the
//     layout of cv::dft's DFT_COMPLEX_OUTPUT — not centred: bin (0, 0) is pixel (0, 0).
//   * Convolution is circular (periodic): the DFT sees an image as one period of
//     an infinitely tiled plane, so the spatial filters here wrap around the
//     borders too. That is what makes S4 and S5 agree to rounding error.
#include <vector>

#include "rasterlab/image.hpp"

namespace rasterlab::lab4 {

// ============================================================================
// Lab4.S1 — the discrete Fourier transform (傅里叶变换), with padding
// ============================================================================

enum class DftPadding {
    none,     // transform at the image's own size (cv::dft takes any size; primes are slowest)
    optimal,  // pad each side up to cv::getOptimalDFTSize (a product of 2, 3 and 5)
};

// Lab4.S1 — the 2D DFT of a one-channel image, as a 2-channel complex spectrum.
// 「频域 › Fourier Transform」: spatial domain → 傅里叶变换 → frequency domain.
//
// With DftPadding::none the result is W×H. With DftPadding::optimal it is
// W'×H' = cv::getOptimalDFTSize(W) × cv::getOptimalDFTSize(H), and the image is
// first padded: the original pixels keep their places (x < W, y < H) and every
// added pixel (x ≥ W or y ≥ H) holds the MEAN of the image.
// What padding does to the spectrum: the bins get closer (1/W' instead of 1/W
// cycles per pixel: the same underlying spectrum, sampled more densely — no new
// detail), and the padded image has a new seam where the picture meets the fill.
// Padding with zeros would make that seam a step from the picture down to
// black, whose spectrum is a bright cross through the centre; padding with the
// mean makes the step only as large as the picture's deviation from its mean,
// and keeps a constant image constant (all its energy stays at DC).
// Compute in double (convert, cv::dft with DFT_COMPLEX_OUTPUT, convert back).
// Errors (rasterlab::InputError, where = "dft2d"): an empty image, or one with
// more than one channel (use to_gray).
// Tests: against a brute-force O(N²) DFT on small sizes, primes included; the
// padded size and fill; 1×1, 1×N, N×1; DC = sum of the pixels.
ImageF dft2d(const ImageF& img, DftPadding padding = DftPadding::none);

// ============================================================================
// Lab4.S2 — the centred log-magnitude spectrum (what spectrum pictures show)
// ============================================================================

// Lab4.S2 — log(1 + |F|) of a complex spectrum (S1's layout), centred.
// 「滤波 › 一个图像可以通过傅里叶变换转换到频域空间」: low frequencies in the middle,
// high frequencies (details, edges: "高频信息是图像中的细节或边界") outwards.
//
// Output: one channel, the same W×H. Pixel (x, y) shows bin
//   ((x − W/2) mod W, (y − H/2) mod H)        (integer division W/2, H/2),
// so DC lands on pixel (W/2, H/2) for even AND odd sizes (numpy's fftshift).
// Why log: the DC term of a photo is ~10⁵ times its high frequencies; a linear
// picture would show one bright dot. Why 1 + |F|: |F| = 0 happens (a constant
// image has only DC), and log(0) = −∞; log(1 + 0) = 0, so the output is always
// finite and ≥ 0 (use std::log1p).
// Errors: InputError("log_magnitude_centred", …) unless the input has 2 channels.
// Tests: a sinusoid's two peaks at (W/2 ± u, H/2 ± v); DC at the centre for odd
// and even sizes; a constant image gives log1p(c·W·H) at the centre and 0
// elsewhere (up to the DFT's rounding, < 1e-6), with no NaN or infinity; an
// all-zero image gives exactly 0 everywhere.
ImageF log_magnitude_centred(const ImageF& spectrum);

// ============================================================================
// Lab4.S3 — sampling (采样): the impulse train and decimation
// ============================================================================

enum class SampleMode {
    impulse_train,  // keep the size; multiply by a comb of impulses (冲击函数)
    decimate,       // keep only the samples: a smaller image
};

// Lab4.S3 — sample an image (any number of channels) every `step` pixels in x and y.
// 「采样 › 采样 = Repeating Frequency Contents」 and 「Aliasing = Mixed Frequency Contents」.
//
// The sample points are the pixels (step·i + step/2, step·j + step/2) (integer
// division): the middle pixel of each step×step block (for even steps, the pixel
// right of and above the block's centre). An axis of length 1 is not sampled
// (its step is 1), so a 1×N or N×1 image is sampled as a 1D signal. Then
//   * impulse_train: the output has the input's size; at sample points it is
//     g · input, elsewhere 0, with g = step per sampled axis (step² for an
//     image, step for a 1D signal): the comb then has mean 1, so the DC term is
//     unchanged. In the frequency domain this is "在时域上采样相当于在频域上将原始波形
//     按照在频域上的冲击函数进行复制": when step divides W and H the spectrum becomes
//     the sum of the copies of the original shifted by multiples of (W/step,
//     H/step) bins, each turned by a phase factor that comes from the sample
//     offset step/2. The sparser the sampling, the closer the copies: once they
//     overlap, frequencies mix — aliasing.
//   * decimate: the output holds just the samples, ceil((W − step/2) / step) ×
//     ceil((H − step/2) / step) pixels (an unsampled axis keeps its length 1),
//     each equal to the input at its sample point.
// step = 1 returns the input unchanged in both modes.
// Errors (InputError, where = "sample_image"): step < 1; an empty image; a step
// so large that no sample point fits (step/2 ≥ the length of a sampled axis).
// Tests: sample values and positions by hand; the spectrum identity above
// against a brute-force DFT; dense sampling keeps the copies apart, sparse
// sampling makes them overlap; decimated sizes including 1×N and primes.
ImageF sample_image(const ImageF& img, int step, SampleMode mode);

// ============================================================================
// Lab4.S4 — the box filter (Box Filter = Low Pass Filter), in space
// ============================================================================

// Lab4.S4 — the k×k box filter (any number of channels), periodic borders.
// 「滤波 › Filtering = Convolution(=Averaging)」, 「Box Filter = Low Pass Filter」:
// the notes' (1/9)·[[1,1,1],[1,1,1],[1,1,1]] for k = 3.
//
//   out(x, y) = (1/k²) · Σ_{i=0}^{k−1} Σ_{j=0}^{k−1} in((x − k/2 + i) mod W, (y − k/2 + j) mod H)
//
// (k/2 by integer division: the window is centred for odd k; for even k it
// reaches one pixel further left/down than right/up, OpenCV's default anchor.)
// Any k ≥ 1 is allowed, also k > W (the window then wraps around more than once).
// Why periodic: the DFT treats the image as periodic, so with wrap-around
// borders the box filter equals S5's multiplication of spectra exactly; any
// other border (zero, replicate) differs near the edges.
// Errors (InputError, where = "box_filter"): k < 1; an empty image.
// Tests: against a direct wrapped convolution and OpenCV's cv::blur on a
// wrap-padded copy, odd and even k, non-square sizes; a sinusoid comes out
// scaled by the box's frequency response sin(πkf)/(k·sin(πf)); the energy above
// a cutoff frequency falls as k grows; k = 1 is the identity.
ImageF box_filter(const ImageF& img, int k);

// ============================================================================
// Lab4.S5 — filtering in the frequency domain (卷积定理)
// ============================================================================

// Lab4.S5 — circular convolution of a one-channel image with a one-channel
// kernel, computed through the DFT.
// 「滤波 › 卷积定理」: "Convolution in the spatial domain is equal to multiplication
// in the frequency domain" — the notes' Option 2: transform to the frequency
// domain, multiply by the transform of the kernel, transform back.
//
//   out(x, y) = Σ_{i,j} kernel(i, j) · img((x − i + cx) mod W, (y − j + cy) mod H),
//   cx = (kw − 1)/2, cy = (kh − 1)/2   (integer division)
//
// i.e. kernel pixel (cx, cy) is the kernel's origin (its centre for odd sizes).
// Steps: place the kernel in a W×H image of zeros with pixel (i, j) at
// ((i − cx) mod W, (j − cy) mod H); take both DFTs at size W×H (NO padding:
// padding would change the period of the wrap-around); multiply bin by bin
// (cv::mulSpectrums); inverse DFT, scaled by 1/(W·H), real part. In double.
// With kernel = a k×k image of 1/k², the result equals box_filter(img, k) for
// every k (odd or even).
// Errors (InputError, where = "convolve_dft"): empty image or kernel; more than
// one channel; a kernel wider or taller than the image.
// Tests: against a direct spatial convolution with an asymmetric kernel on a
// non-power-of-two size (max error below 1e-4); equals S4 for box kernels; a
// 1×1 kernel c scales the image by c.
ImageF convolve_dft(const ImageF& img, const ImageF& kernel);

// ============================================================================
// Lab4.S6 — aliases (走样)
// ============================================================================

// Lab4.S6 — the frequency in [−fs/2, fs/2) that f is indistinguishable from
// when sampled at rate fs.
// 「反走样 › 走样定义」: "Two frequencies that are indistinguishable at a given
// sampling rate are called aliases": f and f + n·fs give the same samples for
// every integer n, so the one we perceive is the alias nearest zero:
//   alias_frequency(f, fs) = f − fs · floor(f/fs + 1/2).
// Units are the caller's (Hz and frames per second for the wagon wheel, cycles
// per pixel and samples per pixel for moiré). A negative result means the
// pattern seems to move backwards (倒着转的轮子).
// Errors: InputError("alias_frequency", …) unless fs > 0 and both are finite.
// Tests: values by hand (f below fs/2 is unchanged; f = fs looks still); the
// wagon wheel's apparent rotation measured from rendered frames; the moiré
// period measured from a decimated grating.
double alias_frequency(double f, double fs);

// ============================================================================
// Given — helpers the figures and your own experiments use (not tasks)
// ============================================================================

// Luminance of a 3- or 4-channel linear image (Rec. 709 weights); a 1-channel
// image is returned as is.
ImageF to_gray(const ImageF& img);

// A cropped copy: the w×h block whose bottom-left pixel is (x0, y0).
ImageF crop(const ImageF& img, int x0, int y0, int w, int h);

// Nearest-neighbour enlargement by an integer factor 1..48 (to show small images);
// other factors throw InputError.
ImageF enlarge(const ImageF& img, int factor);

// A zone plate (波带片): 0.5 + 0.5·cos(π·f_edge·r²/R), r = distance of the pixel
// centre from the image centre, R = min(w, h)/2. Its local frequency grows
// linearly with r, from 0 at the centre to f_edge cycles/pixel at r = R.
ImageF zone_plate(int w, int h, double f_edge);

// One frame of a spoked wheel seen from the front: inside the rim
// (r < 0.45·size) the brightness is 0.5 + 0.5·cos(spokes·(φ − angle)), φ the
// polar angle of the pixel centre; outside it is 0. A smooth (band-limited) spoke
// profile, so the wheel's angular frequency is exactly `spokes` per turn.
ImageF wheel_frame(int size, int spokes, double angle);

// The rotation per second that a sequence of frames seems to show: from the
// phase of the spoke harmonic Σ f·exp(−i·spokes·φ) in consecutive frames, the
// smallest turn (|turn| ≤ π/spokes) that maps one frame onto the next, times
// fps, in turns per second.
double measured_rotation_rate(const std::vector<ImageF>& frames, int spokes, double fps);

// The share of an image's AC energy (everything but the mean) in the bins
// whose frequency exceeds `cutoff` cycles per pixel along x or along y:
// max(|u|/W, |v|/H) > cutoff with u, v the signed bins. 0 for a constant image.
// (Computed with OpenCV directly, at the image's own size.)
double energy_fraction_above(const ImageF& img, double cutoff);

// The ideal low-pass (理想低通滤波): zero every bin with max(|u|/W, |v|/H) > cutoff,
// inverse DFT. Used to split a signal into the part that sampling can keep and
// the part that can only alias.
ImageF ideal_lowpass(const ImageF& img, double cutoff);

}  // namespace rasterlab::lab4

#include "compare/image_compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cctype>
#include <cstdlib>
#include <set>
#include <ostream>

#include "base/error.h"

namespace quatcam::compare {
namespace {

// 16-bit units per 8-bit unit: v8 * 257 = v16, so 255 -> 65535.
constexpr double kPer8 = 257.0;

// SSIM constants of Wang, Bovik, Sheikh, Simoncelli, "Image quality assessment: from error
// visibility to structural similarity", IEEE TIP 13(4), 2004: an 11x11 Gaussian window with
// sigma 1.5, K1 = 0.01, K2 = 0.03, dynamic range L = 255.
constexpr int kSsimRadius = 5;
constexpr int kSsimWindow = 2 * kSsimRadius + 1;
constexpr double kSsimSigma = 1.5;
constexpr double kSsimC1 = (0.01 * 255.0) * (0.01 * 255.0);
constexpr double kSsimC2 = (0.03 * 255.0) * (0.03 * 255.0);

// Returns the problem with `options`, or "" when there is none.
std::string options_problem(const CompareOptions& options) {
  // Written as !(in range) so that NaN is refused too.
  if (!(options.threshold >= 0.0 && options.threshold <= 255.0))
    return fmt::format("threshold {} must be 0..255", options.threshold);
  if (options.max_differing_pixels && *options.max_differing_pixels < 0)
    return fmt::format("max differing pixels {} must be >= 0", *options.max_differing_pixels);
  if (options.max_differing_fraction &&
      !(*options.max_differing_fraction >= 0.0 && *options.max_differing_fraction <= 1.0))
    return fmt::format("max differing fraction {} must be in [0, 1]",
                       *options.max_differing_fraction);
  if (options.max_mean_delta &&
      !(*options.max_mean_delta >= 0.0 && *options.max_mean_delta <= 255.0))
    return fmt::format("max mean delta {} must be in [0, 255]", *options.max_mean_delta);
  if (options.min_ssim && !(*options.min_ssim >= -1.0 && *options.min_ssim <= 1.0))
    return fmt::format("min SSIM {} must be in [-1, 1]", *options.min_ssim);
  return {};
}

void check_image(const char* function, const char* which, const image::Image16& image) {
  if (image.width < 1 || image.height < 1 ||
      image.pixels.size() != image::detail::checked_sample_count(function, image.width, image.height,
                                                          image.channels))
    throw PreconditionError(function, fmt::format("{} image {}x{}x{} is empty or inconsistent",
                                                  which, image.width, image.height,
                                                  image.channels));
}

void check_threshold(const char* function, double threshold) {
  if (!(threshold >= 0.0 && threshold <= 255.0))  // NaN too
    throw PreconditionError(function, fmt::format("threshold {} must be 0..255", threshold));
}

// A 16-bit delta of d levels in 0..255 units, as Comparison::max_delta reports it.
double in_8bit_units(int delta16) { return delta16 / kPer8; }

// The largest 16-bit delta that still counts as equal under `threshold` (0..255 units): the
// largest d in 0..65535 with in_8bit_units(d) <= threshold. The inner loops compare integers
// against it, and a channel differs exactly when in_8bit_units(d) > threshold, so a threshold
// equal to a reported max_delta passes that image (division rounds monotonically, so d > limit
// and in_8bit_units(d) > threshold agree for every d). floor(threshold * 257) is within one of
// the answer; the loops settle the rounding. The caller has checked threshold is in 0..255.
int equal_limit16(double threshold) {
  int limit = std::clamp(static_cast<int>(std::floor(threshold * kPer8)), 0, 65535);
  while (limit < 65535 && in_8bit_units(limit + 1) <= threshold) ++limit;
  while (limit > 0 && in_8bit_units(limit) > threshold) --limit;
  return limit;
}

// First sample of pixel (x, y); the caller keeps (x, y) inside the image.
const std::uint16_t* at(const image::Image16& image, int x, int y) {
  return image.pixels.data() +
         (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
          static_cast<std::size_t>(x)) *
             static_cast<std::size_t>(image.channels);
}

// Largest channel difference of two pixels with `channels` channels, in 16-bit units.
int pixel_delta(const std::uint16_t* p, const std::uint16_t* q, std::size_t channels) {
  int out = 0;
  for (std::size_t ch = 0; ch < channels; ++ch) out = std::max(out, std::abs(int{p[ch]} - int{q[ch]}));
  return out;
}

// True when some 8-neighbour of (x, y) in `image` differs from `value` by at most
// (close = true) or by more than (close = false) threshold16.
bool any_neighbour(const image::Image16& image, int x, int y, const std::uint16_t* value, int threshold16,
                   bool close) {
  const auto channels = static_cast<std::size_t>(image.channels);
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      const int nx = x + dx;
      const int ny = y + dy;
      if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= image.width || ny >= image.height)
        continue;
      const bool within = pixel_delta(at(image, nx, ny), value, channels) <= threshold16;
      if (within == close) return true;
    }
  }
  return false;
}

// is_antialiased without the checks, for the inner loop (compare checks once, before it).
bool antialiased(const image::Image16& a, const image::Image16& b, int x, int y, int threshold16) {
  const std::uint16_t* pa = at(a, x, y);
  const std::uint16_t* pb = at(b, x, y);
  const bool on_edge = any_neighbour(a, x, y, pa, threshold16, false) ||
                       any_neighbour(b, x, y, pb, threshold16, false);
  return on_edge && any_neighbour(b, x, y, pa, threshold16, true) &&
         any_neighbour(a, x, y, pb, threshold16, true);
}

// Both images in one channel layout: as they are when the counts agree (no copy), else RGBA.
class CommonForm {
 public:
  CommonForm(const image::Image16& actual, const image::Image16& expected) {
    if (actual.channels == expected.channels) {
      actual_ = &actual;
      expected_ = &expected;
    } else {
      actual_rgba_ = image::convert_channels(actual, 4);
      expected_rgba_ = image::convert_channels(expected, 4);
      actual_ = &actual_rgba_;
      expected_ = &expected_rgba_;
    }
  }
  CommonForm(const CommonForm&) = delete;
  CommonForm& operator=(const CommonForm&) = delete;
  const image::Image16& actual() const { return *actual_; }
  const image::Image16& expected() const { return *expected_; }

 private:
  image::Image16 actual_rgba_;
  image::Image16 expected_rgba_;
  const image::Image16* actual_ = nullptr;
  const image::Image16* expected_ = nullptr;
};

// Luma in 0..255 units (Rec. 601 for colour; grey as it is); alpha is not part of it.
std::vector<double> luma_map(const image::Image16& image) {
  const std::size_t n = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
  const auto c = static_cast<std::size_t>(image.channels);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint16_t* p = image.pixels.data() + i * c;
    const double v = c >= 3 ? 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2] : static_cast<double>(p[0]);
    out[i] = v / kPer8;
  }
  return out;
}

// Mean SSIM over the pixels whose 11x11 window lies inside the image ("valid" filtering).
// Streams one output row at a time: vertical weighted sums of x, y, x^2, y^2, xy for each
// column, then the horizontal pass, so memory stays at two luma maps plus five rows.
double mean_ssim(const image::Image16& a, const image::Image16& b) {
  std::array<double, kSsimWindow> weight{};
  double total = 0.0;
  for (int k = -kSsimRadius; k <= kSsimRadius; ++k) {
    weight[static_cast<std::size_t>(k + kSsimRadius)] =
        std::exp(-0.5 * k * k / (kSsimSigma * kSsimSigma));
    total += weight[static_cast<std::size_t>(k + kSsimRadius)];
  }
  for (double& w : weight) w /= total;

  const std::vector<double> x = luma_map(a);
  const std::vector<double> y = luma_map(b);
  const auto width = static_cast<std::size_t>(a.width);
  const auto height = static_cast<std::size_t>(a.height);
  const std::size_t win = kSsimWindow;
  std::vector<double> sx(width), sy(width), sxx(width), syy(width), sxy(width);
  double ssim_sum = 0.0;
  for (std::size_t top = 0; top + win <= height; ++top) {
    std::fill(sx.begin(), sx.end(), 0.0);
    std::fill(sy.begin(), sy.end(), 0.0);
    std::fill(sxx.begin(), sxx.end(), 0.0);
    std::fill(syy.begin(), syy.end(), 0.0);
    std::fill(sxy.begin(), sxy.end(), 0.0);
    for (std::size_t k = 0; k < win; ++k) {
      const double* xr = x.data() + (top + k) * width;
      const double* yr = y.data() + (top + k) * width;
      const double w = weight[k];
      for (std::size_t col = 0; col < width; ++col) {
        sx[col] += w * xr[col];
        sy[col] += w * yr[col];
        sxx[col] += w * xr[col] * xr[col];
        syy[col] += w * yr[col] * yr[col];
        sxy[col] += w * xr[col] * yr[col];
      }
    }
    for (std::size_t left = 0; left + win <= width; ++left) {
      double mx = 0, my = 0, mxx = 0, myy = 0, mxy = 0;
      for (std::size_t k = 0; k < win; ++k) {
        const double w = weight[k];
        mx += w * sx[left + k];
        my += w * sy[left + k];
        mxx += w * sxx[left + k];
        myy += w * syy[left + k];
        mxy += w * sxy[left + k];
      }
      // Population (co)variances under the window weights: E[x^2] - E[x]^2 and so on.
      const double vx = mxx - mx * mx;
      const double vy = myy - my * my;
      const double cxy = mxy - mx * my;
      ssim_sum += ((2 * mx * my + kSsimC1) * (2 * cxy + kSsimC2)) /
                  ((mx * mx + my * my + kSsimC1) * (vx + vy + kSsimC2));
    }
  }
  const double count = static_cast<double>((width - win + 1) * (height - win + 1));
  return ssim_sum / count;
}

bool judge(const Comparison& c, const CompareOptions& options) {
  if (c.size_mismatch) return false;
  bool ok = true;
  if (!options.max_differing_pixels && !options.max_differing_fraction)
    ok = ok && c.differing_pixels == 0;
  if (options.max_differing_pixels) ok = ok && c.differing_pixels <= *options.max_differing_pixels;
  if (options.max_differing_fraction)
    ok = ok && c.differing_fraction <= *options.max_differing_fraction;
  if (options.max_mean_delta) ok = ok && c.mean_delta <= *options.max_mean_delta;
  if (options.min_ssim) ok = ok && c.ssim && *c.ssim >= *options.min_ssim;
  return ok;
}

// Heat scale for a differing pixel: yellow just above the threshold, red at 255, logarithmic
// in the excess so that small deltas stand out as clearly as large ones.
void heat(double delta, double threshold, std::uint8_t* rgb) {
  const double excess = std::max(0.0, delta - threshold);
  const double span = 255.0 - threshold;  // > 0: a pixel differs only when threshold < 255
  const double t = std::clamp(std::log1p(excess) / std::log1p(span), 0.0, 1.0);
  rgb[0] = 255;
  rgb[1] = static_cast<std::uint8_t>(std::lround(255.0 * (1.0 - t)));
  rgb[2] = 0;
}

// The expected pixel dimmed to grey: luma (0..255) composited over mid grey, to 32 + luma / 3.
std::uint8_t dimmed(const std::uint16_t* p, int channels) {
  const double luma = (channels >= 3 ? 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2] : static_cast<double>(p[0])) /
                      kPer8;
  const bool has_alpha = channels == 2 || channels == 4;
  const double alpha = has_alpha ? p[channels - 1] / 65535.0 : 1.0;
  const double over_grey = luma * alpha + 128.0 * (1.0 - alpha);
  return static_cast<std::uint8_t>(std::lround(32.0 + over_grey / 3.0));
}

// `value` with six significant digits, or more (up to 17, which reads back exactly) until
// acceptable(text) holds.
template <typename Acceptable>
std::string six_digits_or_more(double value, Acceptable acceptable) {
  for (int digits = 6; digits < 17; ++digits) {
    std::string text = fmt::format("{:.{}g}", value, digits);
    if (acceptable(text)) return text;
  }
  return fmt::format("{:.17g}", value);
}

}  // namespace

std::string delta_text(double delta) {
  if (delta == std::floor(delta)) return fmt::format("{}", delta);  // "3", not "3.0"
  // Never below the value: given back as --threshold, the text passes the same image.
  return six_digits_or_more(delta, [delta](const std::string& text) {
    return std::strtod(text.c_str(), nullptr) >= delta;
  });
}

std::string threshold_text(double threshold) { return fmt::format("{}", threshold); }

std::string ssim_text(double ssim) {
  return six_digits_or_more(ssim, [ssim](const std::string& text) { return ssim == 1.0 || text != "1"; });
}

void validate(const CompareOptions& options) {
  const std::string problem = options_problem(options);
  if (!problem.empty()) throw InputError(problem);
}

Comparison compare(const image::Image16& actual_in, const image::Image16& expected_in,
                   const CompareOptions& options) {
  if (const std::string problem = options_problem(options); !problem.empty())
    throw PreconditionError("compare", problem);
  check_image("compare", "actual", actual_in);
  check_image("compare", "expected", expected_in);

  Comparison c;
  c.width = actual_in.width;
  c.height = actual_in.height;
  c.expected_width = expected_in.width;
  c.expected_height = expected_in.height;
  c.threshold = options.threshold;
  c.ignore_antialiasing = options.ignore_antialiasing;
  if (actual_in.width != expected_in.width || actual_in.height != expected_in.height) {
    c.size_mismatch = true;
    c.passed = false;
    return c;
  }

  const CommonForm form(actual_in, expected_in);
  const image::Image16& a = form.actual();
  const image::Image16& b = form.expected();
  c.channels = a.channels;
  if (options.min_ssim && (a.width < kSsimWindow || a.height < kSsimWindow))
    throw InputError(fmt::format("SSIM needs images of at least {0}x{0} pixels, these are {1}x{2}",
                                 kSsimWindow, a.width, a.height));

  const std::size_t pixel_count = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
  const auto channels = static_cast<std::size_t>(a.channels);
  const int threshold16 = equal_limit16(options.threshold);
  // Sums in integers: |d| <= 65535, so d^2 < 2^32 and 2^28 pixels x 4 channels of it stay
  // below 2^62.
  std::uint64_t sum = 0;
  std::uint64_t sum_sq = 0;
  int max16 = 0;
  long differing = 0;
  long antialiased_count = 0;
  for (std::size_t i = 0; i < pixel_count; ++i) {
    const std::uint16_t* pa = a.pixels.data() + i * channels;
    const std::uint16_t* pb = b.pixels.data() + i * channels;
    int pixel_max = 0;
    for (std::size_t ch = 0; ch < channels; ++ch) {
      const int d = std::abs(int{pa[ch]} - int{pb[ch]});
      sum += static_cast<std::uint64_t>(d);
      sum_sq += static_cast<std::uint64_t>(d) * static_cast<std::uint64_t>(d);
      pixel_max = std::max(pixel_max, d);
    }
    max16 = std::max(max16, pixel_max);
    if (pixel_max <= threshold16) continue;
    const int x = static_cast<int>(i % static_cast<std::size_t>(a.width));
    const int y = static_cast<int>(i / static_cast<std::size_t>(a.width));
    if (options.ignore_antialiasing && antialiased(a, b, x, y, threshold16)) {
      ++antialiased_count;
    } else {
      ++differing;
    }
  }

  const double samples = static_cast<double>(pixel_count * channels);
  c.max_delta_16 = max16;
  c.max_delta = in_8bit_units(max16);
  c.mean_delta = static_cast<double>(sum) / kPer8 / samples;
  c.differing_pixels = differing;
  c.antialiased_pixels = antialiased_count;
  c.differing_fraction = static_cast<double>(differing) / static_cast<double>(pixel_count);
  if (sum_sq > 0) {
    const double mse = static_cast<double>(sum_sq) / (kPer8 * kPer8) / samples;
    c.psnr = 10.0 * std::log10(255.0 * 255.0 / mse);
  }
  if (a.width >= kSsimWindow && a.height >= kSsimWindow) c.ssim = mean_ssim(a, b);
  c.passed = judge(c, options);
  return c;
}

Comparison compare(const image::Image& actual, const image::Image& expected, const CompareOptions& options) {
  return compare(image::to_image16(actual), image::to_image16(expected), options);
}

std::string to_string(const Comparison& c) {
  const char* verdict = c.passed ? "passed" : "failed";
  if (c.size_mismatch)
    return fmt::format("size mismatch: actual {}x{}, expected {}x{}: {}", c.width, c.height,
                       c.expected_width, c.expected_height, verdict);
  const long total = long{c.width} * long{c.height};
  const std::string psnr = c.psnr ? fmt::format("PSNR {:.2f} dB", *c.psnr) : "PSNR inf (identical)";
  const std::string ssim = c.ssim ? "SSIM " + ssim_text(*c.ssim) : "SSIM n/a (below 11x11)";
  const std::string ignored =
      c.ignore_antialiasing ? fmt::format(", {} anti-aliased pixels ignored", c.antialiased_pixels)
                            : std::string();
  return fmt::format(
      "{}x{}: {} of {} pixels differ ({:.4g}%) beyond threshold {}{}, max delta {}, mean delta "
      "{:.4g}, {}, {}: {}",
      c.width, c.height, c.differing_pixels, total, 100.0 * c.differing_fraction,
      threshold_text(c.threshold), ignored, delta_text(c.max_delta), c.mean_delta, psnr, ssim,
      verdict);
}

std::ostream& operator<<(std::ostream& out, const Comparison& comparison) {
  return out << to_string(comparison);
}

image::Image diff_image(const image::Image16& actual_in, const image::Image16& expected_in, double threshold,
                 bool ignore_antialiasing) {
  check_threshold("diff_image", threshold);
  check_image("diff_image", "actual", actual_in);
  check_image("diff_image", "expected", expected_in);
  const CommonForm form(actual_in, expected_in);
  const image::Image16& a = form.actual();
  const image::Image16& b = form.expected();
  const auto channels = static_cast<std::size_t>(a.channels);
  const int threshold16 = equal_limit16(threshold);

  image::Image out(std::max(a.width, b.width), std::max(a.height, b.height), 3);
  for (int y = 0; y < out.height; ++y) {
    std::uint8_t* dst = out.row(y);
    for (int x = 0; x < out.width; ++x, dst += 3) {
      const bool in_a = x < a.width && y < a.height;
      const bool in_b = x < b.width && y < b.height;
      if (!in_a || !in_b) {  // a size mismatch: this pixel exists on one side only
        dst[0] = 255;
        dst[1] = 0;
        dst[2] = 255;
        continue;
      }
      const std::uint16_t* pa = a.row(y) + static_cast<std::size_t>(x) * channels;
      const std::uint16_t* pb = b.row(y) + static_cast<std::size_t>(x) * channels;
      int pixel_max = 0;
      for (std::size_t ch = 0; ch < channels; ++ch)
        pixel_max = std::max(pixel_max, std::abs(int{pa[ch]} - int{pb[ch]}));
      if (pixel_max > threshold16 && ignore_antialiasing && antialiased(a, b, x, y, threshold16)) {
        dst[0] = 0;
        dst[1] = 128;
        dst[2] = 255;
      } else if (pixel_max > threshold16) {
        heat(in_8bit_units(pixel_max), threshold, dst);
      } else {
        dst[0] = dst[1] = dst[2] = dimmed(pb, b.channels);
      }
    }
  }
  return out;
}

image::Image diff_image(const image::Image& actual, const image::Image& expected, double threshold,
                 bool ignore_antialiasing) {
  return diff_image(image::to_image16(actual), image::to_image16(expected), threshold, ignore_antialiasing);
}

bool is_antialiased(const image::Image16& a, const image::Image16& b, int x, int y, double threshold) {
  check_threshold("is_antialiased", threshold);
  check_image("is_antialiased", "a", a);
  check_image("is_antialiased", "b", b);
  if (a.width != b.width || a.height != b.height || a.channels != b.channels)
    throw PreconditionError("is_antialiased",
                            fmt::format("images {}x{}x{} and {}x{}x{} differ in size or channels",
                                        a.width, a.height, a.channels, b.width, b.height,
                                        b.channels));
  if (x < 0 || y < 0 || x >= a.width || y >= a.height)
    throw PreconditionError("is_antialiased", fmt::format("pixel ({}, {}) outside {}x{}", x, y,
                                                          a.width, a.height));
  return antialiased(a, b, x, y, equal_limit16(threshold));
}

std::vector<std::string> caption_lines(const Comparison& c) {
  std::vector<std::string> lines = {c.passed ? "PASSED" : "FAILED"};
  if (c.size_mismatch) {
    lines.push_back(fmt::format("SIZE MISMATCH: ACTUAL {}X{}, EXPECTED {}X{}", c.width, c.height,
                                c.expected_width, c.expected_height));
    return lines;
  }
  const long total = long{c.width} * long{c.height};
  std::string differing = fmt::format("DIFFERING {} OF {} PX ({:.4g}%) > THRESHOLD {}",
                                      c.differing_pixels, total, 100.0 * c.differing_fraction,
                                      threshold_text(c.threshold));
  if (c.ignore_antialiasing) differing += fmt::format(", {} AA IGNORED", c.antialiased_pixels);
  lines.push_back(differing);
  lines.push_back(fmt::format("MAX DELTA {}  MEAN {:.4g}", delta_text(c.max_delta), c.mean_delta));
  lines.push_back(fmt::format("PSNR {}  SSIM {}", c.psnr ? fmt::format("{:.2f} DB", *c.psnr) : "INF",
                              c.ssim ? ssim_text(*c.ssim) : "N/A"));
  return lines;
}

namespace {

// 8-bit RGB of one pixel for showing: grey as grey, alpha composited over mid grey (128).
void show_pixel(const std::uint16_t* p, int channels, std::uint8_t* rgb) {
  const bool has_alpha = channels == 2 || channels == 4;
  const double alpha = has_alpha ? p[channels - 1] / 65535.0 : 1.0;
  for (int ch = 0; ch < 3; ++ch) {
    const double v = (channels >= 3 ? p[ch] : p[0]) / kPer8;
    rgb[ch] = static_cast<std::uint8_t>(std::lround(v * alpha + 128.0 * (1.0 - alpha)));
  }
}

void fill(image::Image& image, const image::Rgb& colour) {
  for (std::size_t i = 0; i < image.pixels.size(); i += 3)
    std::copy(colour.begin(), colour.end(), image.pixels.begin() + static_cast<std::ptrdiff_t>(i));
}

constexpr int kPanelGap = 4;  // pixels of background between the panels of side_by_side

}  // namespace

image::Image side_by_side(const image::Image16& actual, const image::Image16& expected, const image::Image& difference,
                   const std::vector<std::string>& caption) {
  check_image("side_by_side", "actual", actual);
  check_image("side_by_side", "expected", expected);
  if (difference.channels != 3 || difference.width < 1 || difference.height < 1)
    throw PreconditionError("side_by_side", fmt::format("difference image {}x{}x{} must be RGB",
                                                        difference.width, difference.height,
                                                        difference.channels));
  const int panel_w = std::max({actual.width, expected.width, difference.width});
  const int panel_h = std::max({actual.height, expected.height, difference.height});
  const int width = 3 * panel_w + 2 * kPanelGap;
  const int scale = text::caption_scale(width);
  const int label_h = 2 * text::kCaptionMargin + text::kGlyphHeight * scale;
  image::Image out(width, label_h + panel_h, 3);
  fill(out, text::kCaptionBackground);
  const char* labels[] = {"EXPECTED", "ACTUAL", "DIFFERENCE"};
  for (int panel = 0; panel < 3; ++panel)
    text::draw_text(out, panel * (panel_w + kPanelGap), text::kCaptionMargin, labels[panel], scale,
              text::kCaptionText);
  const image::Image16* sources[] = {&expected, &actual};
  for (int panel = 0; panel < 2; ++panel) {
    const image::Image16& src = *sources[panel];
    for (int y = 0; y < src.height; ++y)
      for (int x = 0; x < src.width; ++x)
        show_pixel(at(src, x, y), src.channels,
                   out.row(label_h + y) +
                       static_cast<std::size_t>(panel * (panel_w + kPanelGap) + x) * 3);
  }
  for (int y = 0; y < difference.height; ++y)
    std::copy(difference.row(y), difference.row(y) + difference.row_samples(),
              out.row(label_h + y) + static_cast<std::size_t>(2 * (panel_w + kPanelGap)) * 3);
  return text::with_caption(out, caption);
}

Comparison compare_files(const std::filesystem::path& actual_path,
                         const std::filesystem::path& expected_path, const CompareOptions& options,
                         const std::filesystem::path& diff_path,
                         const std::vector<image::PngText>& diff_text,
                         const std::filesystem::path& side_by_side_path) {
  validate(options);
  const image::Image16 actual = image::read_png16(actual_path);
  const image::Image16 expected = image::read_png16(expected_path);
  const Comparison comparison = compare(actual, expected, options);
  if (diff_path.empty() && side_by_side_path.empty()) return comparison;
  const image::Image diff = diff_image(actual, expected, options.threshold, options.ignore_antialiasing);
  const std::vector<std::string> caption = caption_lines(comparison);
  if (!diff_path.empty()) image::write_png(diff_path, text::with_caption(diff, caption), diff_text);
  if (!side_by_side_path.empty())
    image::write_png(side_by_side_path, side_by_side(actual, expected, diff, caption), diff_text);
  return comparison;
}

namespace {

bool is_png_name(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  return ext == ".png";
}

// The PNG files under `dir`, as sorted '/'-separated paths relative to it.
std::set<std::string> png_names(const std::filesystem::path& dir) {
  std::error_code error;
  if (!std::filesystem::is_directory(dir, error))
    throw InputError(SourceLoc{dir.string()}, "not a folder (or does not exist)");
  std::set<std::string> names;
  for (auto it = std::filesystem::recursive_directory_iterator(dir, error);
       !error && it != std::filesystem::recursive_directory_iterator(); it.increment(error)) {
    if (it->is_regular_file(error) && is_png_name(it->path()))
      names.insert(std::filesystem::relative(it->path(), dir).generic_string());
  }
  if (error)
    throw InputError(SourceLoc{dir.string()}, fmt::format("cannot list folder: {}", error.message()));
  return names;
}

// dir / name with its parent folders created; "" when dir is empty (nothing to write).
std::filesystem::path output_path(const std::filesystem::path& dir, const std::string& name) {
  if (dir.empty()) return {};
  const std::filesystem::path path = dir / name;
  std::error_code error;
  std::filesystem::create_directories(path.parent_path(), error);
  if (error)
    throw Error(fmt::format("cannot create folder '{}': {}", path.parent_path().string(),
                            error.message()));
  return path;
}

}  // namespace

DirectoryComparison compare_directories(const std::filesystem::path& actual_dir,
                                        const std::filesystem::path& expected_dir,
                                        const CompareOptions& options,
                                        const std::filesystem::path& diff_dir,
                                        const std::filesystem::path& side_by_side_dir,
                                        const std::vector<image::PngText>& diff_text) {
  validate(options);
  const std::set<std::string> actual = png_names(actual_dir);
  const std::set<std::string> expected = png_names(expected_dir);
  DirectoryComparison out;
  for (const std::string& name : actual) {
    if (!expected.contains(name)) {
      out.only_in_actual.push_back(name);
      continue;
    }
    Comparison c = compare_files(actual_dir / name, expected_dir / name, options);
    // Images only for failures: a passing file needs no picture.
    if (!c.passed && (!diff_dir.empty() || !side_by_side_dir.empty()))
      c = compare_files(actual_dir / name, expected_dir / name, options,
                        output_path(diff_dir, name), diff_text,
                        output_path(side_by_side_dir, name));
    out.files.push_back({name, c});
  }
  for (const std::string& name : expected)
    if (!actual.contains(name)) out.only_in_expected.push_back(name);
  out.passed = out.only_in_actual.empty() && out.only_in_expected.empty() &&
               std::all_of(out.files.begin(), out.files.end(),
                           [](const FileComparison& f) { return f.comparison.passed; });
  return out;
}

std::string summary(const DirectoryComparison& d) {
  const auto failed = std::count_if(d.files.begin(), d.files.end(),
                                    [](const FileComparison& f) { return !f.comparison.passed; });
  return fmt::format("{} compared: {} passed, {} failed; {} only in actual, {} only in expected: {}",
                     d.files.size(), static_cast<long>(d.files.size()) - failed, failed,
                     d.only_in_actual.size(), d.only_in_expected.size(),
                     d.passed ? "passed" : "failed");
}

}  // namespace quatcam::compare

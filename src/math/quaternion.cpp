#include "math/quaternion.h"

#include <array>
#include <charconv>
#include <cmath>
#include <limits>

namespace quatcam::math {
namespace {

bool all_finite(const Eigen::Quaterniond& q) {
  return std::isfinite(q.w()) && std::isfinite(q.x()) && std::isfinite(q.y()) &&
         std::isfinite(q.z());
}

// 8 significant digits: enough to read a value back to ~1e-8 in an error message or a test
// failure, short enough to stay on one line.
std::string format_part(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 32> buffer{};
  const double v = value + 0.0;  // turns −0 into +0
  const auto result =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), v, std::chars_format::general, 8);
  std::string text(buffer.data(), result.ptr);
  // "1e-09" → "1e-9", "1e+20" → "1e20": the exponent as people write it (and as parse_number reads).
  const std::size_t e = text.find('e');
  if (e != std::string::npos) {
    std::string exponent = text.substr(e + 1);
    const bool negative = exponent[0] == '-';
    if (exponent[0] == '-' || exponent[0] == '+') exponent.erase(0, 1);
    while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
    text = text.substr(0, e + 1) + (negative ? "-" : "") + exponent;
  }
  return text;
}

std::string format_norm(const Eigen::Quaterniond& q) {
  // 17 significant digits: a norm of 1.0000001 must not print as 1.
  std::array<char, 32> buffer{};
  const double n = norm(q);
  if (!std::isfinite(n)) return std::isnan(n) ? "nan" : "inf";
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), n,
                                    std::chars_format::general, 17);
  return std::string(buffer.data(), result.ptr);
}

std::string list4(const char* name, double a, double b, double c, double d) {
  return std::string(name) + "(" + format_part(a) + ", " + format_part(b) + ", " +
         format_part(c) + ", " + format_part(d) + ")";
}

void require_finite(const Eigen::Quaterniond& q, std::string_view function) {
  if (!all_finite(q)) {
    throw PreconditionError(function, "q = " + to_string_wxyz(q) + " has a NaN or infinite part");
  }
}

}  // namespace

std::string to_string_wxyz(const Eigen::Quaterniond& q) {
  return list4("wxyz", q.w(), q.x(), q.y(), q.z());
}

std::string to_string_xyzw(const Eigen::Quaterniond& q) {
  return list4("xyzw", q.x(), q.y(), q.z(), q.w());
}

double norm(const Eigen::Quaterniond& q) {
  return q.coeffs().stableNorm();  // coeffs() (x, y, z, w): the order does not matter for a norm
}

Eigen::Quaterniond inverse(const Eigen::Quaterniond& q) {
  require_finite(q, "inverse");
  const double n2 = squared_norm(q);
  if (n2 == 0.0 || !std::isfinite(n2)) {
    // |q|² under- or overflows: divide by |q| twice, which stays in range.
    const double n = norm(q);
    if (n == 0.0) throw PreconditionError("inverse", "q = " + to_string_wxyz(q) + " is zero");
    return scale(1.0 / n, scale(1.0 / n, conjugate(q)));
  }
  return scale(1.0 / n2, conjugate(q));  // q⁻¹ = q̄ / |q|²
}

bool is_unit(const Eigen::Quaterniond& q, double tolerance) {
  if (!all_finite(q)) return false;
  return std::abs(norm(q) - 1.0) <= tolerance;
}

Eigen::Quaterniond normalized(const Eigen::Quaterniond& q) {
  require_finite(q, "normalized");
  const double n = norm(q);
  if (n == 0.0) throw PreconditionError("normalized", "q = " + to_string_wxyz(q) + " is zero");
  return scale(1.0 / n, q);
}

Eigen::Quaterniond normalized_within(const Eigen::Quaterniond& q, double tolerance,
                                     const SourceLoc& loc, NormalisationReport* report) {
  if (!all_finite(q)) {
    throw InputError(loc, "quaternion " + to_string_wxyz(q) +
                              " has a NaN or infinite part; expected a unit quaternion");
  }
  const double n = norm(q);
  if (n == 0.0) {
    throw InputError(loc, "quaternion " + to_string_wxyz(q) +
                              " is zero; a rotation needs a unit quaternion");
  }
  const double correction = std::abs(n - 1.0);
  if (!(correction <= tolerance)) {
    throw InputError(loc, "quaternion " + to_string_wxyz(q) + " has norm " + format_norm(q) +
                              "; expected a unit quaternion (norm within " +
                              format_part(tolerance) + " of 1): normalise it");
  }
  if (report) report->note_quaternion(correction, loc);
  return scale(1.0 / n, q);
}

namespace {
void note(NormalisationReport& report, int& count, double correction, const SourceLoc& at) {
  if (!(correction > kUnitTolerance)) return;  // rounding, not a correction worth a line
  ++count;
  if (correction > report.largest_correction) {
    report.largest_correction = correction;
    report.largest_at = at;
  }
}
}  // namespace

void NormalisationReport::note_quaternion(double correction, const SourceLoc& at) {
  note(*this, quaternions, correction, at);
}

void NormalisationReport::note_matrix(double correction, const SourceLoc& at) {
  note(*this, matrices, correction, at);
}

void NormalisationReport::merge(const NormalisationReport& other) {
  quaternions += other.quaternions;
  matrices += other.matrices;
  if (other.largest_correction > largest_correction) {
    largest_correction = other.largest_correction;
    largest_at = other.largest_at;
  }
}

std::string to_string(const NormalisationReport& report) {
  if (report.empty()) return "";
  auto count = [](int n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  std::string what;
  if (report.quaternions > 0) what = count(report.quaternions, "quaternion", "quaternions");
  if (report.matrices > 0) {
    if (!what.empty()) what += " and ";
    what += count(report.matrices, "rotation matrix", "rotation matrices");
  }
  std::string text = "normalised " + what + "; largest correction " +
                     format_part(report.largest_correction);
  if (!report.largest_at.file.empty()) text += " at " + to_string(report.largest_at);
  return text;
}

namespace detail {
std::string format_number(double value) { return format_part(value); }

void throw_not_unit(std::string_view function, std::string_view name,
                    const Eigen::Quaterniond& q) {
  throw PreconditionError(function, std::string(name) + " = " + to_string_wxyz(q) + " has norm " +
                                        format_norm(q) + ", not within 1e-6 of 1");
}
}  // namespace detail

Eigen::Matrix4d left_matrix(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  Eigen::Matrix4d m;
  // Columns are q·1, q·i, q·j, q·k in (w, x, y, z) coordinates.
  m << w, -x, -y, -z,  //
      x, w, -z, y,     //
      y, z, w, -x,     //
      z, -y, x, w;
  return m;
}

Eigen::Matrix4d right_matrix(const Eigen::Quaterniond& q) {
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  Eigen::Matrix4d m;
  // Columns are 1·q, i·q, j·q, k·q in (w, x, y, z) coordinates.
  m << w, -x, -y, -z,  //
      x, w, z, -y,     //
      y, -z, w, x,     //
      z, y, -x, w;
  return m;
}

PolarForm polar_form(const Eigen::Quaterniond& q) {
  require_finite(q, "polar_form");
  PolarForm polar;
  polar.norm = norm(q);
  const double n = q.vec().stableNorm();
  polar.angle_rad = std::atan2(n, q.w());  // in [0, π]; accurate at both ends, unlike acos
  polar.unit_axis = n > 0.0 ? Eigen::Vector3d(q.vec() / n) : Eigen::Vector3d::UnitX();
  if (polar.norm == 0.0) polar.angle_rad = 0.0;
  return polar;
}

Eigen::Quaterniond exp(const Eigen::Quaterniond& q) {
  const double n = q.vec().stableNorm();
  const double e = std::exp(q.w());
  // sin(n)/n is accurate for every n > 0 (both are known to full relative precision); only
  // n = 0 itself needs its limit 1.
  const double sinc = n > 0.0 ? std::sin(n) / n : 1.0;
  return from_scalar_vector(e * std::cos(n), (e * sinc) * q.vec());
}

Eigen::Quaterniond log(const Eigen::Quaterniond& q) {
  require_finite(q, "log");
  const double r = norm(q);
  if (r == 0.0) throw PreconditionError("log", "q = " + to_string_wxyz(q) + " is zero");
  const double n = q.vec().stableNorm();
  const double theta = std::atan2(n, q.w());
  if (n > 0.0) return from_scalar_vector(std::log(r), (theta / n) * q.vec());
  // Real q: log of a positive real is real; of a negative real, θ = π about the x axis.
  return from_wxyz(std::log(r), q.w() > 0.0 ? 0.0 : theta, 0.0, 0.0);
}

Eigen::Quaterniond pow(const Eigen::Quaterniond& q, double t) {
  require_finite(q, "pow");
  if (!std::isfinite(t)) {
    throw PreconditionError("pow", "exponent t = " + format_part(t) + " is not finite");
  }
  const double r = norm(q);
  if (r == 0.0) {
    if (t > 0.0) return from_wxyz(0.0, 0.0, 0.0, 0.0);
    throw PreconditionError("pow", "0^t with t = " + format_part(t) + " <= 0 is undefined");
  }
  const double n = q.vec().stableNorm();
  const double theta = std::atan2(n, q.w());
  const double rt = std::pow(r, t);
  const double angle = t * theta;
  const Eigen::Vector3d unit_axis = n > 0.0 ? Eigen::Vector3d(q.vec() / n) : Eigen::Vector3d::UnitX();
  return from_scalar_vector(rt * std::cos(angle), (rt * std::sin(angle)) * unit_axis);
}

Eigen::Quaterniond sandwich(const Eigen::Quaterniond& q, const Eigen::Quaterniond& p) {
  return multiply(multiply(q, p), conjugate(q));
}

}  // namespace quatcam::math

#include "poses/trajectory.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "document/yaml_reader.h"
#include "math/pose.h"
#include "math/quaternion.h"
#include "math/rotation.h"

namespace quatcam::poses {
namespace {

/// A pose as the file holds it (its direction, its camera axes), its time in seconds of the
/// file's clock, where the pose is and where its time is (a KITTI times file has its own lines).
struct RawSample {
  double t_file_s = 0.0;
  math::Pose pose;
  SourceLoc loc;
  SourceLoc time_loc;
};

/// The conventions a file's poses are in, fixed by the format or given by the scene.
struct FileConventions {
  PoseDirection direction = PoseDirection::camera_to_world;
  CameraAxes axes = CameraAxes::opencv;
};

/// One field of a line and its column (1-based).
struct Field {
  std::string_view text;
  int column = 0;
};

/// A line of a text file with its number (1-based), '\r' removed.
struct Line {
  std::string_view text;
  int number = 0;
};

std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  int number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back({line, ++number});
    start = end + 1;
  }
  return lines;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
  return s;
}

/// Blank or a '#' comment: skipped by every line format.
bool skipped(std::string_view line) {
  const std::string_view t = trim(line);
  return t.empty() || t.front() == '#';
}

std::vector<Field> split_white(std::string_view line) {
  std::vector<Field> fields;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    if (i >= line.size()) break;
    const std::size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    fields.push_back({line.substr(start, i - start), static_cast<int>(start) + 1});
  }
  return fields;
}

/// Comma-separated fields, each trimmed; its column is that of its first non-blank character.
std::vector<Field> split_commas(std::string_view line) {
  std::vector<Field> fields;
  std::size_t start = 0;
  while (true) {
    std::size_t end = line.find(',', start);
    if (end == std::string_view::npos) end = line.size();
    std::size_t first = start;
    while (first < end && is_space(line[first])) ++first;
    fields.push_back({trim(line.substr(start, end - start)), static_cast<int>(first) + 1});
    if (end == line.size()) break;
    start = end + 1;
  }
  return fields;
}

SourceLoc at(const std::string& file, int line, int column) { return SourceLoc{file, line, column}; }

/// The whole field as a finite double (from_chars: exact for the shortest round-trip decimals).
double number(const Field& field, const std::string& file, int line, std::string_view what) {
  double value = 0.0;
  const char* first = field.text.data();
  const char* last = first + field.text.size();
  const auto [end, ec] = std::from_chars(first, last, value, std::chars_format::general);
  if (ec != std::errc() || end != last || field.text.empty())
    throw InputError(at(file, line, field.column),
                     fmt::format("'{}' is not a number (expected {})", document::quote_excerpt(field.text), what));
  if (!std::isfinite(value))
    throw InputError(at(file, line, field.column),
                     fmt::format("{} = {} is not finite", what, field.text));
  return value;
}

/// A quaternion read from a file under CONVENTIONS' input rule (normalised within 1e-3).
Eigen::Quaterniond unit_quaternion(const Eigen::Quaterniond& q, const SourceLoc& loc,
                                   math::NormalisationReport& report) {
  return math::normalized_within(q, math::kInputUnitTolerance, loc, &report);
}

/// The rotation of a matrix read from a file under the input rule: orthonormal to 1e-3 and
/// projected to the nearest rotation, or an error.
Eigen::Quaterniond rotation_of(const Eigen::Matrix3d& r, const SourceLoc& loc,
                               math::NormalisationReport& report) {
  return math::rotation_within(r, math::kInputUnitTolerance, loc, "the rotation part", &report);
}

[[noreturn]] void fail_at(const SourceLoc& loc, const std::string& message) {
  throw InputError(loc, message);
}

/// A data line of a line format: its fields (split at white space or commas) and where it is.
struct FieldLine {
  const std::string* file = nullptr;
  int line = 0;  // 1-based
  std::vector<Field> fields;

  /// At the line's first field.
  SourceLoc loc() const { return at(*file, line, fields.front().column); }
  /// At field i.
  SourceLoc loc(std::size_t i) const { return at(*file, line, fields[i].column); }
  /// Field i as a finite double; InputError naming `what` at the field otherwise.
  double number_at(std::size_t i, std::string_view what) const {
    return number(fields[i], *file, line, what);
  }
  /// Fields first .. first + N - 1 as numbers, each named by `names` in messages.
  template <std::size_t N>
  std::array<double, N> numbers_at(std::size_t first, const std::array<const char*, N>& names) const {
    std::array<double, N> v{};
    for (std::size_t i = 0; i < N; ++i) v[i] = number_at(first + i, names[i]);
    return v;
  }
  /// InputError at the line unless it has n fields: "<what>, this one <count>".
  void expect_count(std::size_t n, std::string_view what) const {
    if (fields.size() != n) fail_at(loc(), fmt::format("{}, this one {}", what, fields.size()));
  }
};

using Split = std::vector<Field> (*)(std::string_view);

FieldLine field_line(const Line& line, const std::string& file, Split split) {
  return FieldLine{&file, line.number, split(line.text)};
}

/// Calls visit(FieldLine) for each of lines[first..] that is not blank or a '#' comment.
template <class Visit>
void for_each_data_line(const std::vector<Line>& lines, std::size_t first, const std::string& file,
                        Split split, Visit&& visit) {
  for (std::size_t k = first; k < lines.size(); ++k) {
    if (skipped(lines[k].text)) continue;
    visit(field_line(lines[k], file, split));
  }
}

// ---- TUM --------------------------------------------------------------------------------------

std::vector<RawSample> read_tum(std::string_view text, const std::string& file,
                                math::NormalisationReport& report) {
  std::vector<RawSample> out;
  for_each_data_line(split_lines(text), 0, file, split_white, [&](const FieldLine& line) {
    line.expect_count(8, "a TUM line has 8 numbers 'timestamp tx ty tz qx qy qz qw'");
    static constexpr std::array<const char*, 8> kNames{"timestamp", "tx", "ty", "tz",
                                                        "qx",        "qy", "qz", "qw"};
    const std::array<double, 8> v = line.numbers_at(0, kNames);
    RawSample s;
    s.t_file_s = v[0];
    s.pose.translation = Eigen::Vector3d(v[1], v[2], v[3]);
    // TUM stores xyzw.
    s.pose.rotation = unit_quaternion(math::from_xyzw(v[4], v[5], v[6], v[7]), line.loc(4), report);
    s.loc = s.time_loc = line.loc();
    out.push_back(s);
  });
  return out;
}

// ---- KITTI ------------------------------------------------------------------------------------

std::string read_text(const std::filesystem::path& path, const SourceLoc& given_at,
                      std::string_view what) {
  const SourceLoc loc = given_at.file.empty() ? SourceLoc{path.string()} : given_at;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(loc, fmt::format("cannot read {} '{}'", what, path.string()));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(loc, fmt::format("cannot read {} '{}'", what, path.string()));
  return text.str();
}

std::vector<RawSample> read_kitti(std::string_view text, const std::string& file,
                                  const TrajectoryOptions& options, math::NormalisationReport& report) {
  std::vector<RawSample> out;
  for_each_data_line(split_lines(text), 0, file, split_white, [&](const FieldLine& line) {
    line.expect_count(12, "a KITTI pose line has 12 numbers, the rows of the 3x4 matrix [R | t]");
    Eigen::Matrix<double, 3, 4> m;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c)
        m(r, c) = line.number_at(static_cast<std::size_t>(4 * r + c),
                                 fmt::format("row {} column {} of the pose matrix", r + 1, c + 1));
    RawSample s;
    s.pose.rotation = rotation_of(m.leftCols<3>(), line.loc(), report);
    s.pose.translation = m.col(3);
    s.loc = s.time_loc = line.loc();
    out.push_back(s);
  });

  if (options.rate_hz) {
    for (std::size_t i = 0; i < out.size(); ++i)
      out[i].t_file_s = static_cast<double>(i) / *options.rate_hz;
    return out;
  }
  const std::filesystem::path& times_path = *options.times_file;
  const std::string times_name = times_path.string();
  const std::string times = read_text(times_path, options.times_given_at, "KITTI times file");
  std::size_t i = 0;
  int last_line = 0;
  for_each_data_line(split_lines(times), 0, times_name, split_white, [&](const FieldLine& line) {
    line.expect_count(1, "a KITTI times line has one number, the time in seconds");
    if (i >= out.size())
      fail_at(line.loc(), fmt::format("more times than the {} poses of '{}'", out.size(), file));
    out[i].t_file_s = line.number_at(0, "a time in seconds");
    out[i].time_loc = line.loc();
    ++i;
    last_line = line.line;
  });
  if (i != out.size())
    fail_at(at(times_name, last_line, 0),
            fmt::format("{} times for the {} poses of '{}'; expected one time per pose", i,
                        out.size(), file));
  return out;
}

// ---- COLMAP -----------------------------------------------------------------------------------

std::vector<RawSample> read_colmap(std::string_view text, const std::string& file,
                                   double rate_hz, math::NormalisationReport& report) {
  struct Image {
    long long id = 0;
    RawSample sample;
  };
  std::vector<Image> images;
  const std::vector<Line> lines = split_lines(text);
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const Line& line = lines[k];
    // COLMAP's own reader skips blank and comment lines only while looking for an image line;
    // the line after an image line is its POINTS2D line, whatever it holds (often empty).
    if (skipped(line.text)) continue;
    const FieldLine f = field_line(line, file, split_white);
    const SourceLoc loc = f.loc();
    f.expect_count(10, "a COLMAP image line has 10 fields 'IMAGE_ID QW QX QY QZ TX TY TZ "
                       "CAMERA_ID NAME'");
    long long id = 0;
    {
      const std::string_view id_text = f.fields[0].text;
      const char* first = id_text.data();
      const char* last = first + id_text.size();
      const auto [end, ec] = std::from_chars(first, last, id);
      if (ec != std::errc() || end != last || id < 1)
        fail_at(loc, fmt::format("IMAGE_ID '{}' is not a positive integer", document::quote_excerpt(id_text)));
    }
    static constexpr std::array<const char*, 7> kNames{"QW", "QX", "QY", "QZ", "TX", "TY", "TZ"};
    const std::array<double, 7> v = f.numbers_at(1, kNames);
    Image image;
    image.id = id;
    // COLMAP stores QW QX QY QZ (Hamilton, w first).
    image.sample.pose.rotation = unit_quaternion(math::from_wxyz(v[0], v[1], v[2], v[3]), f.loc(1), report);
    image.sample.pose.translation = Eigen::Vector3d(v[4], v[5], v[6]);
    image.sample.loc = image.sample.time_loc = loc;

    if (k + 1 >= lines.size())
      fail_at(loc, fmt::format("image {} lacks its POINTS2D line (it may be empty, but it must "
                               "be there)",
                               id));
    const FieldLine p = field_line(lines[++k], file, split_white);
    if (p.fields.size() % 3 != 0)
      fail_at(p.loc(), fmt::format("the POINTS2D line of image {} has {} fields; expected X Y "
                                   "POINT3D_ID triples",
                                   id, p.fields.size()));
    for (std::size_t i = 0; i < p.fields.size(); ++i) p.number_at(i, "a POINTS2D value");
    images.push_back(image);
  }
  std::stable_sort(images.begin(), images.end(),
                   [](const Image& a, const Image& b) { return a.id < b.id; });
  std::vector<RawSample> out;
  for (std::size_t i = 0; i < images.size(); ++i) {
    if (i > 0 && images[i].id == images[i - 1].id)
      fail_at(images[i].sample.loc, fmt::format("IMAGE_ID {} appears twice (also at line {})",
                                                images[i].id, images[i - 1].sample.loc.line));
    RawSample s = images[i].sample;
    s.t_file_s = static_cast<double>(images[i].id - 1) / rate_hz;
    out.push_back(s);
  }
  return out;
}

// ---- nerfstudio -------------------------------------------------------------------------------

std::vector<RawSample> read_nerfstudio(std::string_view text, const std::string& file,
                                       math::NormalisationReport& report) {
  const YAML::Node doc = document::load_document(std::string(text), file, "not valid JSON");
  const document::Value root(doc, &file, &report);
  if (!root.is_map()) root.fail("a nerfstudio camera path is a JSON object with \"camera_path\"");
  auto member = [&](const document::Value& object, const char* key) {
    const YAML::Node node = object.node()[key];
    if (!node.IsDefined() || node.IsNull())
      object.fail(fmt::format("the camera path lacks \"{}\"", key));
    return object.sibling(node);
  };
  for (const char* key : {"render_width", "render_height"}) {
    const document::Value v = member(root, key);
    if (v.as_int(key) < 1) v.fail(fmt::format("\"{}\" must be a positive integer", key));
  }
  const document::Value seconds_value = member(root, "seconds");
  const double seconds = seconds_value.as_double("seconds");
  if (!(seconds > 0.0)) seconds_value.fail(fmt::format("\"seconds\" = {} must be positive", seconds));
  const std::vector<document::Value> cameras = member(root, "camera_path").as_sequence("camera_path");
  // scripts/render.py: fps = len(cameras) / seconds; frame i is shown at i / fps.
  const double fps = static_cast<double>(cameras.size()) / seconds;
  std::vector<RawSample> out;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const document::Value& camera = cameras[i];
    if (!camera.is_map()) camera.fail(fmt::format("camera_path[{}] must be an object", i));
    const document::Value matrix_value = member(camera, "camera_to_world");
    const std::vector<double> m = matrix_value.as_doubles(16, "camera_to_world (a 4x4 matrix, row-major)");
    const YAML::Node fov_node = camera.node()["fov"];
    if (fov_node.IsDefined() && !fov_node.IsNull()) {
      const document::Value fov = camera.sibling(fov_node);
      const double fov_deg = fov.as_double("fov");
      if (!(fov_deg > 0.0 && fov_deg < 180.0))
        fov.fail(fmt::format("fov = {} must be between 0 and 180 degrees (exclusive)", fov_deg));
    }
    // Row-major: m[4 r + c] is row r, column c (torch's view(4, 4) of the flat list).
    Eigen::Matrix3d r;
    for (int row = 0; row < 3; ++row)
      for (int c = 0; c < 3; ++c) r(row, c) = m[static_cast<std::size_t>(4 * row + c)];
    const double last_row_error = std::max({std::abs(m[12]), std::abs(m[13]), std::abs(m[14]),
                                            std::abs(m[15] - 1.0)});
    if (last_row_error > 1e-6)
      matrix_value.fail(fmt::format("the last row of camera_to_world is [{}, {}, {}, {}]; expected "
                                    "[0, 0, 0, 1] (to 1e-6)",
                                    m[12], m[13], m[14], m[15]));
    RawSample s;
    s.loc = s.time_loc = camera.loc();
    s.pose.rotation = rotation_of(r, matrix_value.loc(), report);
    s.pose.translation = Eigen::Vector3d(m[3], m[7], m[11]);
    s.t_file_s = static_cast<double>(i) / fps;
    out.push_back(s);
  }
  return out;
}

// ---- CSV --------------------------------------------------------------------------------------

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

struct HeaderColumn {
  std::string field;  // as written, trimmed
  std::string name;   // without a leading '#' and a trailing "[unit]"
  std::string unit;   // inside the brackets, trimmed ("" when absent or empty)
  int column = 0;
};

HeaderColumn header_column(const Field& f) {
  HeaderColumn h;
  h.field = std::string(f.text);
  h.column = f.column;
  std::string_view name = f.text;
  if (!name.empty() && name.front() == '#') name.remove_prefix(1);
  name = trim(name);
  if (!name.empty() && name.back() == ']') {
    const std::size_t open = name.rfind('[');
    if (open != std::string_view::npos) {
      h.unit = std::string(trim(name.substr(open + 1, name.size() - open - 2)));
      name = trim(name.substr(0, open));
    }
  }
  h.name = std::string(name);
  return h;
}

struct Role {
  const char* role;
  const std::string CsvColumns::*given;
  std::vector<std::string_view> implied;  // lower case
};

const std::vector<Role>& roles() {
  static const std::vector<Role> kRoles{
      {"t", &CsvColumns::t, {"timestamp", "time", "t"}},
      {"x", &CsvColumns::x, {"x", "tx", "px", "p_x", "pos_x", "position_x", "p_rs_r_x"}},
      {"y", &CsvColumns::y, {"y", "ty", "py", "p_y", "pos_y", "position_y", "p_rs_r_y"}},
      {"z", &CsvColumns::z, {"z", "tz", "pz", "p_z", "pos_z", "position_z", "p_rs_r_z"}},
      {"qw", &CsvColumns::qw, {"qw", "q_w", "quat_w", "orientation_w", "q_rs_w"}},
      {"qx", &CsvColumns::qx, {"qx", "q_x", "quat_x", "orientation_x", "q_rs_x"}},
      {"qy", &CsvColumns::qy, {"qy", "q_y", "quat_y", "orientation_y", "q_rs_y"}},
      {"qz", &CsvColumns::qz, {"qz", "q_z", "quat_z", "orientation_z", "q_rs_z"}},
  };
  return kRoles;
}

std::optional<double> unit_divisor(std::string_view unit) {
  if (unit == "s") return 1.0;
  if (unit == "ms") return 1e3;
  if (unit == "us") return 1e6;
  if (unit == "ns") return 1e9;
  return std::nullopt;
}

std::string_view unit_name(TimeUnit unit) {
  switch (unit) {
    case TimeUnit::s: return "s";
    case TimeUnit::ms: return "ms";
    case TimeUnit::us: return "us";
    case TimeUnit::ns: return "ns";
  }
  return "s";
}

/// The header column of each of roles() (t, x, y, z, qw, qx, qy, qz, in that order): the one
/// `options.columns` names, else the one whose name is implied; none, two, or one column for
/// two roles is an input error.
std::array<std::size_t, 8> csv_role_columns(const std::vector<HeaderColumn>& header,
                                            const Line& header_line, const std::string& file,
                                            const TrajectoryOptions& options) {
  auto names = [&] {
    std::string out;
    for (const HeaderColumn& h : header) out += (out.empty() ? "'" : ", '") + h.name + "'";
    return out;
  };
  std::array<std::size_t, 8> index{};
  for (std::size_t r = 0; r < roles().size(); ++r) {
    const Role& role = roles()[r];
    const std::string& given = options.columns.*role.given;
    std::vector<std::size_t> fits;
    for (std::size_t c = 0; c < header.size(); ++c) {
      const bool fit = given.empty()
                           ? std::find(role.implied.begin(), role.implied.end(),
                                       lower(header[c].name)) != role.implied.end()
                           : header[c].name == given || header[c].field == given;
      if (fit) fits.push_back(c);
    }
    if (!given.empty() && fits.empty())
      fail_at(options.given_at,
              fmt::format("columns.{} = '{}' is not a column of '{}' (line {}: {})", role.role,
                          given, file, header_line.number, names()));
    if (fits.empty())
      fail_at(at(file, header_line.number, 1),
              fmt::format("no column of the header is {} (none of {} is named {}); name it with "
                          "columns: {{{}: NAME}}",
                          role.role, names(), fmt::join(role.implied, ", "), role.role));
    if (fits.size() > 1)
      fail_at(at(file, header_line.number, header[fits[1]].column),
              fmt::format("two columns fit {}: '{}' and '{}'; name the one with columns: {{{}: "
                          "NAME}}",
                          role.role, header[fits[0]].name, header[fits[1]].name, role.role));
    for (std::size_t q = 0; q < r; ++q)
      if (index[q] == fits[0])
        fail_at(options.given_at.file.empty() ? at(file, header_line.number, header[fits[0]].column)
                                              : options.given_at,
                fmt::format("column '{}' is given for both {} and {}", header[fits[0]].name,
                            roles()[q].role, role.role));
    index[r] = fits[0];
  }
  return index;
}

/// What the time column's numbers are divided by to give seconds: from the header's "[unit]" or
/// the scene's time_unit, agreeing when both are given; neither is an input error.
double csv_time_divisor(const HeaderColumn& time_column, const Line& header_line,
                        const std::string& file, const TrajectoryOptions& options) {
  double divisor = 1.0;
  if (!time_column.unit.empty()) {
    const auto d = unit_divisor(time_column.unit);
    if (!d)
      fail_at(at(file, header_line.number, time_column.column),
              fmt::format("the time column's unit [{}] is not one of s, ms, us, ns; give the unit "
                          "with time_unit",
                          time_column.unit));
    if (options.time_unit && unit_name(*options.time_unit) != time_column.unit)
      fail_at(options.given_at,
              fmt::format("time_unit {} contradicts the header of '{}', whose time column '{}' is "
                          "in {}",
                          unit_name(*options.time_unit), file, time_column.field,
                          time_column.unit));
    divisor = *d;
  } else if (options.time_unit) {
    divisor = *unit_divisor(unit_name(*options.time_unit));
  } else {
    fail_at(options.given_at.file.empty() ? at(file, header_line.number, time_column.column)
                                          : options.given_at,
            fmt::format("the time column '{}' of '{}' states no unit; give time_unit: s | ms | us "
                        "| ns",
                        time_column.field, file));
  }
  return divisor;
}

std::vector<RawSample> read_csv(std::string_view text, const std::string& file,
                                const TrajectoryOptions& options, math::NormalisationReport& report) {
  const std::vector<Line> lines = split_lines(text);
  std::size_t k = 0;
  while (k < lines.size() && trim(lines[k].text).empty()) ++k;
  if (k == lines.size()) fail_at(SourceLoc{file}, "the CSV file is empty; expected a header line naming its columns");
  const Line& header_line = lines[k];
  std::vector<HeaderColumn> header;
  for (const Field& f : split_commas(header_line.text)) header.push_back(header_column(f));
  const std::array<std::size_t, 8> index = csv_role_columns(header, header_line, file, options);
  const double divisor = csv_time_divisor(header[index[0]], header_line, file, options);

  std::vector<RawSample> out;
  for_each_data_line(lines, k + 1, file, split_commas, [&](const FieldLine& line) {
    if (line.fields.size() != header.size())
      fail_at(line.loc(), fmt::format("this line has {} fields, the header (line {}) {}",
                                      line.fields.size(), header_line.number, header.size()));
    std::array<double, 8> v{};
    for (std::size_t r = 0; r < 8; ++r)
      v[r] = line.number_at(index[r], fmt::format("a number for {} (column '{}')", roles()[r].role,
                                                  header[index[r]].name));
    RawSample s;
    s.t_file_s = v[0] / divisor;
    s.pose.translation = Eigen::Vector3d(v[1], v[2], v[3]);
    // Each part from its named column: no order is assumed.
    s.pose.rotation = unit_quaternion(math::from_wxyz(v[4], v[5], v[6], v[7]), line.loc(index[4]), report);
    s.loc = s.time_loc = line.loc();
    out.push_back(s);
  });
  return out;
}

// ---- common -----------------------------------------------------------------------------------

FileConventions conventions(const TrajectoryOptions& options) {
  switch (options.format) {
    case TrajectoryFormat::tum:
    case TrajectoryFormat::kitti: return {PoseDirection::camera_to_world, CameraAxes::opencv};
    case TrajectoryFormat::colmap: return {PoseDirection::world_to_camera, CameraAxes::opencv};
    case TrajectoryFormat::nerfstudio: return {PoseDirection::camera_to_world, CameraAxes::opengl};
    case TrajectoryFormat::csv:
      return {*options.direction, options.camera_axes.value_or(CameraAxes::opengl)};
  }
  return {};
}

void check_options(const TrajectoryOptions& options, const std::string& file) {
  constexpr std::string_view kFunction = "parse_trajectory";
  if (!std::isfinite(options.time_offset_s))
    throw PreconditionError(kFunction, fmt::format("time_offset_s = {} is not finite", options.time_offset_s));
  if (!(std::isfinite(options.time_scale) && options.time_scale > 0.0))
    throw PreconditionError(kFunction, fmt::format("time_scale = {} must be positive and finite", options.time_scale));
  if (options.rate_hz && !(std::isfinite(*options.rate_hz) && *options.rate_hz > 0.0))
    throw PreconditionError(kFunction, fmt::format("rate_hz = {} must be positive and finite", *options.rate_hz));
  const bool csv_columns = !options.columns.t.empty() || !options.columns.x.empty() ||
                           !options.columns.y.empty() || !options.columns.z.empty() ||
                           !options.columns.qw.empty() || !options.columns.qx.empty() ||
                           !options.columns.qy.empty() || !options.columns.qz.empty();
  const std::pair<std::string_view, bool> given[] = {
      {"camera_axes", options.camera_axes.has_value()}, {"direction", options.direction.has_value()},
      {"time_unit", options.time_unit.has_value()},     {"rate", options.rate_hz.has_value()},
      {"times", options.times_file.has_value()},        {"columns", csv_columns}};
  for (const auto& [key, is_given] : given) {
    const std::string why = fixed_by_format(options.format, key, options.role);
    if (is_given && !why.empty()) throw PreconditionError(kFunction, why);
  }
  // What a format needs and the scene must say: an input error at the scene's trajectory (or,
  // read without a scene, at the file itself).
  const SourceLoc loc = options.given_at.file.empty() ? SourceLoc{file} : options.given_at;
  switch (options.format) {
    case TrajectoryFormat::kitti:
      if (options.rate_hz.has_value() == options.times_file.has_value())
        fail_at(loc, options.rate_hz ? "a KITTI trajectory takes its times from a times file or a "
                                       "rate, not both"
                                     : "a KITTI pose file holds no times: give times: FILE (one "
                                       "time in seconds per pose) or rate: HZ");
      break;
    case TrajectoryFormat::colmap:
      if (!options.rate_hz)
        fail_at(loc, "COLMAP's images.txt holds no times: give rate: HZ (image IMAGE_ID is at "
                     "(IMAGE_ID - 1) / rate)");
      break;
    case TrajectoryFormat::csv:
      if (!options.direction)
        fail_at(loc, "a CSV trajectory needs direction: camera_to_world | world_to_camera (the "
                     "header cannot say)");
      if (options.role == TrajectoryRole::camera && !options.camera_axes)
        fail_at(loc, "a CSV trajectory of a camera needs camera_axes: opencv | opengl (the "
                     "header cannot say)");
      break;
    case TrajectoryFormat::tum:
    case TrajectoryFormat::nerfstudio: break;
  }
}

}  // namespace

std::string_view to_string(TrajectoryFormat format) {
  switch (format) {
    case TrajectoryFormat::tum: return "tum";
    case TrajectoryFormat::kitti: return "kitti";
    case TrajectoryFormat::colmap: return "colmap";
    case TrajectoryFormat::nerfstudio: return "nerfstudio";
    case TrajectoryFormat::csv: return "csv";
  }
  return "tum";
}

const std::vector<std::string_view>& trajectory_format_names() {
  static const std::vector<std::string_view> kNames{"tum", "kitti", "colmap", "nerfstudio", "csv"};
  return kNames;
}

std::optional<TrajectoryFormat> trajectory_format_named(std::string_view name) {
  for (TrajectoryFormat f : {TrajectoryFormat::tum, TrajectoryFormat::kitti, TrajectoryFormat::colmap,
                             TrajectoryFormat::nerfstudio, TrajectoryFormat::csv})
    if (to_string(f) == name) return f;
  return std::nullopt;
}

std::string fixed_by_format(TrajectoryFormat format, std::string_view key, TrajectoryRole role) {
  using F = TrajectoryFormat;
  const std::string name(to_string(format));
  if (key == "camera_axes") {
    if (role == TrajectoryRole::object)
      return "camera_axes applies to a camera's trajectory; an object takes the file's body frame "
             "as its own";
    if (format == F::tum || format == F::kitti || format == F::colmap)
      return name + " fixes the camera axes: OpenCV (x right, y down, z forward)";
    if (format == F::nerfstudio)
      return "nerfstudio fixes the camera axes: OpenGL (looks along -Z, +Y up)";
    return "";
  }
  if (key == "direction") {
    if (format == F::colmap) return "colmap fixes the direction: world_to_camera";
    if (format == F::csv) return "";
    return name + " fixes the direction: camera_to_world";
  }
  if (key == "quaternion_order") {
    if (format == F::tum) return "tum fixes the quaternion order: qx qy qz qw (xyzw)";
    if (format == F::colmap) return "colmap fixes the quaternion order: QW QX QY QZ (wxyz)";
    if (format == F::csv)
      return "a CSV names each quaternion part's column (columns: {qw, qx, qy, qz}), so there is no "
             "order to give";
    return name + " gives a rotation matrix, not a quaternion";
  }
  if (key == "time_unit") {
    if (format == F::csv) return "";
    if (format == F::colmap) return "colmap holds no times (they come from rate, in seconds)";
    return name + " fixes the time unit: seconds";
  }
  if (key == "rate") {
    if (format == F::kitti || format == F::colmap) return "";
    if (format == F::nerfstudio)
      return "nerfstudio's times come from its \"seconds\" and its number of cameras";
    return name + " gives each pose its own time";
  }
  if (key == "times") {
    if (format == F::kitti) return "";
    if (format == F::colmap) return "colmap takes its times from rate";
    if (format == F::nerfstudio)
      return "nerfstudio's times come from its \"seconds\" and its number of cameras";
    return name + " gives each pose its own time";
  }
  if (key == "columns") {
    if (format == F::csv) return "";
    return name + " has fixed columns; columns is for csv";
  }
  return "";
}

Trajectory parse_trajectory(std::string_view text, const std::string& file,
                            const TrajectoryOptions& options) {
  check_options(options, file);
  Trajectory out{options.format, file, {}, {}};
  math::NormalisationReport& report = out.normalisations;
  std::vector<RawSample> raw;
  switch (options.format) {
    case TrajectoryFormat::tum: raw = read_tum(text, file, report); break;
    case TrajectoryFormat::kitti: raw = read_kitti(text, file, options, report); break;
    case TrajectoryFormat::colmap: raw = read_colmap(text, file, *options.rate_hz, report); break;
    case TrajectoryFormat::nerfstudio: raw = read_nerfstudio(text, file, report); break;
    case TrajectoryFormat::csv: raw = read_csv(text, file, options, report); break;
  }
  if (raw.empty())
    fail_at(SourceLoc{file}, fmt::format("the {} trajectory holds no pose", to_string(options.format)));

  const FileConventions c = conventions(options);
  out.samples.reserve(raw.size());
  for (const RawSample& r : raw) {
    TrajectorySample s;
    s.loc = r.loc;
    // 1. direction: a world-to-camera pose is inverted into camera-to-world.
    s.pose = c.direction == PoseDirection::world_to_camera ? r.pose.inverse() : r.pose;
    // 2. camera axes: world_from_gl = world_from_cv ⊗ cv_from_gl (exact; cameras only).
    if (options.role == TrajectoryRole::camera && c.axes == CameraAxes::opencv)
      s.pose.rotation = math::multiply(s.pose.rotation, math::cv_from_gl());
    // 3. time on the scene's clock.
    s.t_s = options.time_scale * r.t_file_s + options.time_offset_s;
    if (!std::isfinite(s.t_s))
      fail_at(r.time_loc, fmt::format("the time {} s on the scene's clock is not finite", s.t_s));
    if (!out.samples.empty() && s.t_s <= out.samples.back().t_s)
      fail_at(r.time_loc,
              fmt::format("time {} s {} the previous sample's {} s (line {}); a trajectory's times "
                          "must increase",
                          s.t_s, s.t_s == out.samples.back().t_s ? "repeats" : "comes before",
                          out.samples.back().t_s, out.samples.back().loc.line));
    out.samples.push_back(s);
  }
  return out;
}

bool looks_like_colmap_images(std::string_view text) {
  for (const Line& line : split_lines(text)) {
    if (skipped(line.text)) continue;
    return split_white(line.text).size() == 10;
  }
  return false;
}

Trajectory read_trajectory(const std::filesystem::path& path, const TrajectoryOptions& options) {
  const std::string text = read_text(path, options.given_at, "trajectory file");
  return parse_trajectory(text, path.string(), options);
}

}  // namespace quatcam::poses

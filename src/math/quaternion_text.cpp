#include "math/quaternion_text.h"

#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

#include "math/quaternion.h"

namespace quatcam::math {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

constexpr double kDegree = std::numbers::pi / 180.0;

// A value inside braces: a number, a word (Euler order), or a list of values.
struct Value {
  enum class Kind { number, word, list };
  Kind kind = Kind::number;
  double number = 0.0;
  std::string word;
  std::vector<Value> items;
  std::size_t pos = 0;  // where it starts in the text
};

class Parser {
 public:
  Parser(std::string_view text, const SourceLoc& origin, std::string_view what)
      : text_(text), origin_(origin), what_(what) {}

  [[noreturn]] void fail(std::size_t pos, const std::string& expected) const {
    SourceLoc loc = origin_;
    const int base = origin_.column > 0 ? origin_.column : 1;
    loc.column = base + static_cast<int>(pos);
    throw InputError(loc, "cannot read " + std::string(what_) + " '" + std::string(text_) +
                              "': expected " + expected + " (column " +
                              std::to_string(static_cast<int>(pos) + 1) + ")");
  }

  std::size_t pos() const { return pos_; }
  void reset(std::size_t pos) { pos_ = pos; }
  bool at_end() const { return pos_ >= text_.size(); }
  char peek(std::size_t ahead = 0) const {
    return pos_ + ahead < text_.size() ? text_[pos_ + ahead] : '\0';
  }
  void skip_spaces() {
    while (!at_end() && is_space(text_[pos_])) ++pos_;
  }
  bool consume(char c) {
    if (peek() != c) return false;
    ++pos_;
    return true;
  }
  void expect(char c, const std::string& expected) {
    if (!consume(c)) fail(pos_, expected);
  }
  void expect_end() {
    skip_spaces();
    if (!at_end()) fail(pos_, "the end of the text");
  }

  bool number_starts() const {
    return is_digit(peek()) || (peek() == '.' && is_digit(peek(1)));
  }
  bool signed_number_starts() const {
    if (number_starts()) return true;
    if (peek() != '+' && peek() != '-') return false;
    return is_digit(peek(1)) || (peek(1) == '.' && is_digit(peek(2)));
  }

  // digits [. digits] [e [sign] digits], at least one digit in the mantissa.
  double unsigned_number() {
    const std::size_t start = pos_;
    bool digits = false;
    while (is_digit(peek())) { ++pos_; digits = true; }
    if (peek() == '.') {
      ++pos_;
      while (is_digit(peek())) { ++pos_; digits = true; }
    }
    if (!digits) fail(start, "a number");
    if (peek() == 'e' || peek() == 'E') {
      const std::size_t e = pos_;
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      if (!is_digit(peek())) fail(e, "digits after the exponent 'e'");
      while (is_digit(peek())) ++pos_;
    }
    double value = 0.0;
    const char* first = text_.data() + start;
    const char* last = text_.data() + pos_;
    const auto result = std::from_chars(first, last, value, std::chars_format::general);
    if (result.ec == std::errc::result_out_of_range || !std::isfinite(value)) {
      fail(start, "a number within the range of double");
    }
    if (result.ec != std::errc() || result.ptr != last) fail(start, "a number");
    return value;
  }

  double signed_number() {
    double sign = 1.0;
    if (consume('-')) sign = -1.0;
    else consume('+');
    if (!number_starts()) fail(pos_, "a number");
    return sign * unsigned_number();
  }

  std::string word() {
    const std::size_t start = pos_;
    while (is_letter(peek()) || (pos_ > start && is_digit(peek()))) ++pos_;
    return std::string(text_.substr(start, pos_ - start));
  }

  // A key: a word, or a word in double or single quotes (JSON style).
  std::string key() {
    const char quote = peek();
    if (quote == '"' || quote == '\'') {
      ++pos_;
      const std::string k = word();
      if (k.empty()) fail(pos_, "a key");
      expect(quote, std::string("the closing ") + quote);
      return k;
    }
    const std::string k = word();
    if (k.empty()) fail(pos_, "a key such as w, x, y, z, axis, angle_deg, euler_deg, order or matrix");
    return k;
  }

  Value value() {
    Value v;
    v.pos = pos_;
    if (consume('[')) {
      v.kind = Value::Kind::list;
      skip_spaces();
      if (consume(']')) return v;
      while (true) {
        v.items.push_back(value());
        skip_spaces();
        if (consume(']')) return v;
        if (consume(',')) {
          skip_spaces();
          continue;
        }
        if (signed_number_starts() || peek() == '[') continue;  // spaces between items
        fail(pos_, "',' or ']'");
      }
    }
    if (signed_number_starts()) {
      v.number = signed_number();
      return v;
    }
    const char quote = peek();
    if (quote == '"' || quote == '\'') {
      ++pos_;
      v.kind = Value::Kind::word;
      v.word = word();
      expect(quote, std::string("the closing ") + quote);
      return v;
    }
    if (is_letter(peek())) {
      v.kind = Value::Kind::word;
      v.word = word();
      return v;
    }
    fail(pos_, "a number, a list [..] or a name");
  }

  // A list of exactly `count` numbers, commas or spaces between them, up to `close`.
  std::vector<double> numbers_until(char close, std::size_t count) {
    std::vector<double> out;
    skip_spaces();
    while (!consume(close)) {
      if (!out.empty()) {
        if (consume(',')) skip_spaces();
        else if (!signed_number_starts()) fail(pos_, std::string("',' or '") + close + "'");
      }
      if (!signed_number_starts()) fail(pos_, "a number");
      if (out.size() == count) fail(pos_, std::string("'") + close + "' after " + std::to_string(count) + " numbers");
      out.push_back(signed_number());
      skip_spaces();
      if (at_end()) fail(pos_, std::string("',' or '") + close + "'");
    }
    if (out.size() != count) fail(pos_ - 1, std::to_string(count) + " numbers, not " + std::to_string(out.size()));
    return out;
  }

 private:
  std::string_view text_;
  const SourceLoc& origin_;
  std::string_view what_;
  std::size_t pos_ = 0;
};

const char* const kQuaternionForms =
    "a quaternion: w + xi + yj + zk (like 0.7071+0.7071k), wxyz:[w, x, y, z], "
    "xyzw:[x, y, z, w] or {w: .., x: .., y: .., z: ..}";

// ---- the written form w + xi + yj + zk -----------------------------------------------------------

Eigen::Quaterniond parse_written_form(Parser& p) {
  std::array<std::optional<double>, 4> parts;  // w, x, y, z
  constexpr std::array<char, 4> kName = {'w', 'i', 'j', 'k'};
  bool first = true;
  while (true) {
    p.skip_spaces();
    const std::size_t term = p.pos();
    double sign = 1.0;
    if (p.consume('-')) sign = -1.0;
    else if (!p.consume('+') && !first) p.fail(p.pos(), "'+' or '-' before the next part");
    p.skip_spaces();
    const bool has_number = p.number_starts();
    const double coefficient = has_number ? p.unsigned_number() : 1.0;
    p.skip_spaces();
    bool star = false;
    if (has_number && p.consume('*')) {
      star = true;
      p.skip_spaces();
    }
    int index = 0;
    switch (p.peek()) {
      case 'i': index = 1; break;
      case 'j': index = 2; break;
      case 'k': index = 3; break;
      default: break;
    }
    if (index > 0) p.consume(p.peek());
    if (index == 0 && (!has_number || star)) {
      p.fail(p.pos(), first && !has_number && p.pos() == term ? std::string(kQuaternionForms)
                                                             : "a number, or i, j, k");
    }
    if (index > 0 && is_letter(p.peek())) p.fail(p.pos(), "'+' or '-' before the next part");
    const auto slot = static_cast<std::size_t>(index);
    if (parts[slot]) {
      p.fail(term, std::string("each part once, but the ") +
                       (index == 0 ? std::string("real") : std::string(1, kName[slot])) +
                       " part is given twice");
    }
    parts[slot] = sign * coefficient;
    first = false;
    p.skip_spaces();
    if (p.at_end()) break;
  }
  return from_wxyz(parts[0].value_or(0.0), parts[1].value_or(0.0), parts[2].value_or(0.0),
                   parts[3].value_or(0.0));
}

// ---- wxyz:[..] / xyzw(..) -------------------------------------------------------------------------

Eigen::Quaterniond from_order(const std::string& order, const std::vector<double>& v) {
  return order == "wxyz" ? from_wxyz(v[0], v[1], v[2], v[3]) : from_xyzw(v[0], v[1], v[2], v[3]);
}

Eigen::Quaterniond parse_ordered(Parser& p, const std::string& order) {
  p.skip_spaces();
  char close = ')';
  if (p.consume(':')) {
    p.skip_spaces();
    p.expect('[', "'[' after '" + order + ":'");
    close = ']';
  } else if (!p.consume('(')) {
    p.fail(p.pos(), "':[' or '(' after '" + order + "'");
  }
  const std::vector<double> v = p.numbers_until(close, 4);
  p.expect_end();
  return from_order(order, v);
}

// ---- braces ---------------------------------------------------------------------------------------

struct Entry {
  std::string key;
  std::size_t key_pos;
  Value value;
};

double need_number(Parser& p, const Entry& e) {
  if (e.value.kind != Value::Kind::number) p.fail(e.value.pos, "a number for '" + e.key + "'");
  return e.value.number;
}

std::vector<double> need_numbers(Parser& p, const Value& v, std::size_t count, const std::string& key) {
  const std::string expected = "a list of " + std::to_string(count) + " numbers for '" + key + "'";
  if (v.kind != Value::Kind::list || v.items.size() != count) p.fail(v.pos, expected);
  std::vector<double> out;
  for (const Value& item : v.items) {
    if (item.kind != Value::Kind::number) p.fail(item.pos, expected);
    out.push_back(item.number);
  }
  return out;
}

/// The entries of `{key: value, ...}` with the positions of its braces; each key known and
/// given once.
struct Braces {
  std::vector<Entry> entries;
  std::size_t open = 0;   // of '{'
  std::size_t close = 0;  // of '}'

  const Entry* find(const char* key) const {
    for (const Entry& e : entries) {
      if (e.key == key) return &e;
    }
    return nullptr;
  }
  /// Every key must belong to the form chosen by the first one.
  void only(Parser& p, std::initializer_list<const char*> allowed, const std::string& form) const {
    for (const Entry& e : entries) {
      bool ok = false;
      for (const char* a : allowed) ok = ok || e.key == a;
      if (!ok) p.fail(e.key_pos, "only the keys of " + form + ", not '" + e.key + "'");
    }
  }
};

/// One `key: value` inside braces: a known key, not given before.
Entry read_entry(Parser& p, const std::vector<Entry>& before) {
  p.skip_spaces();
  Entry e;
  e.key_pos = p.pos();
  e.key = p.key();
  static const std::array<const char*, 13> kKeys = {
      "w", "x", "y", "z", "wxyz", "xyzw", "axis", "angle_deg", "angle_rad",
      "euler_deg", "euler_rad", "order", "matrix"};
  bool known = false;
  for (const char* k : kKeys) known = known || e.key == k;
  if (!known) {
    p.fail(e.key_pos, "a key among w, x, y, z, wxyz, xyzw, axis, angle_deg, angle_rad, "
                      "euler_deg, euler_rad, order, matrix (not '" + e.key + "')");
  }
  for (const Entry& other : before) {
    if (other.key == e.key) p.fail(e.key_pos, "each key once, but '" + e.key + "' is given twice");
  }
  p.skip_spaces();
  p.expect(':', "':' after '" + e.key + "'");
  p.skip_spaces();
  e.value = p.value();
  return e;
}

/// `{...}` up to the end of the text; empty braces are an error.
Braces read_braces(Parser& p) {
  Braces b;
  b.open = p.pos();
  p.expect('{', "'{'");
  p.skip_spaces();
  b.close = p.pos();
  if (!p.consume('}')) {
    while (true) {
      b.entries.push_back(read_entry(p, b.entries));
      p.skip_spaces();
      if (p.consume(',')) continue;
      b.close = p.pos();
      if (p.consume('}')) break;
      p.fail(p.pos(), "',' or '}'");
    }
  }
  p.expect_end();
  if (b.entries.empty()) p.fail(b.open, std::string(kQuaternionForms) + ", not empty braces");
  return b;
}

Eigen::Quaterniond from_named_parts(Parser& p, const Braces& b) {
  b.only(p, {"w", "x", "y", "z"}, "named parts {w, x, y, z}");
  std::array<double, 4> v{};
  const std::array<const char*, 4> names = {"w", "x", "y", "z"};
  for (std::size_t i = 0; i < 4; ++i) {
    const Entry* e = b.find(names[i]);
    if (e == nullptr) p.fail(b.close, std::string("all four parts w, x, y, z, but '") + names[i] + "' is missing");
    v[i] = need_number(p, *e);
  }
  return from_wxyz(v[0], v[1], v[2], v[3]);
}

Eigen::Quaterniond from_axis_angle_entries(Parser& p, const Braces& b) {
  b.only(p, {"axis", "angle_deg", "angle_rad"}, "{axis: [..], angle_deg: ..}");
  const Entry* axis = b.find("axis");
  const Entry* deg = b.find("angle_deg");
  const Entry* rad = b.find("angle_rad");
  if (axis == nullptr) p.fail(b.close, "'axis: [ux, uy, uz]' with the angle");
  if (deg != nullptr && rad != nullptr) p.fail(rad->key_pos, "angle_deg or angle_rad, not both");
  if (deg == nullptr && rad == nullptr) p.fail(b.close, "'angle_deg: ..' or 'angle_rad: ..' with the axis");
  const std::vector<double> a = need_numbers(p, axis->value, 3, "axis");
  const Eigen::Vector3d u(a[0], a[1], a[2]);
  if (u.lpNorm<Eigen::Infinity>() == 0.0) p.fail(axis->value.pos, "a non-zero axis");
  const double angle = deg != nullptr ? need_number(p, *deg) * kDegree : need_number(p, *rad);
  return from_axis_angle(u, angle);
}

Eigen::Quaterniond from_euler_entries(Parser& p, const Braces& b) {
  b.only(p, {"euler_deg", "euler_rad", "order"}, "{euler_deg: [..], order: ZYX}");
  const Entry* deg = b.find("euler_deg");
  const Entry* rad = b.find("euler_rad");
  const Entry* order = b.find("order");
  if (deg != nullptr && rad != nullptr) p.fail(rad->key_pos, "euler_deg or euler_rad, not both");
  if (deg == nullptr && rad == nullptr) p.fail(b.close, "'euler_deg: [a, b, c]' or 'euler_rad: [a, b, c]'");
  if (order == nullptr) p.fail(b.close, "'order: ..' with the Euler angles, e.g. order: ZYX");
  if (order->value.kind != Value::Kind::word) p.fail(order->value.pos, "an Euler order such as ZYX (intrinsic) or zyx (extrinsic)");
  const auto seq = parse_euler_sequence(order->value.word);
  if (!seq) {
    p.fail(order->value.pos, "an Euler order: three of x, y, z without equal neighbours, all upper "
                            "case (intrinsic, ZYX) or all lower case (extrinsic, zyx), not '" +
                                 order->value.word + "'");
  }
  const Entry* angles = deg != nullptr ? deg : rad;
  const std::vector<double> a = need_numbers(p, angles->value, 3, angles->key);
  const double scale_to_rad = deg != nullptr ? kDegree : 1.0;
  return from_euler(*seq, Eigen::Vector3d(a[0], a[1], a[2]) * scale_to_rad);
}

Eigen::Quaterniond from_matrix_entry(Parser& p, const Braces& b) {
  b.only(p, {"matrix"}, "{matrix: [[..], [..], [..]]}");
  const Value& m = b.entries.front().value;
  const std::string expected = "three rows of three numbers for 'matrix'";
  if (m.kind != Value::Kind::list || m.items.size() != 3) p.fail(m.pos, expected);
  Eigen::Matrix3d r;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::vector<double> row = need_numbers(p, m.items[i], 3, "matrix row");
    for (std::size_t j = 0; j < 3; ++j) r(static_cast<int>(i), static_cast<int>(j)) = row[j];
  }
  // CONVENTIONS' input rule: within 1e-3 of orthonormal, projected to the nearest rotation.
  if (!is_rotation_matrix(r, kInputUnitTolerance)) {
    p.fail(m.pos, "a rotation matrix (orthonormal to 1e-3, determinant +1)");
  }
  return from_rotation_matrix(nearest_rotation(r));
}

/// `{...}`: the form is chosen by the first key (named parts, explicit order, axis-angle,
/// Euler angles or matrix) and every other key must belong to it.
Eigen::Quaterniond parse_braces(Parser& p) {
  const Braces b = read_braces(p);
  const std::string first = b.entries.front().key;
  if (first == "w" || first == "x" || first == "y" || first == "z") return from_named_parts(p, b);
  if (first == "wxyz" || first == "xyzw") {
    b.only(p, {first.c_str()}, "{" + first + ": [..]}");
    return from_order(first, need_numbers(p, b.entries.front().value, 4, first));
  }
  if (first == "axis" || first == "angle_deg" || first == "angle_rad") return from_axis_angle_entries(p, b);
  if (first == "euler_deg" || first == "euler_rad" || first == "order") return from_euler_entries(p, b);
  return from_matrix_entry(p, b);
}

}  // namespace

Eigen::Quaterniond parse_quaternion(std::string_view text, const SourceLoc& origin) {
  Parser p(text, origin, "quaternion");
  p.skip_spaces();
  if (p.at_end()) p.fail(p.pos(), kQuaternionForms);
  if (p.peek() == '{') return parse_braces(p);
  if (is_letter(p.peek())) {
    const std::size_t start = p.pos();
    const std::string w = p.word();
    if (w == "wxyz" || w == "xyzw") return parse_ordered(p, w);
    if (w.size() > 1) {
      p.fail(start, "'wxyz' or 'xyzw' before a list, or " + std::string(kQuaternionForms) +
                        " (not '" + w + "')");
    }
    p.reset(start);
  }
  return parse_written_form(p);
}

double parse_number(std::string_view text, const SourceLoc& origin) {
  Parser p(text, origin, "number");
  p.skip_spaces();
  if (!p.signed_number_starts()) p.fail(p.pos(), "a number such as 1, -0.5 or 2.5e-3");
  const double v = p.signed_number();
  p.expect_end();
  return v;
}

EulerSequence parse_euler_order(std::string_view text, const SourceLoc& origin) {
  Parser p(text, origin, "Euler order");
  p.skip_spaces();
  const std::size_t start = p.pos();
  const std::string w = p.word();
  const auto seq = parse_euler_sequence(w);
  if (!seq) {
    p.fail(start, "three of x, y, z without equal neighbours, all upper case (intrinsic, e.g. "
                  "ZYX) or all lower case (extrinsic, e.g. zyx)");
  }
  p.expect_end();
  return *seq;
}

Eigen::Matrix3d parse_matrix3(std::string_view text, const SourceLoc& origin) {
  Parser p(text, origin, "matrix");
  p.skip_spaces();
  const std::size_t start = p.pos();
  if (p.peek() != '[') p.fail(start, "'[' starting rows [[r00, r01, r02], [..], [..]]");
  const Value m = p.value();
  p.expect_end();
  if (m.items.size() != 3) p.fail(start, "three rows [[r00, r01, r02], [..], [..]]");
  Eigen::Matrix3d r;
  for (std::size_t i = 0; i < 3; ++i) {
    const Value& row = m.items[i];
    if (row.kind != Value::Kind::list || row.items.size() != 3) p.fail(row.pos, "a row of three numbers");
    for (std::size_t j = 0; j < 3; ++j) {
      if (row.items[j].kind != Value::Kind::number) p.fail(row.items[j].pos, "a number");
      r(static_cast<int>(i), static_cast<int>(j)) = row.items[j].number;
    }
  }
  return r;
}

}  // namespace quatcam::math

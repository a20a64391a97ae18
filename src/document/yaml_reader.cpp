#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "document/yaml_reader.h"

namespace quatcam::document {

SourceLoc Value::loc() const {
  const YAML::Mark mark = where_ ? *where_ : node_.Mark();
  if (mark.is_null()) return SourceLoc{*file_, 0, 0};
  return SourceLoc{*file_, mark.line + 1, mark.column + 1};
}

std::string Value::describe() const {
  if (is_null()) return "nothing (null)";
  if (node_.IsMap()) return "a mapping";
  if (node_.IsSequence()) return fmt::format("a sequence of {}", node_.size());
  return fmt::format("'{}'", quote_excerpt(node_.Scalar()));
}

std::string quote_excerpt(std::string_view text) {
  std::string out;
  std::size_t shown = 0;  // characters shown, a UTF-8 sequence counting as one
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    const bool continuation = (byte & 0xC0) == 0x80;
    if (!continuation) {
      if (shown == kQuoteLimit) return out + "…";
      ++shown;
    }
    switch (text[i]) {
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default: out += text[i];
    }
  }
  return out;
}

void Value::fail(const std::string& message) const { throw InputError(loc(), message); }

double positive(const Value& v, std::string_view what) {
  const double x = v.as_double(what);
  if (!(x > 0.0)) v.fail(fmt::format("{} must be positive, got {}", what, x));
  return x;
}

double positive_or(const Map& map, std::string_view key, double fallback) {
  if (auto v = map.find(key)) return positive(*v, key);
  return fallback;
}

double Value::as_double(std::string_view what) const {
  if (is_scalar()) {
    // yaml-cpp's conversion accepts "1", "1.5", "1e3", ".inf", ".nan"; reject the last two.
    double v = 0.0;
    if (YAML::convert<double>::decode(node_, v)) {
      if (!std::isfinite(v)) fail(fmt::format("expected a finite number for {}, got {}", what, describe()));
      return v;
    }
  }
  fail(fmt::format("expected a number for {}, got {}", what, describe()));
}

int Value::as_int(std::string_view what) const {
  if (is_scalar()) {
    long long v = 0;
    if (YAML::convert<long long>::decode(node_, v)) {
      if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
        fail(fmt::format("{} = {} is out of range", what, v));
      return static_cast<int>(v);
    }
  }
  fail(fmt::format("expected an integer for {}, got {}", what, describe()));
}

bool Value::as_bool(std::string_view what) const {
  bool v = false;
  if (is_scalar() && YAML::convert<bool>::decode(node_, v)) return v;
  fail(fmt::format("expected true or false for {}, got {}", what, describe()));
}

std::string Value::as_string(std::string_view what) const {
  if (is_scalar()) return node_.Scalar();
  fail(fmt::format("expected a string for {}, got {}", what, describe()));
}

std::vector<Value> Value::as_sequence(std::string_view what) const {
  if (!is_sequence()) fail(fmt::format("expected a sequence for {}, got {}", what, describe()));
  std::vector<Value> items;
  items.reserve(node_.size());
  for (const YAML::Node& item : node_) items.emplace_back(item, file_, normalisations_);
  return items;
}

std::vector<double> Value::as_doubles(std::size_t n, std::string_view what) const {
  if (!is_sequence() || node_.size() != n) {
    fail(fmt::format("expected a sequence of {} numbers for {}, got {}", n, what, describe()));
  }
  std::vector<double> out;
  out.reserve(n);
  for (const Value& item : as_sequence(what)) out.push_back(item.as_double(what));
  return out;
}

Eigen::Vector3d Value::as_vec3(std::string_view what) const {
  const std::vector<double> v = as_doubles(3, what);
  return {v[0], v[1], v[2]};
}

YAML::Node load_document(const std::string& text, const std::string& file_name,
                         std::string_view problem) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    // yaml-cpp marks count from zero; messages count from one.
    throw InputError(SourceLoc{file_name, e.mark.line + 1, e.mark.column + 1},
                     fmt::format("{}: {}", problem, e.msg));
  }
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

namespace {

/// Names that users bring from other tools (Blender, glTF, three.js, OpenCV) for a key that
/// quatcam spells otherwise. An alias applies where `when` is a known key (so `width` under the
/// camera, whose keys include fov_y_deg, points to render), and its hint replaces the nearest
/// spelling, which can point the wrong way (`fov` is 2 edits from `far`). docs/scene-files.md
/// lists the table.
struct KeyAlias {
  std::string_view alias;
  std::string_view when;
  std::string_view hint;
};

constexpr KeyAlias kKeyAliases[] = {
    {"fov", "fov_y_deg", "did you mean 'fov_y_deg'? the vertical field of view in degrees"},
    {"fovy", "fov_y_deg", "did you mean 'fov_y_deg'? the vertical field of view in degrees"},
    {"fov_y", "fov_y_deg", "did you mean 'fov_y_deg'? the vertical field of view in degrees"},
    {"fov_deg", "fov_y_deg", "did you mean 'fov_y_deg'? the vertical field of view in degrees"},
    {"yfov", "fov_y_deg", "did you mean 'fov_y_deg'? the vertical field of view in degrees"},
    {"rotation", "orientation", "did you mean 'orientation'?"},
    {"quaternion", "orientation", "did you mean 'orientation'? e.g. orientation: {w: 1, x: 0, y: 0, z: 0}"},
    {"rot", "orientation", "did you mean 'orientation'?"},
    {"pos", "position", "did you mean 'position'?"},
    {"translation", "position", "did you mean 'position'?"},
    {"location", "position", "did you mean 'position'?"},
    {"lookat", "target", "did you mean orientation: {look_at: [x, y, z]}? (or target: [x, y, z] | NAME, which follows it in time)"},
    {"look_at", "target", "did you mean orientation: {look_at: [x, y, z]}? (or target: [x, y, z] | NAME, which follows it in time)"},
    {"width", "fov_y_deg", "the image size belongs to render: render: {width: ..., height: ...}"},
    {"height", "fov_y_deg", "the image size belongs to render: render: {width: ..., height: ...}"},
    {"resolution", "fov_y_deg", "the image size belongs to render: render: {width: ..., height: ...}"},
    {"colour", "color", "did you mean 'color'?"},
};

}  // namespace

std::string suggestion(std::string_view key, std::initializer_list<std::string_view> known) {
  for (const KeyAlias& alias : kKeyAliases) {
    if (alias.alias != key) continue;
    if (std::find(known.begin(), known.end(), alias.when) != known.end()) return fmt::format(" ({})", alias.hint);
  }
  std::string_view best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (std::string_view candidate : known) {
    const std::size_t d = edit_distance(key, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  // A typo is at most a third of the word away (at least 2 edits: 'positon', 'oreintation').
  const std::size_t limit = std::max<std::size_t>(2, best.size() / 3);
  if (!best.empty() && best_distance <= limit) return fmt::format(" (did you mean '{}'?)", best);
  std::string list;
  for (std::string_view candidate : known) {
    if (!list.empty()) list += ", ";
    list += candidate;
  }
  return fmt::format(" (expected one of: {})", list);
}

Map::Map(const Value& value, std::string_view what, std::initializer_list<std::string_view> known)
    : self_(value), what_(what) {
  if (!value.is_map()) value.fail(fmt::format("expected a mapping for {}, got {}", what, value.describe()));
  for (auto it = value.node().begin(); it != value.node().end(); ++it) {
    const Value key_value(it->first, &value.file());
    if (!it->first.IsScalar()) key_value.fail(fmt::format("expected a plain key in {}", what));
    const std::string key = it->first.Scalar();
    bool ok = false;
    for (std::string_view k : known) ok = ok || k == key;
    if (!ok) {
      key_value.fail(fmt::format("unknown key '{}' in {}{}", quote_excerpt(key), what, suggestion(key, known)));
    }
    for (std::size_t i = 0; i < keys_.size(); ++i) {
      if (keys_[i] == key) {
        key_value.fail(fmt::format("duplicate key '{}' in {} (first given at line {})", key, what,
                                   key_nodes_[i].Mark().line + 1));
      }
    }
    keys_.push_back(key);
    key_nodes_.push_back(it->first);
    value_nodes_.push_back(it->second);
  }
}

bool Map::has(std::string_view key) const { return find(key).has_value(); }

std::optional<Value> Map::find(std::string_view key) const {
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (keys_[i] == key) {
      // A key with no value ("position:") is null and marked at the next token: report it at
      // the key, but keep it null so that "expected a number, got nothing" reads true.
      if (!value_nodes_[i].IsDefined() || value_nodes_[i].IsNull())
        return Value(value_nodes_[i], &self_.file(), key_nodes_[i].Mark(), self_.normalisations());
      return self_.sibling(value_nodes_[i]);
    }
  }
  return std::nullopt;
}

Value Map::get(std::string_view key) const {
  if (auto v = find(key)) return *v;
  throw PreconditionError("Map::get", fmt::format("no key '{}' in {}", key, what_));
}

SourceLoc Map::key_loc(std::string_view key) const {
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (keys_[i] == key) return Value(key_nodes_[i], &self_.file()).loc();
  }
  return self_.loc();
}

Value Map::require(std::string_view key) const {
  if (auto v = find(key)) return *v;
  self_.fail(fmt::format("{} needs '{}'", what_, key));
}

namespace {

bool has_merge(const YAML::Node& node) {
  if (node.IsSequence()) {
    for (const auto& item : node) if (has_merge(item)) return true;
  } else if (node.IsMap()) {
    for (const auto& kv : node) {
      if ((kv.first.IsScalar() && kv.first.Scalar() == "<<") || has_merge(kv.second)) return true;
    }
  }
  return false;
}

}  // namespace

YAML::Node with_merges(const YAML::Node& node) {
  // Untouched where there is nothing to merge, so values keep their file:line:column.
  if (!has_merge(node)) return node;
  if (node.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const auto& item : node) out.push_back(with_merges(item));
    return out;
  }
  if (!node.IsMap()) return node;
  const YAML::Node merge = node["<<"];
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : node) {
    if (kv.first.IsScalar() && kv.first.Scalar() == "<<") continue;
    out[kv.first] = with_merges(kv.second);
  }
  if (!merge) return out;
  std::vector<YAML::Node> sources;
  if (merge.IsSequence()) for (const auto& m : merge) sources.push_back(m);
  else sources.push_back(merge);
  for (const YAML::Node& source : sources) {
    if (!source.IsMap()) continue;  // the scene parser reports `<<` itself then
    for (const auto& kv : source) {
      const std::string key = kv.first.as<std::string>();
      if (!out[key]) out[key] = YAML::Clone(kv.second);
    }
  }
  if (merge && !out["<<"]) {
    // a non-mapping merge value stays, so the scene reports the bad key where it is
    bool all_maps = true;
    for (const YAML::Node& source : sources) all_maps = all_maps && source.IsMap();
    if (!all_maps) out["<<"] = merge;
  }
  return out;
}

}  // namespace quatcam::document

#pragma once
// Typed, located access to a yaml-cpp document. Every accessor throws InputError with the
// file:line:column of the offending value and what was expected. yaml-cpp marks count from 0;
// SourceLoc counts from 1.

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "math/quaternion.h"

namespace quatcam::document {

/// A yaml node with the file it came from, and the report that the file's reader keeps of the
/// orientations it normalised (CONVENTIONS; nullptr: not reported). Values taken from a value
/// (items, map entries) share its file and report.
class Value {
 public:
  Value(YAML::Node node, const std::string* file, math::NormalisationReport* normalisations = nullptr)
      : node_(std::move(node)), file_(file), normalisations_(normalisations) {}
  /// A value reported at `where` instead of its own mark: a key without a value ("width:")
  /// is null, and yaml-cpp gives a null the position of the next token, not of the key.
  Value(YAML::Node node, const std::string* file, YAML::Mark where,
        math::NormalisationReport* normalisations = nullptr)
      : node_(std::move(node)), file_(file), where_(where), normalisations_(normalisations) {}

  const YAML::Node& node() const { return node_; }
  SourceLoc loc() const;
  const std::string& file() const { return *file_; }
  /// Where normalisations of this document's orientations are noted (nullptr: nowhere).
  math::NormalisationReport* normalisations() const { return normalisations_; }
  /// A value of the same document (file and report) for `node`, e.g. node()["key"].
  Value sibling(YAML::Node node) const { return Value(std::move(node), file_, normalisations_); }
  /// "a mapping", "a sequence of 3", "'abc'" (a scalar, quoted; at most kQuoteLimit characters
  /// of it, on one line), "nothing (null)" — for messages.
  std::string describe() const;
  [[noreturn]] void fail(const std::string& message) const;

  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool is_null() const { return !node_.IsDefined() || node_.IsNull(); }

  double as_double(std::string_view what) const;  ///< finite number
  int as_int(std::string_view what) const;        ///< integer in int range
  bool as_bool(std::string_view what) const;
  std::string as_string(std::string_view what) const;
  /// A sequence of exactly n finite numbers.
  std::vector<double> as_doubles(std::size_t n, std::string_view what) const;
  Eigen::Vector3d as_vec3(std::string_view what) const;
  std::vector<Value> as_sequence(std::string_view what) const;

 private:
  YAML::Node node_;
  const std::string* file_;
  std::optional<YAML::Mark> where_;
  math::NormalisationReport* normalisations_ = nullptr;
};

/// The most characters of user text that an error message quotes (CONVENTIONS: one line).
inline constexpr std::size_t kQuoteLimit = 40;

/// `text` for quoting in a message: at most kQuoteLimit characters (cut at a UTF-8 character
/// boundary, "…" appended when cut), line breaks and tabs shown as \n, \r, \t, so the message
/// stays one short line whatever the input (an OBJ file given as a scene is 2 MB of lines).
std::string quote_excerpt(std::string_view text);

/// A mapping whose keys are checked against a known set: an unknown key is an error that names
/// it and suggests the nearest known one; a duplicate key is an error too.
class Map {
 public:
  /// Throws InputError unless `value` is a mapping with only `known` keys.
  Map(const Value& value, std::string_view what, std::initializer_list<std::string_view> known);

  bool has(std::string_view key) const;
  /// The value of a present key; PreconditionError when absent (check has() first).
  Value get(std::string_view key) const;
  std::optional<Value> find(std::string_view key) const;
  /// Location of the key itself (for "missing X" messages, the mapping's location).
  SourceLoc key_loc(std::string_view key) const;
  const Value& self() const { return self_; }
  /// Present keys in file order.
  const std::vector<std::string>& keys() const { return keys_; }
  /// Throws unless `key` is present: "<what> needs 'key'".
  Value require(std::string_view key) const;

 private:
  Value self_;
  std::string what_;
  std::vector<std::string> keys_;
  std::vector<YAML::Node> key_nodes_;
  std::vector<YAML::Node> value_nodes_;
};

/// The value as a number > 0: "<what> must be positive, got <x>" at the value otherwise (and
/// the messages of Value::as_double for a non-number).
double positive(const Value& v, std::string_view what);
/// positive() of `key` in `map` (named `key` in messages), or `fallback` when the key is absent.
double positive_or(const Map& map, std::string_view key, double fallback);

/// Parses `text` (YAML, or JSON, which YAML reads) as the document of `file_name`. Throws
/// InputError at the parser's file:line:column: "<problem>: <parser message>" (e.g. problem
/// "malformed YAML/JSON").
YAML::Node load_document(const std::string& text, const std::string& file_name,
                         std::string_view problem);

/// Levenshtein edit distance, for suggestions.
std::size_t edit_distance(std::string_view a, std::string_view b);

/// " (did you mean 'x'?)" for a close match, else " (expected one of: a, b, c)"; a known alias
/// from another tool (fov, rotation, pos, look_at, width under the camera, ...) gets its direct
/// hint instead (the table is in yaml_reader.cpp).
std::string suggestion(std::string_view key, std::initializer_list<std::string_view> known);

/// YAML's merge key, which yaml-cpp does not apply: `<<: *anchor` (or a list of anchors)
/// in a mapping adds the anchored mapping's keys that the mapping does not give itself, so
/// the views of one figure share a camera and lights. Returns `node` with
/// merges applied, recursively; `node` itself when it has none (so its values keep their
/// file:line:column). A non-mapping merge value stays, for the reader to report where it is.
YAML::Node with_merges(const YAML::Node& node);

}  // namespace quatcam::document

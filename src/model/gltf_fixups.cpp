#include "model/gltf_fixups.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "math/quaternion.h"

namespace quatcam::model {
namespace {

using nlohmann::json;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& file, const SourceLoc& loc) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(loc, fmt::format("cannot read '{}'", file.string()));
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::uint32_t le32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return static_cast<std::uint32_t>(b[at]) | static_cast<std::uint32_t>(b[at + 1]) << 8 |
         static_cast<std::uint32_t>(b[at + 2]) << 16 | static_cast<std::uint32_t>(b[at + 3]) << 24;
}

/// RFC 4648 base64 (padding optional, no line breaks expected; whitespace skipped).
std::vector<std::uint8_t> decode_base64(std::string_view text, const SourceLoc& loc, std::string_view what) {
  auto sextet = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+' || c == '-') return 62;
    if (c == '/' || c == '_') return 63;
    return -1;
  };
  std::vector<std::uint8_t> out;
  out.reserve(text.size() * 3 / 4);
  std::uint32_t acc = 0;
  int bits = 0;
  for (char c : text) {
    if (c == '=') break;
    if (std::isspace(static_cast<unsigned char>(c))) continue;
    const int v = sextet(c);
    if (v < 0) throw InputError(loc, fmt::format("{}: invalid base64 character '{}'", what, c));
    acc = (acc << 6) | static_cast<std::uint32_t>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>((acc >> bits) & 0xffu));
    }
  }
  return out;
}

/// The parsed document with its buffers.
struct Document {
  json root;
  std::vector<std::vector<std::uint8_t>> buffers;
};

Document read_document(const std::filesystem::path& file, const SourceLoc& loc) {
  const std::vector<std::uint8_t> bytes = read_bytes(file, loc);
  Document doc;
  std::string json_text;
  std::optional<std::vector<std::uint8_t>> bin_chunk;
  if (lower(file.extension().string()) == ".glb") {
    // GLB: 12-byte header (magic "glTF", version 2, length), then chunks of (length, type, data);
    // the first chunk is JSON, an optional second one BIN (glTF 2.0 §4.4).
    if (bytes.size() < 20 || std::memcmp(bytes.data(), "glTF", 4) != 0) {
      throw InputError(loc, fmt::format("'{}' is not a binary glTF (no 'glTF' header)", file.string()));
    }
    std::size_t at = 12;
    while (at + 8 <= bytes.size()) {
      const std::uint32_t length = le32(bytes, at);
      const std::uint32_t type = le32(bytes, at + 4);
      if (at + 8 + length > bytes.size()) throw InputError(loc, fmt::format("'{}': a GLB chunk runs past the end of the file", file.string()));
      const auto* data = bytes.data() + at + 8;
      if (type == 0x4E4F534Au) json_text.assign(reinterpret_cast<const char*>(data), length);   // "JSON"
      else if (type == 0x004E4942u && !bin_chunk) bin_chunk.emplace(data, data + length);        // "BIN\0"
      at += 8 + length;
    }
    if (json_text.empty()) throw InputError(loc, fmt::format("'{}': no JSON chunk", file.string()));
  } else {
    json_text.assign(bytes.begin(), bytes.end());
  }
  try {
    doc.root = json::parse(json_text);
  } catch (const json::exception& e) {
    throw InputError(loc, fmt::format("'{}': malformed glTF JSON: {}", file.string(), e.what()));
  }
  if (!doc.root.is_object()) throw InputError(loc, fmt::format("'{}': glTF JSON is not an object", file.string()));
  if (doc.root.contains("buffers")) {
    for (const json& buffer : doc.root.at("buffers")) {
      if (!buffer.contains("uri")) {
        if (!bin_chunk) throw InputError(loc, fmt::format("'{}': a buffer without uri outside a .glb", file.string()));
        doc.buffers.push_back(*bin_chunk);
        continue;
      }
      const std::string uri = buffer.at("uri").get<std::string>();
      if (uri.rfind("data:", 0) == 0) {
        const std::size_t comma = uri.find(',');
        if (comma == std::string::npos || uri.substr(0, comma).find(";base64") == std::string::npos) {
          throw InputError(loc, fmt::format("'{}': a data: URI buffer that is not base64", file.string()));
        }
        doc.buffers.push_back(decode_base64(std::string_view(uri).substr(comma + 1), loc, file.string()));
      } else {
        doc.buffers.push_back(read_bytes(file.parent_path() / uri, loc));
      }
    }
  }
  return doc;
}

/// Reads accessor `index` as `count` elements of `components` doubles each (row after row).
/// Floats as stored; normalised integers mapped as glTF 2.0 §3.11 prescribes (c / 127 with -1
/// the least for int8, c / 255, c / 32767, c / 65535) when `allow_normalized`.
std::vector<double> read_accessor(const Document& doc, std::size_t index, int components,
                                  bool allow_normalized, const SourceLoc& loc, const std::string& what) {
  const json& accessors = doc.root.at("accessors");
  if (index >= accessors.size()) throw InputError(loc, fmt::format("{}: accessor {} does not exist", what, index));
  const json& a = accessors.at(index);
  if (a.contains("sparse")) throw InputError(loc, fmt::format("{}: accessor {} is sparse, which quatcam does not read", what, index));
  const std::string type = a.at("type").get<std::string>();
  const std::map<std::string, int> widths{{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}};
  if (!widths.contains(type) || widths.at(type) != components) {
    throw InputError(loc, fmt::format("{}: accessor {} has type {}, expected {} components", what, index, type, components));
  }
  const int component_type = a.at("componentType").get<int>();
  int size = 0;
  switch (component_type) {
    case 5126: size = 4; break;              // float
    case 5120: case 5121: size = 1; break;   // (u)int8
    case 5122: case 5123: size = 2; break;   // (u)int16
    default: throw InputError(loc, fmt::format("{}: accessor {} has component type {}, expected float or normalised 8/16-bit", what, index, component_type));
  }
  if (component_type != 5126 && !(allow_normalized && a.value("normalized", false))) {
    throw InputError(loc, fmt::format("{}: accessor {} is not float (componentType {})", what, index, component_type));
  }
  const std::size_t count = a.at("count").get<std::size_t>();
  std::vector<double> out(count * static_cast<std::size_t>(components), 0.0);
  if (!a.contains("bufferView")) return out;  // all zeros (glTF 2.0 §3.6.2.3)
  const json& view = doc.root.at("bufferViews").at(a.at("bufferView").get<std::size_t>());
  const std::size_t buffer = view.at("buffer").get<std::size_t>();
  if (buffer >= doc.buffers.size()) throw InputError(loc, fmt::format("{}: buffer {} does not exist", what, buffer));
  const std::vector<std::uint8_t>& bytes = doc.buffers[buffer];
  const std::size_t element = static_cast<std::size_t>(size * components);
  const std::size_t stride = view.value("byteStride", element);
  const std::size_t start = view.value("byteOffset", std::size_t{0}) + a.value("byteOffset", std::size_t{0});
  const std::size_t view_end = view.value("byteOffset", std::size_t{0}) + view.at("byteLength").get<std::size_t>();
  if (count > 0 && (start + (count - 1) * stride + element > view_end || view_end > bytes.size())) {
    throw InputError(loc, fmt::format("{}: accessor {} reads past its buffer view or buffer", what, index));
  }
  for (std::size_t i = 0; i < count; ++i) {
    for (int c = 0; c < components; ++c) {
      const std::uint8_t* p = bytes.data() + start + i * stride + static_cast<std::size_t>(c * size);
      double v = 0.0;
      switch (component_type) {
        case 5126: { float f; std::memcpy(&f, p, 4); v = f; break; }
        case 5120: { std::int8_t x; std::memcpy(&x, p, 1); v = std::max(x / 127.0, -1.0); break; }
        case 5121: v = *p / 255.0; break;
        case 5122: { std::int16_t x; std::memcpy(&x, p, 2); v = std::max(x / 32767.0, -1.0); break; }
        case 5123: { std::uint16_t x; std::memcpy(&x, p, 2); v = x / 65535.0; break; }
        default: break;
      }
      out[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] = v;
    }
  }
  return out;
}

/// gltf node index -> Model::nodes index, by the side-by-side walk described in the header.
std::vector<std::size_t> match_nodes(const json& root, const Model& model) {
  const json nodes = root.value("nodes", json::array());
  const std::size_t n = nodes.size();
  std::vector<std::optional<std::size_t>> match(n);
  std::vector<std::vector<std::size_t>> model_children(model.nodes.size());
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (model.nodes[i].parent) model_children[*model.nodes[i].parent].push_back(i);
  }
  auto gltf_name = [&](std::size_t g) {
    const std::string name = nodes.at(g).value("name", std::string());
    return name.empty() ? fmt::format("nodes[{}]", g) : name;
  };
  auto walk = [&](std::size_t g, std::size_t m, auto&& self) -> void {
    if (g >= n || match[g] || model.nodes[m].name != gltf_name(g)) return;
    match[g] = m;
    const json children = nodes.at(g).value("children", json::array());
    const auto& mc = model_children[m];
    for (std::size_t k = 0; k < children.size() && k < mc.size(); ++k) self(children.at(k).get<std::size_t>(), mc[k], self);
  };
  std::vector<std::size_t> roots;
  if (root.contains("scenes") && !root.at("scenes").empty()) {
    const std::size_t scene = root.value("scene", std::size_t{0});
    for (const json& r : root.at("scenes").at(scene).value("nodes", json::array())) roots.push_back(r.get<std::size_t>());
  }
  if (!model.nodes.empty()) {
    if (roots.size() == 1) {
      walk(roots[0], 0, walk);
    } else {
      const auto& mc = model_children[0];
      for (std::size_t k = 0; k < roots.size() && k < mc.size(); ++k) walk(roots[k], mc[k], walk);
    }
  }
  std::vector<std::size_t> out(n, 0);
  for (std::size_t g = 0; g < n; ++g) {
    if (match[g]) {
      out[g] = *match[g];
      continue;
    }
    // Fallback: the unique model node of the same name (an unused node, or a tree assimp changed).
    const std::string name = gltf_name(g);
    std::optional<std::size_t> found;
    bool unique = true;
    for (std::size_t m = 0; m < model.nodes.size(); ++m) {
      if (model.nodes[m].name == name) {
        unique = unique && !found;
        found = m;
      }
    }
    out[g] = found && unique ? *found : model.nodes.size();  // size(): no match, reported when used
  }
  return out;
}

anim::KeyInterpolation interpolation_named(const std::string& s, const SourceLoc& loc, const std::string& what) {
  if (s == "LINEAR") return anim::KeyInterpolation::linear;
  if (s == "STEP") return anim::KeyInterpolation::step;
  if (s == "CUBICSPLINE") return anim::KeyInterpolation::cubic_spline;
  throw InputError(loc, fmt::format("{}: unknown sampler interpolation '{}' (glTF has LINEAR, STEP, CUBICSPLINE)", what, s));
}

template <typename T, typename Make>
anim::KeyChannel<T> make_channel(anim::KeyInterpolation mode, std::vector<double> times, const std::vector<double>& flat,
                           int components, Make&& make, const SourceLoc& loc, const std::string& what) {
  anim::KeyChannel<T> channel;
  channel.interpolation = mode;
  const std::size_t per_key = mode == anim::KeyInterpolation::cubic_spline ? 3 : 1;
  const std::size_t c = static_cast<std::size_t>(components);
  if (flat.size() != times.size() * per_key * c) {
    throw InputError(loc, fmt::format("{}: {} output values for {} keys (expected {} per key)", what,
                                      flat.size() / c, times.size(), per_key));
  }
  if (times.empty()) throw InputError(loc, fmt::format("{}: a sampler without keys", what));
  for (std::size_t k = 1; k < times.size(); ++k) {
    if (!(times[k] > times[k - 1])) throw InputError(loc, fmt::format("{}: key times must increase strictly (key {} at {} s after {} s)", what, k, times[k], times[k - 1]));
  }
  for (std::size_t k = 0; k < times.size(); ++k) {
    const double* base = flat.data() + k * per_key * c;
    if (per_key == 3) {
      // CUBICSPLINE stores per key: in-tangent a_k, value v_k, out-tangent b_k.
      channel.in_tangents.push_back(make(base, false));
      channel.values.push_back(make(base + c, true));
      channel.out_tangents.push_back(make(base + 2 * c, false));
    } else {
      channel.values.push_back(make(base, true));
    }
  }
  channel.times_s = std::move(times);
  return channel;
}

std::string describe(const Eigen::Vector3d& v) { return fmt::format("[{:.6g}, {:.6g}, {:.6g}]", v.x(), v.y(), v.z()); }

/// What the steps of apply_gltf_fixups share: the document, assimp's model as imported, and the
/// glTF node -> Model::nodes matching.
struct Fixup {
  const Document& doc;
  const Model& model;
  const SourceLoc& loc;
  std::string file;
  std::vector<std::size_t> node_of;  ///< match_nodes' result

  /// The model node of glTF node g; InputError when the matching found none.
  std::size_t model_node(std::size_t g, const std::string& what) const {
    if (g >= node_of.size() || node_of[g] >= model.nodes.size()) {
      throw InputError(loc, fmt::format("'{}': {} names glTF node {}, which matches no node of assimp's hierarchy", file, what, g));
    }
    return node_of[g];
  }
};

/// Rest transforms model_from_node (Model::nodes order), for reporting where assimp put the cameras.
std::vector<Eigen::Affine3d> rest_model_from_nodes(const Model& model) {
  std::vector<Eigen::Affine3d> model_from_node(model.nodes.size());
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    const ModelNode& node = model.nodes[i];
    model_from_node[i] = node.parent ? model_from_node[*node.parent] * node.parent_from_node : node.parent_from_node;
  }
  return model_from_node;
}

/// Reads channel `ch` of animation `a` (its sampler's mode, times and values) into the node's
/// entry of by_node and extends the animation's duration to the node's last key.
void read_channel(const Fixup& fx, const json& ch, const json& samplers, std::size_t a,
                  ModelAnimation& animation, std::map<std::size_t, NodeChannel>& by_node) {
  const json& target = ch.at("target");
  const std::string path = target.at("path").get<std::string>();
  if (path == "weights") {
    ++animation.morph_channels;
    return;
  }
  if (!target.contains("node")) return;  // glTF 2.0 §3.11: ignore a channel without node
  const std::size_t g = target.at("node").get<std::size_t>();
  const std::string what = fmt::format("'{}': animation {} channel of node {} ({})", fx.file, a, g, path);
  const std::size_t node = fx.model_node(g, what);
  const json& sampler = samplers.at(ch.at("sampler").get<std::size_t>());
  const anim::KeyInterpolation mode = interpolation_named(sampler.value("interpolation", std::string("LINEAR")), fx.loc, what);
  std::vector<double> times = read_accessor(fx.doc, sampler.at("input").get<std::size_t>(), 1, false, fx.loc, what);
  NodeChannel& channel = by_node[node];
  channel.node = node;
  auto vec3 = [](const double* p, bool) { return Eigen::Vector3d(p[0], p[1], p[2]); };
  if (path == "translation" || path == "scale") {
    const std::vector<double> flat = read_accessor(fx.doc, sampler.at("output").get<std::size_t>(), 3, false, fx.loc, what);
    auto keys = make_channel<Eigen::Vector3d>(mode, std::move(times), flat, 3, vec3, fx.loc, what);
    (path == "translation" ? channel.translation : channel.scale) = std::move(keys);
  } else if (path == "rotation") {
    const std::vector<double> flat = read_accessor(fx.doc, sampler.at("output").get<std::size_t>(), 4, true, fx.loc, what);
    auto quat = [&](const double* p, bool is_value) {
      // glTF stores x, y, z, w.
      const Eigen::Quaterniond q = math::from_xyzw(p[0], p[1], p[2], p[3]);
      return is_value ? math::normalized_within(q, kModelUnitTolerance, SourceLoc{fx.file, 0, 0}) : q;
    };
    channel.rotation = make_channel<Eigen::Quaterniond>(mode, std::move(times), flat, 4, quat, fx.loc, what);
  } else {
    throw InputError(fx.loc, fmt::format("{}: unknown channel path '{}'", what, path));
  }
  for (double t : channel.rotation ? channel.rotation->times_s : std::vector<double>{}) animation.duration_s = std::max(animation.duration_s, t);
  for (double t : channel.translation ? channel.translation->times_s : std::vector<double>{}) animation.duration_s = std::max(animation.duration_s, t);
  for (double t : channel.scale ? channel.scale->times_s : std::vector<double>{}) animation.duration_s = std::max(animation.duration_s, t);
}

/// What assimp made of the animation's channels: every mode became linear, tangents dropped.
/// One correction per property that is not linear.
void note_assimp_modes(const ModelAnimation& animation, Model& model) {
  for (const NodeChannel& c : animation.channels) {
    auto note = [&](const auto& keys, std::string_view property) {
      if (!keys || keys->interpolation == anim::KeyInterpolation::linear) return;
      model.corrections.push_back({fmt::format("animation '{}' node '{}' {}", animation.name, model.nodes[c.node].name, property),
                                   "LINEAR, values only",
                                   keys->interpolation == anim::KeyInterpolation::step
                                       ? std::string("STEP")
                                       : fmt::format("CUBICSPLINE with {} in/out tangent pairs", keys->times_s.size())});
    };
    note(c.translation, "translation");
    note(c.rotation, "rotation");
    note(c.scale, "scale");
  }
}

/// The animations of the file, in its order (assimp's order too), with their corrections
/// recorded in model.corrections.
std::vector<ModelAnimation> read_animations(const Fixup& fx, Model& model) {
  std::vector<ModelAnimation> animations;
  const json gltf_animations = fx.doc.root.value("animations", json::array());
  for (std::size_t a = 0; a < gltf_animations.size(); ++a) {
    const json& ga = gltf_animations.at(a);
    ModelAnimation animation;
    animation.name = ga.value("name", std::string());
    const json samplers = ga.value("samplers", json::array());
    std::map<std::size_t, NodeChannel> by_node;
    for (const json& ch : ga.value("channels", json::array())) read_channel(fx, ch, samplers, a, animation, by_node);
    for (auto& [node, channel] : by_node) animation.channels.push_back(std::move(channel));
    note_assimp_modes(animation, model);
    animations.push_back(std::move(animation));
  }
  return animations;
}

/// glTF camera gc (index c) as used by glTF node g. glTF cameras look along the node's -Z with
/// +Y up: node_from_camera is the identity.
ModelCamera read_camera(const Fixup& fx, const json& gc, std::size_t c, std::size_t g) {
  ModelCamera camera;
  camera.node = fx.model_node(g, fmt::format("camera {}", c));
  camera.node_name = fx.model.nodes[camera.node].name;
  camera.name = gc.value("name", std::string());
  if (camera.name.empty()) camera.name = camera.node_name;
  const std::string type = gc.value("type", std::string("perspective"));
  if (type == "orthographic") {
    camera.orthographic = true;
    const json& o = gc.at("orthographic");
    camera.near_m = o.value("znear", 0.0);
    camera.far_m = o.value("zfar", 0.0);
  } else {
    const json& p = gc.at("perspective");
    camera.fov_y_rad = p.at("yfov").get<double>();
    camera.aspect = p.value("aspectRatio", 0.0);
    camera.near_m = p.at("znear").get<double>();
    if (p.contains("zfar")) camera.far_m = p.at("zfar").get<double>();
  }
  return camera;
}

/// Records in model.corrections where assimp's camera of the same node (model.cameras as
/// imported) differs from `camera`, the file's.
void note_assimp_camera(const ModelCamera& camera, const std::vector<Eigen::Affine3d>& model_from_node, Model& model) {
  for (const ModelCamera& assimp : model.cameras) {
    if (assimp.node != camera.node) continue;
    const std::string label = fmt::format("camera '{}'", camera.name);
    if (assimp.name != camera.name) model.corrections.push_back({label + " name", assimp.name, camera.name});
    if (!camera.orthographic && std::abs(assimp.fov_y_rad - camera.fov_y_rad) > 1e-6) {
      model.corrections.push_back({label + " fov_y_deg", fmt::format("{:.6g}", assimp.fov_y_rad * 180.0 / M_PI),
                                   fmt::format("{:.6g}", camera.fov_y_rad * 180.0 / M_PI)});
    }
    const Eigen::Vector3d at_assimp = (model_from_node[camera.node] * assimp.node_from_camera).translation();
    const Eigen::Vector3d at_file = model_from_node[camera.node].translation();
    if ((at_assimp - at_file).norm() > 1e-9) {
      model.corrections.push_back({label + " position in the model (rest)", describe(at_assimp), describe(at_file)});
    }
    if (camera.far_m.value_or(-1.0) != assimp.far_m.value_or(-1.0) && !camera.far_m) {
      model.corrections.push_back({label + " far", fmt::format("{:.6g}", assimp.far_m.value_or(0.0)), "none (infinite projection)"});
    }
  }
}

/// The cameras of the file: one per node that names one, ordered by the glTF camera index
/// (assimp's order: it imports the file's cameras array), then by node; their corrections
/// recorded in model.corrections.
std::vector<ModelCamera> read_cameras(const Fixup& fx, Model& model) {
  const std::vector<Eigen::Affine3d> model_from_node = rest_model_from_nodes(model);
  std::vector<ModelCamera> cameras;
  const json gltf_cameras = fx.doc.root.value("cameras", json::array());
  const json gltf_nodes = fx.doc.root.value("nodes", json::array());
  std::vector<std::pair<std::size_t, std::size_t>> uses;  // (camera, node)
  for (std::size_t g = 0; g < gltf_nodes.size(); ++g) {
    if (gltf_nodes.at(g).contains("camera")) uses.emplace_back(gltf_nodes.at(g).at("camera").get<std::size_t>(), g);
  }
  std::sort(uses.begin(), uses.end());
  for (const auto& [c, g] : uses) {
    if (c >= gltf_cameras.size()) throw InputError(fx.loc, fmt::format("'{}': node {} names camera {}, which does not exist", fx.file, g, c));
    ModelCamera camera = read_camera(fx, gltf_cameras.at(c), c, g);
    note_assimp_camera(camera, model_from_node, model);
    cameras.push_back(std::move(camera));
  }
  return cameras;
}

/// The KHR_lights_punctual lights of the file, one per node that names one, in node order, at
/// their node (position 0, shining along the node's -Z); assimp 5.2.5 names each light after its
/// node and drops its range, so the names and ranges that differ are recorded in
/// model.corrections. Throws InputError for a light the extension's schema forbids.
std::vector<ModelLight> read_lights(const Fixup& fx, Model& model) {
  std::vector<ModelLight> lights;
  const json& root = fx.doc.root;
  const json none = json::object();
  const json& ext = root.contains("extensions") ? root.at("extensions") : none;
  if (!ext.contains("KHR_lights_punctual")) return lights;
  const json gltf_lights = ext.at("KHR_lights_punctual").value("lights", json::array());
  const json gltf_nodes = root.value("nodes", json::array());
  for (std::size_t g = 0; g < gltf_nodes.size(); ++g) {
    const json& node = gltf_nodes.at(g);
    if (!node.contains("extensions") || !node.at("extensions").contains("KHR_lights_punctual")) continue;
    const std::size_t k = node.at("extensions").at("KHR_lights_punctual").at("light").get<std::size_t>();
    const auto bad = [&](const std::string& what) {
      return InputError(fx.loc, fmt::format("'{}': KHR_lights_punctual light {} {}", fx.file, k, what));
    };
    if (k >= gltf_lights.size()) throw bad(fmt::format("(named by node {}) does not exist", g));
    const json& gl = gltf_lights.at(k);
    ModelLight out;
    out.node = fx.model_node(g, fmt::format("KHR_lights_punctual light {}", k));
    out.name = gl.value("name", std::string());
    if (out.name.empty()) out.name = fx.model.nodes[out.node].name;
    render::Light& light = out.light;
    const std::string type = gl.at("type").get<std::string>();
    if (type == "directional") {
      light.type = render::Light::Type::directional;
    } else if (type == "point") {
      light.type = render::Light::Type::point;
    } else if (type == "spot") {
      light.type = render::Light::Type::spot;
      const json spot = gl.value("spot", json::object());
      const double inner = spot.value("innerConeAngle", 0.0);
      const double outer = spot.value("outerConeAngle", M_PI / 4.0);
      if (!(inner >= 0.0 && inner < outer && outer <= M_PI / 2.0)) {
        throw bad(fmt::format("has cones inner {} and outer {} rad; expected 0 <= inner < outer <= pi/2", inner, outer));
      }
      light.inner_cone_rad = static_cast<float>(inner);
      light.outer_cone_rad = static_cast<float>(outer);
    } else {
      throw bad(fmt::format("has type '{}'; expected directional, point or spot", type));
    }
    light.position_world = Eigen::Vector3d::Zero();
    light.direction_world = Eigen::Vector3d(0.0, 0.0, -1.0);
    const std::vector<float> color = gl.value("color", std::vector<float>{1.0f, 1.0f, 1.0f});
    if (color.size() != 3) throw bad("has a colour without 3 components");
    light.color = Eigen::Vector3f(color[0], color[1], color[2]);
    light.intensity = gl.value("intensity", 1.0f);
    if (!(light.intensity >= 0.0f) || !(light.color.minCoeff() >= 0.0f)) throw bad("has a negative colour or intensity");
    if (gl.contains("range") && light.type != render::Light::Type::directional) {
      light.range_m = gl.at("range").get<float>();
      if (!(light.range_m > 0.0f)) throw bad(fmt::format("has range {}; expected more than 0", light.range_m));
    }
    for (const ModelLight& assimp : model.lights) {
      if (assimp.node != out.node) continue;
      const std::string label = fmt::format("light '{}'", out.name);
      if (assimp.name != out.name) model.corrections.push_back({label + " name", assimp.name, out.name});
      if (assimp.light.range_m != light.range_m) {
        model.corrections.push_back({label + " range", assimp.light.range_m > 0.0f ? fmt::format("{:.6g}", assimp.light.range_m) : "none",
                                     light.range_m > 0.0f ? fmt::format("{:.6g}", light.range_m) : "none"});
      }
    }
    lights.push_back(std::move(out));
  }
  return lights;
}

}  // namespace

bool is_gltf_file(const std::filesystem::path& file) {
  const std::string ext = lower(file.extension().string());
  return ext == ".gltf" || ext == ".glb";
}

void apply_gltf_fixups(Model& model, const SourceLoc& loc) {
  const Document doc = read_document(model.file, loc);
  const std::string file = model.file.string();
  try {
    const Fixup fx{doc, model, loc, file, match_nodes(doc.root, model)};
    model.animations = read_animations(fx, model);
    model.cameras = read_cameras(fx, model);
    model.lights = read_lights(fx, model);
  } catch (const json::exception& e) {
    throw InputError(loc, fmt::format("'{}': glTF structure not as the specification requires: {}", file, e.what()));
  }
}

}  // namespace quatcam::model

#include "scene/detail/ground_truth_keys.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <span>


namespace quatcam::scene {

namespace {
constexpr std::array<std::string_view, 6> kOutputNames = {"color", "depth", "normal", "instance", "class", "flow"};
/// The largest id a 16-bit PNG holds.
constexpr int kMaxId = 65535;
}  // namespace

std::string_view output_name(Output output) { return kOutputNames[static_cast<std::size_t>(output)]; }

std::vector<Output> parse_outputs(std::string_view list, const SourceLoc& loc) {
  std::set<std::size_t> seen;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view name = list.substr(start, comma - start);
    const auto it = std::find(kOutputNames.begin(), kOutputNames.end(), name);
    if (it == kOutputNames.end()) {
      throw InputError(loc, fmt::format("unknown output '{}'; expected a comma-separated list of color, depth, normal, "
                                        "instance, class, flow",
                                        name));
    }
    if (!seen.insert(static_cast<std::size_t>(it - kOutputNames.begin())).second) {
      throw InputError(loc, fmt::format("output '{}' is listed twice", name));
    }
    start = comma + 1;
  }
  std::vector<Output> out;
  for (std::size_t k : seen) out.push_back(static_cast<Output>(k));
  return out;
}

bool GroundTruthSettings::has(Output output) const {
  return std::find(outputs.begin(), outputs.end(), output) != outputs.end();
}

bool GroundTruthSettings::any() const {
  return objects || std::any_of(outputs.begin(), outputs.end(), [](Output o) { return o != Output::color; });
}

namespace detail {
namespace {

std::string choices(std::span<const std::string_view> names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + std::string(names[i]);
  return out;
}

/// The index of `value`'s string among `names`, or an error naming them.
std::size_t one_of(const document::Value& value, std::string_view what, std::span<const std::string_view> names) {
  const std::string name = value.as_string(what);
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return i;
  value.fail(fmt::format("unknown {} '{}'; expected {}", what, document::quote_excerpt(name), choices(names)));
}

}  // namespace

void parse_ground_truth_render(const document::Map& map, GroundTruthSettings& out) {
  bool instance_given = false;
  if (auto v = map.find("outputs")) {
    out.outputs_loc = v->loc();
    std::set<std::size_t> seen;
    for (const document::Value& item : v->as_sequence("outputs")) {
      const std::size_t k = one_of(item, "output", kOutputNames);
      if (!seen.insert(k).second) item.fail(fmt::format("output '{}' is listed twice", kOutputNames[k]));
    }
    if (seen.empty()) v->fail("outputs is empty; expected a list of color, depth, normal, instance, class, flow");
    out.outputs.clear();
    for (std::size_t k : seen) out.outputs.push_back(static_cast<Output>(k));
    instance_given = seen.contains(static_cast<std::size_t>(Output::instance));
  }
  out.objects = instance_given;
  if (auto v = map.find("depth_scale")) {
    out.depth_scale = document::positive(*v, "depth_scale");
    out.depth_scale_given = true;
  }
  if (auto v = map.find("ground_truth")) {
    const document::Map gt(*v, "ground_truth", {"depth", "normals", "float_files", "exr_compression", "flow", "objects"});
    if (auto d = gt.find("depth")) out.depth_ray = one_of(*d, "depth kind", std::array<std::string_view, 2>{"z", "ray"}) == 1;
    if (auto n = gt.find("normals")) {
      out.world_normals = one_of(*n, "normals frame", std::array<std::string_view, 2>{"camera", "world"}) == 1;
    }
    if (auto f = gt.find("float_files")) {
      out.exr = out.npy = false;
      for (const document::Value& item : f->as_sequence("float_files")) {
        const std::size_t k = one_of(item, "float file format", std::array<std::string_view, 2>{"exr", "npy"});
        (k == 0 ? out.exr : out.npy) = true;
      }
    }
    if (auto c = gt.find("exr_compression")) {
      out.exr_uncompressed = one_of(*c, "exr compression", std::array<std::string_view, 2>{"zip", "none"}) == 1;
    }
    if (auto f = gt.find("flow")) {
      const std::size_t k = one_of(*f, "flow direction", std::array<std::string_view, 3>{"forward", "backward", "both"});
      out.flow_forward = k != 1;
      out.flow_backward = k != 0;
    }
    if (auto o = gt.find("objects")) out.objects = o->as_bool("objects");
  }
}

ObjectGroundTruth parse_object_ground_truth(const document::Map& map, bool is_model) {
  ObjectGroundTruth out;
  if (auto v = map.find("id")) {
    const int id = v->as_int("id");
    if (id < 1 || id > kMaxId) v->fail(fmt::format("id must be within 1…{} (a 16-bit PNG holds it; 0 is the background), got {}", kMaxId, id));
    out.id = id;
    out.id_loc = v->loc();
  }
  if (auto v = map.find("class")) {
    out.class_name = v->as_string("class");
    if (out.class_name->empty()) v->fail("class is empty; expected a class name");
  }
  if (auto v = map.find("ground_truth")) out.included = v->as_bool("ground_truth");
  if (auto v = map.find("instances")) {
    out.split = static_cast<InstanceSplit>(
        one_of(*v, "instances split", std::array<std::string_view, 3>{"per_object", "per_node", "per_mesh"}));
    if (!is_model && out.split != InstanceSplit::per_object) v->fail("instances: per_node and per_mesh split a model; this object has none");
  }
  return out;
}

namespace {

bool included(const ObjectSpec& object) {
  if (object.ground_truth.included) return *object.ground_truth.included;
  return !std::holds_alternative<diagram::DiagramSource>(object.source);  // diagram helpers: colour only
}

}  // namespace

void assign_instances(Scene& scene) {
  scene.instances.clear();
  scene.classes.clear();
  std::set<int> used;
  int next_id = 1;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const ObjectSpec& object = scene.objects[i];
    if (!included(object)) continue;
    const std::string class_name = object.ground_truth.class_name.value_or(object.name);
    auto c = std::find(scene.classes.begin(), scene.classes.end(), class_name);
    if (c == scene.classes.end()) c = scene.classes.insert(scene.classes.end(), class_name);
    const int class_id = static_cast<int>(c - scene.classes.begin()) + 1;
    std::vector<Instance> parts;
    const auto* path = std::get_if<std::filesystem::path>(&object.source);
    if (path && object.ground_truth.split != InstanceSplit::per_object) {
      const model::Model& model = *scene.models.at(*path);
      std::vector<std::size_t> nodes;
      for (std::size_t p = 0; p < model.parts.size(); ++p) {
        const model::ModelPart& part = model.parts[p];
        Instance inst;
        inst.object = i;
        inst.node = part.node;
        inst.node_name = model.nodes[part.node].name;
        if (object.ground_truth.split == InstanceSplit::per_mesh) {
          inst.part = p;
          inst.mesh_name = part.mesh ? part.mesh->name : std::string();
          parts.push_back(inst);
        } else if (std::find(nodes.begin(), nodes.end(), part.node) == nodes.end()) {
          nodes.push_back(part.node);
          parts.push_back(inst);
        }
      }
    } else {
      parts.push_back(Instance{0, i, std::nullopt, std::nullopt, {}, {}, 0});
    }
    int id = object.ground_truth.id.value_or(next_id);
    for (Instance& inst : parts) {
      if (id > kMaxId || !used.insert(id).second) {
        throw InputError(object.ground_truth.id ? object.ground_truth.id_loc : object.loc,
                         fmt::format("object '{}' would take instance id {}, which {}; expected ids that are unique and "
                                     "at most {} (give `id:` to place them)",
                                     object.name, id, id > kMaxId ? "is too large" : "another instance has", kMaxId));
      }
      inst.id = id++;
      inst.class_id = class_id;
      scene.instances.push_back(inst);
    }
    next_id = id;
  }
  std::stable_sort(scene.instances.begin(), scene.instances.end(), [](const Instance& a, const Instance& b) { return a.id < b.id; });
}

std::optional<std::size_t> instance_of(const Scene& scene, std::size_t object, std::size_t part) {
  for (std::size_t k = 0; k < scene.instances.size(); ++k) {
    const Instance& inst = scene.instances[k];
    if (inst.object != object) continue;
    if (inst.part) {
      if (*inst.part == part) return k;
    } else if (inst.node) {
      const model::Model& model = *scene.models.at(std::get<std::filesystem::path>(scene.objects[object].source));
      if (model.parts[part].node == *inst.node) return k;
    } else {
      return k;
    }
  }
  return std::nullopt;
}

}  // namespace detail
}  // namespace quatcam::scene

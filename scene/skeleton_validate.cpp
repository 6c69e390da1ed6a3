// The skeleton's cross-field checks (docs/scene-format.md "Skeleton"), located at the field
// each problem is about.

#include <algorithm>
#include <cctype>
#include <set>

#include "morphox/load.h"
#include "scene/scene_validate.h"
#include "scene/skeleton.h"

namespace morphox {
namespace {

class SkeletonChecker {
 public:
  SkeletonChecker(const Scene& scene, const UnparsedPaths& unparsed)
      : scene_(scene), unparsed_(unparsed) {}
  bool parsed(const std::string& path) const { return !unparsed_.contains(path); }
  bool given(const std::string& path) const { return scene_.locations.contains(path); }
  void error(const std::string& path, std::string message) {
    errors_.push_back({scene_.file, location_of(scene_, path), std::move(message), path});
  }
  std::vector<Diagnostic> take() { return std::move(errors_); }

 private:
  const Scene& scene_;
  const UnparsedPaths& unparsed_;
  std::vector<Diagnostic> errors_;
};

bool is_word(const std::string& name) {
  auto word_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  return !name.empty() && !std::isdigit(static_cast<unsigned char>(name.front())) &&
         std::all_of(name.begin(), name.end(), word_char);
}

// Names, parents (known, no cycle) and lengths; returns whether the hierarchy is sound.
bool check_bones(const Skeleton& skeleton, SkeletonChecker& c) {
  bool sound = true;
  std::set<std::string> names;
  for (std::size_t i = 0; i < skeleton.bones.size(); ++i) {
    const Bone& bone = skeleton.bones[i];
    const std::string path = "skeleton.bones[" + std::to_string(i) + "]";
    if (!c.parsed(path + ".name") || !c.parsed(path)) {
      sound = false;
      continue;
    }
    if (!is_word(bone.name)) {
      c.error(path + ".name", path + ".name: '" + bone.name +
                                  "' is not a name: bone names are letters, digits and '_', not "
                                  "starting with a digit");
      sound = false;
    } else if (!names.insert(bone.name).second) {
      c.error(path + ".name", path + ".name: a bone named '" + bone.name + "' is already given");
      sound = false;
    }
    if (c.parsed(path + ".head") && c.parsed(path + ".tail") && bone.head == bone.tail) {
      c.error(path + ".tail", path + ".tail: the bone has zero length (its tail is its head)");
    }
  }
  for (std::size_t i = 0; i < skeleton.bones.size(); ++i) {
    const Bone& bone = skeleton.bones[i];
    const std::string path = "skeleton.bones[" + std::to_string(i) + "].parent";
    if (bone.parent.empty() || !c.parsed(path)) continue;
    if (!names.contains(bone.parent)) {
      c.error(path, path + ": no bone named '" + bone.parent + "'");
      sound = false;
    } else if (bone.parent == bone.name) {
      c.error(path, path + ": a bone cannot be its own parent");
      sound = false;
    }
  }
  if (!sound) return false;
  // A cycle: the bones left once every root and its descendants are placed.
  const std::size_t n = skeleton.bones.size();
  std::vector<bool> placed(n, false);
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (placed[i]) continue;
      const std::string& p = skeleton.bones[i].parent;
      const bool parent_placed =
          p.empty() ||
          std::any_of(skeleton.bones.begin(), skeleton.bones.end(), [&](const Bone& b) {
            return b.name == p && placed[std::size_t(&b - skeleton.bones.data())];
          });
      if (parent_placed) placed[i] = progress = true;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (placed[i]) continue;
    const std::string path = "skeleton.bones[" + std::to_string(i) + "].parent";
    c.error(path,
            path + ": the bones' parents form a cycle through '" + skeleton.bones[i].name + "'");
    return false;
  }
  return true;
}

int bone_at(const Skeleton& skeleton, const std::string& name) {
  for (std::size_t b = 0; b < skeleton.bones.size(); ++b) {
    if (skeleton.bones[b].name == name) return int(b);
  }
  return -1;
}

// Each chain: a unique name, two known bones, the second the first's child.
void check_ik(const Skeleton& skeleton, SkeletonChecker& c) {
  std::set<std::string> names;
  for (std::size_t i = 0; i < skeleton.ik.size(); ++i) {
    const IkChain& chain = skeleton.ik[i];
    const std::string path = "skeleton.ik[" + std::to_string(i) + "]";
    if (!c.parsed(path) || !c.parsed(path + ".name") || !c.parsed(path + ".bones")) continue;
    if (!names.insert(chain.name).second) {
      c.error(path + ".name",
              path + ".name: an IK constraint named '" + chain.name + "' is already given");
    }
    const int a = bone_at(skeleton, chain.bones[0]);
    const int b = bone_at(skeleton, chain.bones[1]);
    for (int k = 0; k < 2; ++k) {
      if ((k == 0 ? a : b) < 0) {
        c.error(path + ".bones", path + ".bones: no bone named '" + chain.bones[k] + "'");
      }
    }
    if (a >= 0 && b >= 0 && skeleton.bones[b].parent != chain.bones[0]) {
      c.error(path + ".bones", path + ".bones: an IK chain is a bone and its child, but '" +
                                   chain.bones[1] + "' is not a child of '" + chain.bones[0] + "'");
    }
  }
}

void check_keys(const Skeleton& skeleton, SkeletonChecker& c) {
  std::optional<int> previous;
  for (std::size_t k = 0; k < skeleton.keys.size(); ++k) {
    const SkeletonKey& key = skeleton.keys[k];
    const std::string path = "skeleton.keys[" + std::to_string(k) + "]";
    if (c.parsed(path) && c.parsed(path + ".frame")) {
      if (previous && key.frame <= *previous) {
        c.error(path + ".frame", path + ".frame: key frames must increase strictly, but frame " +
                                     std::to_string(key.frame) + " follows frame " +
                                     std::to_string(*previous));
      }
      previous = key.frame;
    }
    for (const auto& entry : key.bones) {
      const std::string& name = entry.first;  // a reference, not a binding: lambdas capture it
      const std::string p = path + ".bones." + name;
      const bool known = std::any_of(skeleton.bones.begin(), skeleton.bones.end(),
                                     [&](const Bone& b) { return b.name == name; });
      if (!known) c.error(p, p + ": no bone named '" + name + "'");
    }
    for (const auto& entry : key.ik) {
      const std::string& name = entry.first;
      const std::string p = path + ".ik." + name;
      const bool known = std::any_of(skeleton.ik.begin(), skeleton.ik.end(),
                                     [&](const IkChain& chain) { return chain.name == name; });
      if (!known) c.error(p, p + ": no IK constraint named '" + name + "'");
    }
  }
}

bool has_bone(const Skeleton& skeleton, const std::string& name) {
  return std::any_of(skeleton.bones.begin(), skeleton.bones.end(),
                     [&](const Bone& b) { return b.name == name; });
}

// A skinned cage's weights at `path` ("weights", "layers[1].weights").
void check_weights(const Skeleton& skeleton, const SkinWeights& weights,
                   const std::map<std::string, std::vector<int>>& groups, std::size_t vertices,
                   bool traced, const std::string& path, SkeletonChecker& c) {
  std::set<int> covered;
  for (const auto& [index, bones] : weights.vertices) {
    const std::string p = path + ".vertices." + std::to_string(index);
    if (!traced && (index < 0 || std::size_t(index) >= vertices)) {
      c.error(p, p + ": no vertex " + std::to_string(index) + " (the cage has " +
                     std::to_string(vertices) + ")");
    }
    double sum = 0.0;
    for (const auto& [bone, w] : bones) {
      if (!has_bone(skeleton, bone))
        c.error(p + "." + bone, p + "." + bone + ": no bone named '" + bone + "'");
      sum += w;
    }
    if (!(sum > 0.0)) c.error(p, p + ": the weights must sum to a positive number");
    covered.insert(index);
  }
  for (const auto& [group, bone] : weights.groups) {
    const std::string p = path + ".groups." + group;
    const auto it = groups.find(group);
    if (it == groups.end()) {
      c.error(p, p + ": no vertex group named '" + group + "'");
    } else {
      covered.insert(it->second.begin(), it->second.end());
    }
    if (!has_bone(skeleton, bone)) c.error(p, p + ": no bone named '" + bone + "'");
  }
  if (!weights.automatic && !traced) {
    for (std::size_t i = 0; i < vertices; ++i) {
      if (covered.contains(int(i))) continue;
      c.error(path + ".auto", path + ": with auto: false every vertex needs weights, but vertex " +
                                  std::to_string(i) + " has none");
      break;
    }
  }
}

}  // namespace

std::vector<Diagnostic> validate_skeleton(const Scene& scene, const UnparsedPaths& unparsed) {
  SkeletonChecker c(scene, unparsed);
  const bool layered = !scene.layers.empty();
  if (!scene.skeleton) {
    if (c.given("weights")) c.error("weights", "weights: the scene has no skeleton");
    for (std::size_t i = 0; i < scene.layers.size(); ++i) {
      const std::string prefix = "layers[" + std::to_string(i) + "]";
      for (const char* field : {"weights", "attach"}) {
        const std::string p = prefix + "." + field;
        if (c.given(p)) c.error(p, p + ": the scene has no skeleton");
      }
    }
    return c.take();
  }
  const Skeleton& skeleton = *scene.skeleton;
  if (!check_bones(skeleton, c)) return c.take();
  check_ik(skeleton, c);
  check_keys(skeleton, c);
  if (!layered) {
    check_weights(skeleton, scene.weights, scene.groups, scene.cage.size(),
                  scene.cage_trace.has_value(), "weights", c);
  }
  for (std::size_t i = 0; i < scene.layers.size(); ++i) {
    const Layer& layer = scene.layers[i];
    const std::string prefix = "layers[" + std::to_string(i) + "]";
    if (c.given(prefix + ".attach")) {
      const std::string p = prefix + ".attach";
      if (!has_bone(skeleton, layer.attach))
        c.error(p, p + ": no bone named '" + layer.attach + "'");
      if (!layer.parent.empty()) {
        c.error(p, p + ": a layer follows either a parent layer or a bone, not both");
      }
    }
    if (c.given(prefix + ".weights")) {
      const std::string p = prefix + ".weights";
      if (!layer.parent.empty() || !layer.attach.empty()) {
        c.error(p, p + ": a layer with a parent or attach is not skinned (parent, attach and "
                       "weights exclude each other)");
      } else {
        check_weights(skeleton, layer.weights, layer.groups, layer.cage.size(),
                      layer.cage_trace.has_value(), p, c);
      }
    }
  }
  return c.take();
}

}  // namespace morphox

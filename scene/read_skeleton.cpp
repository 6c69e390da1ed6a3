// `skeleton:` and `weights:` (docs/scene-format.md "Skeleton"): bones at rest, keys of bone
// transforms, and how a cage is weighted to the bones. Names, parents and weights' bones are
// checked once everything is read (skeleton_validate.cpp).

#include "scene/read_sections.h"

#include "morphox/load.h"

namespace morphox::yaml_io {
namespace {

void read_bone(Reader& r, const YAML::Node& node, const std::string& path, Bone& bone) {
  bone.location = to_location(node.Mark());
  auto f = r.map(node, bone.location, path, {"name", "parent", "head", "tail"});
  if (!f) return;
  const auto at = [&](std::string_view key) { return join_path(path, key); };
  if (const Entry* name = r.required(*f, "name", path)) r.text(*name, at("name"), bone.name);
  if (const Entry* parent = f->find("parent")) {
    if (r.text(*parent, at("parent"), bone.parent) && bone.parent.empty()) {
      r.error(parent->where(), at("parent") + ": must not be empty (leave the key out for none)");
      r.fail(at("parent"));
    }
  }
  if (const Entry* head = r.required(*f, "head", path)) r.vec2(*head, at("head"), bone.head);
  if (const Entry* tail = r.required(*f, "tail", path)) r.vec2(*tail, at("tail"), bone.tail);
}

void read_bone_transform(Reader& r, const Entry& e, const std::string& path, BoneTransform& t) {
  auto f = r.map(e, path, {"rotate", "translate", "scale"});
  if (!f) return;
  if (const Entry* rotate = f->find("rotate"))
    r.number(*rotate, join_path(path, "rotate"), t.rotate);
  if (const Entry* translate = f->find("translate")) {
    r.vec2(*translate, join_path(path, "translate"), t.translate);
  }
  if (const Entry* scale = f->find("scale")) {
    const std::string p = join_path(path, "scale");
    if (scale->value.IsSequence()) {
      r.vec2(*scale, p, t.scale);
    } else if (double s = 1.0; r.number(*scale, p, s)) {
      t.scale = {s, s};
    }
  }
}

void read_ik_chain(Reader& r, const YAML::Node& node, const std::string& path, IkChain& chain) {
  chain.location = to_location(node.Mark());
  auto f = r.map(node, chain.location, path, {"name", "bones", "bend"});
  if (!f) return;
  const auto at = [&](std::string_view key) { return join_path(path, key); };
  if (const Entry* name = r.required(*f, "name", path)) r.text(*name, at("name"), chain.name);
  if (const Entry* bones = r.required(*f, "bones", path)) {
    if (!bones->value.IsSequence() || bones->value.size() != 2 || !bones->value[0].IsScalar() ||
        !bones->value[1].IsScalar()) {
      r.error(bones->where(), at("bones") + ": expected two bone names [parent, child], got " +
                                  quoted_scalar(bones->value));
      r.fail(at("bones"));
    } else {
      r.record(at("bones"), bones->where());
      for (std::size_t i = 0; i < 2; ++i) chain.bones[i] = bones->value[i].Scalar();
    }
  }
  if (const Entry* bend = f->find("bend")) {
    const std::string text = bend->value.IsScalar() ? bend->value.Scalar() : "";
    r.record(at("bend"), bend->where());
    if (text == "clockwise" || text == "counter-clockwise") {
      chain.clockwise = text == "clockwise";
    } else {
      r.error(bend->where(), at("bend") + ": expected clockwise or counter-clockwise, got " +
                                 quoted_scalar(bend->value));
      r.fail(at("bend"));
    }
  }
}

void read_ik_target(Reader& r, const Entry& e, const std::string& path, IkTarget& t) {
  auto f = r.map(e, path, {"target", "mix"});
  if (!f) return;
  if (const Entry* target = r.required(*f, "target", path)) {
    r.vec2(*target, join_path(path, "target"), t.target);
  }
  if (const Entry* mix = f->find("mix")) {
    const std::string p = join_path(path, "mix");
    if (r.number(*mix, p, t.mix) && (t.mix < 0.0 || t.mix > 1.0)) {
      r.error(mix->where(), p + ": must lie in [0, 1], got " + mix->value.Scalar());
      r.fail(p);
    }
  }
}

void read_skeleton_key(Reader& r, const YAML::Node& node, const std::string& path,
                       SkeletonKey& key) {
  key.location = to_location(node.Mark());
  auto f =
      r.map(node, key.location, path,
            {"frame", "bones", "ik", "interpolation", "ease", "tension", "continuity", "bias"});
  if (!f) return;
  if (const Entry* frame = r.required(*f, "frame", path)) {
    r.integer(*frame, join_path(path, "frame"), key.frame);
  }
  if (const Entry* bones = r.required(*f, "bones", path)) {
    const std::string bones_path = join_path(path, "bones");
    // `bones: {}` is the rest pose; `bones:` left empty too.
    if (!bones->value.IsNull()) {
      if (auto b = r.map(*bones, bones_path, {})) {
        for (const Entry& entry : b->entries) {
          const std::string p = join_path(bones_path, entry.key);
          r.record(p, to_location(entry.key_node.Mark()));
          read_bone_transform(r, entry, p, key.bones[entry.key]);
        }
      }
    } else {
      r.record(bones_path, bones->where());
    }
  }
  if (const Entry* ik = f->find("ik")) {
    const std::string ik_path = join_path(path, "ik");
    if (auto m = r.map(*ik, ik_path, {})) {
      for (const Entry& entry : m->entries) {
        const std::string p = join_path(ik_path, entry.key);
        r.record(p, to_location(entry.key_node.Mark()));
        read_ik_target(r, entry, p, key.ik[entry.key]);
      }
    }
  }
  read_segment_shape(r, *f, path, key.interpolation, key.ease, key.tcb);
  if (key.interpolation == Interpolation::arap) {
    const std::string p = join_path(path, "interpolation");
    r.error(location_of(r.scene(), p),
            p + ": arap interpolates cages; bone keys use step, linear, catmull-rom or tcb");
    r.fail(p);
  }
}

}  // namespace

void read_skeleton(Reader& r, const Entry& e) {
  const std::string path = "skeleton";
  auto f = r.map(e, path, {"bones", "ik", "keys"});
  if (!f) return;
  Skeleton& skeleton = r.scene().skeleton.emplace();
  skeleton.location = e.where();
  if (const Entry* bones = r.required(*f, "bones", path)) {
    const std::string p = "skeleton.bones";
    if (r.sequence(*bones, p)) {
      if (bones->value.size() == 0) {
        r.error(bones->where(), p + ": must list at least one bone");
        r.fail(p);
      }
      for (std::size_t i = 0; i < bones->value.size(); ++i) {
        Bone bone;
        read_bone(r, bones->value[i], index_path(p, i), bone);
        skeleton.bones.push_back(std::move(bone));
      }
    }
  }
  if (const Entry* ik = f->find("ik")) {
    const std::string p = "skeleton.ik";
    if (r.sequence(*ik, p)) {
      for (std::size_t i = 0; i < ik->value.size(); ++i) {
        IkChain chain;
        read_ik_chain(r, ik->value[i], index_path(p, i), chain);
        skeleton.ik.push_back(std::move(chain));
      }
    }
  }
  if (const Entry* keys = f->find("keys")) {
    const std::string p = "skeleton.keys";
    if (r.sequence(*keys, p)) {
      for (std::size_t i = 0; i < keys->value.size(); ++i) {
        SkeletonKey key;
        read_skeleton_key(r, keys->value[i], index_path(p, i), key);
        skeleton.keys.push_back(std::move(key));
      }
    }
  }
}

void read_weights_at(Reader& r, const Entry& e, const std::string& path, SkinWeights& out) {
  r.record(path, e.where());
  if (e.value.IsScalar() && e.value.Scalar() == "auto") {
    out = SkinWeights{};
    return;
  }
  if (!e.value.IsMap()) {
    r.error(e.where(), path + ": expected auto or a map {auto, vertices, groups}, got " +
                           quoted_scalar(e.value));
    r.fail(path);
    return;
  }
  auto f = r.map(e, path, {"auto", "vertices", "groups"});
  if (!f) return;
  out.automatic = true;
  if (const Entry* a = f->find("auto")) r.boolean(*a, join_path(path, "auto"), out.automatic);
  if (const Entry* vertices = f->find("vertices")) {
    const std::string vertices_path = join_path(path, "vertices");
    if (auto v = r.map(*vertices, vertices_path, {})) {
      for (const Entry& entry : v->entries) {
        const std::string p = join_path(vertices_path, entry.key);
        int index = 0;
        if (!r.integer(entry.key_node, to_location(entry.key_node.Mark()), p, index)) continue;
        std::map<std::string, double>& bones = out.vertices[index];
        if (auto b = r.map(entry, p, {})) {
          for (const Entry& bone : b->entries) {
            double w = 0.0;
            const std::string bp = join_path(p, bone.key);
            if (!r.number(bone, bp, w)) continue;
            if (w < 0.0) {
              r.error(bone.where(), bp + ": a weight must be ≥ 0, got " + bone.value.Scalar());
              r.fail(bp);
              continue;
            }
            bones[bone.key] = w;
          }
        }
      }
    }
  }
  if (const Entry* groups = f->find("groups")) {
    const std::string groups_path = join_path(path, "groups");
    if (auto g = r.map(*groups, groups_path, {})) {
      for (const Entry& entry : g->entries) {
        r.text(entry, join_path(groups_path, entry.key), out.groups[entry.key]);
      }
    }
  }
}

}  // namespace morphox::yaml_io

#include "scene/skinning.h"

#include <stdexcept>

#include "scene/layers.h"

namespace morphox {
namespace {

// The skin offset where the weights are bound: the constant, or the first key's value.
Vec2 bind_offset(const Keyed<Vec2>& offset) {
  return offset.keys.empty() ? offset.value : offset.keys.front().value;
}

}  // namespace

VertexBoneWeights skin_weights(const Scene& scene) {
  const Skeleton& skeleton = scene.skeleton.value();
  const std::size_t n = scene.cage.size();
  auto bone_index = [&](const std::string& name) {
    for (std::size_t b = 0; b < skeleton.bones.size(); ++b) {
      if (skeleton.bones[b].name == name) return b;
    }
    throw std::invalid_argument("skin_weights: no bone named '" + name + "'");
  };
  VertexBoneWeights weights(n);
  std::vector<bool> given(n, false);
  for (const auto& [group, bone] : scene.weights.groups) {
    const std::size_t b = bone_index(bone);
    for (int v : scene.groups.at(group)) {
      weights.at(std::size_t(v)) = {{b, 1.0}};
      given[std::size_t(v)] = true;
    }
  }
  for (const auto& [v, bones] : scene.weights.vertices) {
    std::vector<BoneWeight>& out = weights.at(std::size_t(v));
    out.clear();
    double sum = 0.0;
    for (const auto& [name, w] : bones) sum += w;
    for (const auto& [name, w] : bones) {
      if (w > 0.0) out.push_back({bone_index(name), w / sum});
    }
    std::sort(out.begin(), out.end(),
              [](const BoneWeight& a, const BoneWeight& b) { return a.bone < b.bone; });
    given[std::size_t(v)] = true;
  }
  if (std::find(given.begin(), given.end(), false) == given.end()) return weights;
  // Bones in the cage's source pixels.
  const Vec2 offset = bind_offset(scene.skin_offset);
  std::vector<BoneSegment> bones;
  for (const Bone& bone : skeleton.bones) bones.push_back({bone.head - offset, bone.tail - offset});
  const VertexBoneWeights heat = bone_heat_weights(scene.cage, bones);
  for (std::size_t i = 0; i < n; ++i) {
    if (!given[i]) weights[i] = heat[i];
  }
  return weights;
}

void skin_points(std::span<const Vec2> points, const VertexBoneWeights& weights,
                 std::span<const BoneMatrix> world, std::span<Vec2> out) {
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::vector<BoneWeight>& w = weights[i];
    if (w.size() == 1) {
      // One bone: exactly its rigid map (no blend rounding).
      out[i] = world[w[0].bone](points[i]);
      continue;
    }
    Vec2 sum{0.0, 0.0};
    for (const BoneWeight& bw : w) sum += bw.weight * world[bw.bone](points[i]);
    out[i] = sum;
  }
}

Skinning::Skinning(const Scene& scene)
    : skeleton_(scene.skeleton.value(), scene.timeline.interpolation),
      weights_(skin_weights(scene)),
      rest_(scene.cage),
      offset_(scene.skin_offset) {}

Pose Skinning::apply(const Pose& keyed, double frame) const {
  const std::vector<BoneMatrix> world = skeleton_.world_at(frame);
  const Vec2 offset = value_at(offset_, frame);
  const std::size_t n = rest_.size();
  Pose canvas(n);
  for (std::size_t i = 0; i < n; ++i) canvas[i] = rest_[i] + offset;
  Pose out(n);
  skin_points(canvas, weights_, world, out);
  for (std::size_t i = 0; i < n; ++i) {
    out[i] -= offset;
    if (i < keyed.size()) out[i] += keyed[i] - rest_[i];
  }
  return out;
}

std::vector<double> Skinning::sample_frames(int per_segment) const {
  const std::vector<double>& times = skeleton_.key_frames();
  std::vector<double> frames(times.begin(), times.end());
  for (std::size_t k = 0; k + 1 < times.size(); ++k) {
    if (!skeleton_.segment_moves(k)) continue;
    for (int s = 1; s <= per_segment; ++s) {
      frames.push_back(times[k] + (times[k + 1] - times[k]) * s / (per_segment + 1));
    }
  }
  return frames;
}

}  // namespace morphox

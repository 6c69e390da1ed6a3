#include "morphox/poses.h"

#include <stdexcept>

#include "renderer/render/layer_placement.h"
#include "scene/skeleton.h"
#include "scene/timeline.h"

namespace morphox {

struct PoseTimeline::Impl {
  TimelineEvaluator timeline;
};

PoseTimeline::PoseTimeline(const Scene& scene)
    : impl_(std::make_shared<const Impl>(Impl{TimelineEvaluator(scene)})) {}
PoseTimeline::~PoseTimeline() = default;
PoseTimeline::PoseTimeline(const PoseTimeline&) = default;
PoseTimeline::PoseTimeline(PoseTimeline&&) noexcept = default;
PoseTimeline& PoseTimeline::operator=(const PoseTimeline&) = default;
PoseTimeline& PoseTimeline::operator=(PoseTimeline&&) noexcept = default;

Pose PoseTimeline::pose_at(double frame) const {
  return impl_->timeline.pose_at(frame);
}

struct LayerPoses::Impl {
  Scene shot;
  ShotMotion motion;
  std::vector<std::string> names;
};

LayerPoses::LayerPoses(const Scene& shot) {
  if (shot.layers.empty()) throw std::invalid_argument("LayerPoses: the scene has no layers");
  auto impl = std::make_shared<Impl>();
  impl->shot = shot;
  impl->motion = shot_motion(shot);
  for (const Layer& layer : shot.layers) impl->names.push_back(layer.name);
  impl_ = std::move(impl);
}
LayerPoses::~LayerPoses() = default;
LayerPoses::LayerPoses(const LayerPoses&) = default;
LayerPoses::LayerPoses(LayerPoses&&) noexcept = default;
LayerPoses& LayerPoses::operator=(const LayerPoses&) = default;
LayerPoses& LayerPoses::operator=(LayerPoses&&) noexcept = default;

const std::vector<std::string>& LayerPoses::layers() const {
  return impl_->names;
}

std::vector<Pose> LayerPoses::cages_at(double frame) const {
  std::vector<Pose> cages;
  for (LayerPlacement& placed : place_layers(impl_->shot, impl_->motion, frame)) {
    cages.push_back(std::move(placed.cage));
  }
  return cages;
}

struct BonePoses::Impl {
  SkeletonEvaluator skeleton;
};

BonePoses::BonePoses(const Scene& scene) {
  if (!scene.skeleton) throw std::invalid_argument("BonePoses: the scene has no skeleton");
  impl_ = std::make_shared<const Impl>(
      Impl{SkeletonEvaluator(*scene.skeleton, scene.timeline.interpolation)});
}
BonePoses::~BonePoses() = default;
BonePoses::BonePoses(const BonePoses&) = default;
BonePoses::BonePoses(BonePoses&&) noexcept = default;
BonePoses& BonePoses::operator=(const BonePoses&) = default;
BonePoses& BonePoses::operator=(BonePoses&&) noexcept = default;

std::vector<BonePose> BonePoses::bones_at(double frame) const {
  const std::vector<Bone>& bones = impl_->skeleton.bones();
  const std::vector<BoneMatrix> world = impl_->skeleton.world_at(frame);
  std::vector<BonePose> out;
  for (std::size_t b = 0; b < bones.size(); ++b) {
    out.push_back({bones[b].name, world[b](bones[b].head), world[b](bones[b].tail)});
  }
  return out;
}

}  // namespace morphox

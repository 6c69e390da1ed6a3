#include "morphox/poses.h"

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

}  // namespace morphox

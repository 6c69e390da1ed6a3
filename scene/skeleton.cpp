#include "scene/skeleton.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scene/easing.h"
#include "scene/hermite.h"

namespace morphox {
namespace {

constexpr std::size_t kChannels = 5;  // rotate, translate x, y, scale x, y

BoneTransform transform_from(std::span<const double> c) {
  return {c[0], {c[1], c[2]}, {c[3], c[4]}};
}

}  // namespace

BoneMatrix compose(const BoneMatrix& a, const BoneMatrix& b) {
  BoneMatrix m;
  m.xx = a.xx * b.xx + a.xy * b.yx;
  m.xy = a.xx * b.xy + a.xy * b.yy;
  m.yx = a.yx * b.xx + a.yy * b.yx;
  m.yy = a.yx * b.xy + a.yy * b.yy;
  m.t = a(b.t);
  return m;
}

BoneMatrix bone_local_matrix(const Bone& bone, const BoneTransform& transform) {
  const Vec2 d = bone.tail - bone.head;
  const double length = std::hypot(d.x, d.y);
  const Vec2 u = length > 0.0 ? Vec2{d.x / length, d.y / length} : Vec2{1.0, 0.0};
  // S = sa·u uᵀ + sc·v vᵀ with v ⟂ u.
  const double sa = transform.scale.x, sc = transform.scale.y;
  const double s_xx = sa * u.x * u.x + sc * u.y * u.y;
  const double s_xy = (sa - sc) * u.x * u.y;
  const double s_yy = sa * u.y * u.y + sc * u.x * u.x;
  // Counter-clockwise on screen (y down): (x, y) → (x cos θ + y sin θ, −x sin θ + y cos θ).
  const double radians = transform.rotate * std::numbers::pi / 180.0;
  const double c = std::cos(radians), s = std::sin(radians);
  BoneMatrix m;
  m.xx = c * s_xx + s * s_xy;
  m.xy = c * s_xy + s * s_yy;
  m.yx = -s * s_xx + c * s_xy;
  m.yy = -s * s_xy + c * s_yy;
  // p ↦ head + translate + L (p − head)
  const Vec2 lh = m.linear(bone.head);
  m.t = bone.head + transform.translate - lh;
  return m;
}

BoneHierarchy bone_hierarchy(const Skeleton& skeleton) {
  const std::size_t n = skeleton.bones.size();
  BoneHierarchy h;
  h.parent.assign(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& parent = skeleton.bones[i].parent;
    if (parent.empty()) continue;
    for (std::size_t p = 0; p < n; ++p) {
      if (skeleton.bones[p].name == parent) h.parent[i] = int(p);
    }
    if (h.parent[i] < 0) {
      throw std::invalid_argument("bone '" + skeleton.bones[i].name + "': no parent bone '" +
                                  parent + "'");
    }
  }
  std::vector<bool> placed(n, false);
  while (h.order.size() < n) {
    const std::size_t before = h.order.size();
    for (std::size_t i = 0; i < n; ++i) {
      if (placed[i] || (h.parent[i] >= 0 && !placed[std::size_t(h.parent[i])])) continue;
      placed[i] = true;
      h.order.push_back(i);
    }
    if (h.order.size() == before) throw std::invalid_argument("the bones' parents form a cycle");
  }
  return h;
}

std::vector<BoneMatrix> forward_kinematics(const BoneHierarchy& hierarchy,
                                           std::span<const BoneMatrix> local) {
  std::vector<BoneMatrix> world(local.size());
  for (std::size_t b : hierarchy.order) {
    const int p = hierarchy.parent[b];
    world[b] = p < 0 ? local[b] : compose(world[std::size_t(p)], local[b]);
  }
  return world;
}

SkeletonEvaluator::SkeletonEvaluator(const Skeleton& skeleton, Interpolation default_interpolation)
    : bones_(skeleton.bones), ik_(skeleton.ik), hierarchy_(bone_hierarchy(skeleton)) {
  for (const IkChain& chain : ik_) {
    chains_.push_back({bone_index(chain.bones[0]), bone_index(chain.bones[1])});
  }
  for (std::size_t k = 0; k < skeleton.keys.size(); ++k) {
    const SkeletonKey& key = skeleton.keys[k];
    times_.push_back(double(key.frame));
    Interpolation interpolation = key.interpolation.value_or(default_interpolation);
    if (interpolation == Interpolation::arap) interpolation = Interpolation::linear;
    interpolation_.push_back(interpolation);
    ease_.push_back(key.ease);
    tcb_.push_back(key.tcb);
    std::vector<double> channels;
    channels.reserve(kChannels * bones_.size());
    for (const Bone& bone : bones_) {
      BoneTransform t;
      if (auto it = key.bones.find(bone.name); it != key.bones.end()) t = it->second;
      channels.insert(channels.end(),
                      {t.rotate, t.translate.x, t.translate.y, t.scale.x, t.scale.y});
    }
    for (const IkChain& chain : ik_) {
      // A key that does not name the constraint has mix 0, and the target of the nearest key
      // that does (the previous one first), so that the target does not wander meanwhile.
      IkTarget t{{0.0, 0.0}, 0.0};
      bool found = false;
      for (std::size_t j = k + 1; j-- > 0 && !found;) {
        if (auto it = skeleton.keys[j].ik.find(chain.name); it != skeleton.keys[j].ik.end()) {
          t.target = it->second.target;
          if (j == k) t.mix = it->second.mix;
          found = true;
        }
      }
      for (std::size_t j = k + 1; j < skeleton.keys.size() && !found; ++j) {
        if (auto it = skeleton.keys[j].ik.find(chain.name); it != skeleton.keys[j].ik.end()) {
          t.target = it->second.target;
          found = true;
        }
      }
      channels.insert(channels.end(), {t.target.x, t.target.y, t.mix});
    }
    channels_.push_back(std::move(channels));
  }
}

int SkeletonEvaluator::bone_index(const std::string& name) const {
  for (std::size_t b = 0; b < bones_.size(); ++b) {
    if (bones_[b].name == name) return int(b);
  }
  return -1;
}

bool SkeletonEvaluator::segment_moves(std::size_t k) const {
  return k + 1 < times_.size() && interpolation_[k] != Interpolation::step &&
         channels_[k] != channels_[k + 1];
}

std::vector<double> SkeletonEvaluator::channels_at(double frame) const {
  const std::size_t count = times_.size();
  if (count == 0) return {};
  if (frame <= times_[0]) return channels_[0];
  if (frame >= times_[count - 1]) return channels_[count - 1];
  const std::size_t k =
      std::size_t(std::upper_bound(times_.begin(), times_.end(), frame) - times_.begin()) - 1;
  if (frame == times_[k] || interpolation_[k] == Interpolation::step) return channels_[k];
  const double s = apply_easing(ease_[k], (frame - times_[k]) / (times_[k + 1] - times_[k]));
  std::vector<double> values(channels_[k].size());
  if (interpolation_[k] == Interpolation::catmull_rom || interpolation_[k] == Interpolation::tcb) {
    const bool tcb = interpolation_[k] == Interpolation::tcb;
    evaluate_spline_segment(
        times_, channels_,
        tcb ? std::span<const TcbParameters>(tcb_) : std::span<const TcbParameters>(), k, s,
        values);
    return values;
  }
  const std::vector<double>& a = channels_[k];
  const std::vector<double>& b = channels_[k + 1];
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = a[i] + s * (b[i] - a[i]);
  return values;
}

std::vector<BoneTransform> SkeletonEvaluator::transforms_at(double frame) const {
  const std::vector<double> channels = channels_at(frame);
  std::vector<BoneTransform> out(bones_.size());
  if (channels.empty()) return out;
  for (std::size_t b = 0; b < bones_.size(); ++b) {
    out[b] = transform_from(std::span(channels).subspan(kChannels * b, kChannels));
  }
  return out;
}

std::vector<IkTarget> SkeletonEvaluator::ik_at(double frame) const {
  const std::vector<double> channels = channels_at(frame);
  std::vector<IkTarget> out(ik_.size(), IkTarget{{0.0, 0.0}, 0.0});
  if (channels.empty()) return out;
  const std::size_t base = kChannels * bones_.size();
  for (std::size_t c = 0; c < ik_.size(); ++c) {
    // An eased segment may overshoot: the mix stays within [0, 1].
    const double mix = std::clamp(channels[base + 3 * c + 2], 0.0, 1.0);
    out[c] = {{channels[base + 3 * c], channels[base + 3 * c + 1]}, mix};
  }
  return out;
}

std::vector<BoneMatrix> SkeletonEvaluator::world_at(double frame) const {
  const std::vector<BoneTransform> transforms = transforms_at(frame);
  std::vector<BoneMatrix> local(bones_.size());
  for (std::size_t b = 0; b < bones_.size(); ++b) {
    local[b] = bone_local_matrix(bones_[b], transforms[b]);
  }
  std::vector<BoneMatrix> world = forward_kinematics(hierarchy_, local);
  const std::vector<IkTarget> targets = ik_at(frame);
  for (std::size_t c = 0; c < chains_.size(); ++c) {
    if (targets[c].mix <= 0.0 || chains_[c][0] < 0 || chains_[c][1] < 0) continue;
    solve_two_bone_ik(bones_, hierarchy_, std::size_t(chains_[c][0]), std::size_t(chains_[c][1]),
                      ik_[c].clockwise, targets[c], world);
  }
  return world;
}

namespace {

// The rotation of the plane by `radians` about `center` (pixel axes: x right, y down).
BoneMatrix rotation_about(Vec2 center, double radians) {
  const double c = std::cos(radians), s = std::sin(radians);
  BoneMatrix m{c, -s, s, c, {0.0, 0.0}};
  m.t = center - m.linear(center);
  return m;
}

// The angle turning direction a onto direction b, in (−π, π].
double angle_between(Vec2 a, Vec2 b) {
  return std::atan2(cross(a, b), dot(a, b));
}

// `rotation` applied to bone `root` and every bone it carries.
void rotate_subtree(const BoneHierarchy& h, std::size_t root, const BoneMatrix& rotation,
                    std::vector<BoneMatrix>& world) {
  std::vector<bool> inside(world.size(), false);
  for (std::size_t b : h.order) {
    inside[b] = b == root || (h.parent[b] >= 0 && inside[std::size_t(h.parent[b])]);
    if (inside[b]) world[b] = compose(rotation, world[b]);
  }
}

}  // namespace

TwoBoneSolution two_bone_ik(Vec2 root, Vec2 joint, Vec2 tip, Vec2 target, bool clockwise) {
  const double l1 = length(joint - root), l2 = length(tip - joint);
  const Vec2 to_target = target - root;
  const double d = length(to_target);
  TwoBoneSolution out;
  if (l1 == 0.0 || d == 0.0) return out;  // no direction to turn to
  // The reachable distance nearest the target's: straight toward it beyond l1 + l2, folded
  // back below |l1 − l2|.
  const double reach = std::clamp(d, std::abs(l1 - l2), l1 + l2);
  double cos_phi = (l1 * l1 + reach * reach - l2 * l2) / (2.0 * l1 * reach);
  if (reach == 0.0) cos_phi = 1.0;
  const double phi = std::acos(std::clamp(cos_phi, -1.0, 1.0));
  // Clockwise on screen (y down) is a positive cross(upper, lower): the joint lies on the
  // target direction's negative side.
  const double side = clockwise ? -1.0 : 1.0;
  const Vec2 u = (1.0 / d) * to_target;
  const double c = std::cos(side * phi), s = std::sin(side * phi);
  const Vec2 dir{c * u.x - s * u.y, s * u.x + c * u.y};
  const Vec2 new_joint = root + l1 * dir;
  out.upper = angle_between(joint - root, new_joint - root);
  // The tip after the upper rotation, then turned about the new joint onto the reach point.
  const BoneMatrix upper = rotation_about(root, out.upper);
  const Vec2 moved_tip = upper(tip);
  const Vec2 goal = root + reach * u;
  if (l2 > 0.0) out.lower = angle_between(moved_tip - new_joint, goal - new_joint);
  return out;
}

void solve_two_bone_ik(const std::vector<Bone>& bones, const BoneHierarchy& hierarchy,
                       std::size_t upper, std::size_t lower, bool clockwise, const IkTarget& target,
                       std::vector<BoneMatrix>& world) {
  const Vec2 root = world[upper](bones[upper].head);
  const Vec2 joint = world[lower](bones[lower].head);
  const Vec2 tip = world[lower](bones[lower].tail);
  const TwoBoneSolution ik = two_bone_ik(root, joint, tip, target.target, clockwise);
  rotate_subtree(hierarchy, upper, rotation_about(root, target.mix * ik.upper), world);
  const Vec2 new_joint = world[lower](bones[lower].head);
  rotate_subtree(hierarchy, lower, rotation_about(new_joint, target.mix * ik.lower), world);
}

}  // namespace morphox

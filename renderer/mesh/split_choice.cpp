#include "renderer/mesh/split_choice.h"

#include "renderer/mesh/element_key_map.h"

namespace morphox::mesh_detail {

std::vector<EdgeSplit> choose_splits(std::span<const Vec2> positions,
                                     std::span<const std::array<int, 3>> faces,
                                     std::span<const std::optional<FaceErrors>> errors,
                                     const SplitRule& rule) {
  std::vector<EdgeSplit> splits;
  ElementKeyMap<char> chosen;  // edges already in splits (the value is unused)
  auto choose = [&](int a, int b) {
    if (chosen.try_emplace(edge_key(a, b)).second) splits.push_back({a, b});
  };
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const auto& t = faces[k];
    double len[3];
    int longest = 0;
    for (int i = 0; i < 3; ++i) {
      len[i] = length(positions[t[(i + 1) % 3]] - positions[t[(i + 2) % 3]]);
      if (len[i] > len[longest]) longest = i;
    }
    bool split_any = false;
    for (int i = 0; i < 3; ++i) {
      if (len[i] > rule.spacing) {
        choose(t[(i + 1) % 3], t[(i + 2) % 3]);
        split_any = true;
      }
    }
    if (split_any || k >= errors.size() || !errors[k]) continue;
    const FaceErrors& e = *errors[k];
    bool fails = false;
    for (int i = 0; i < 3; ++i) {
      if (e.edge_midpoint[i] > rule.tolerance) {
        fails = true;
        if (len[i] > rule.min_split) {
          choose(t[(i + 1) % 3], t[(i + 2) % 3]);
          split_any = true;
        }
      }
    }
    if (!fails) fails = e.centroid > rule.tolerance;
    if (fails && !split_any && len[longest] > rule.min_split) {
      choose(t[(longest + 1) % 3], t[(longest + 2) % 3]);
    }
  }
  return splits;
}

}  // namespace morphox::mesh_detail
